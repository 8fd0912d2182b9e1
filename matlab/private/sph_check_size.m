function sz = sph_check_size(sz, me)
% SPH_CHECK_SIZE  Validate a [width height] pixel size (private helper).
if ~isnumeric(sz) || numel(sz) ~= 2 || any(sz < 16) || any(sz ~= round(sz))
  error('sph:options', '%s: Size: expected [width height] in pixels (integers >= 16)', me);
end
sz = double(sz(:)');
end
