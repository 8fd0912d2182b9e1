function s = sph_short_name(file)
% SPH_SHORT_NAME  The last two components of a path, for titles: 'Case1/ENERGY' (private helper).
[d, base, ext] = fileparts(file);
[~, parent] = fileparts(d);
if isempty(parent)
  s = [base ext];
else
  s = [parent '/' base ext];
end
end
