function tf = sph_is_octave()
% SPH_IS_OCTAVE  True when running in GNU Octave (private helper).
tf = exist('OCTAVE_VERSION', 'builtin') ~= 0;
end
