function m = sph_read_matlabin(file)
% SPH_READ_MATLABIN  Read the matlabin file that sphgen writes.
%
%   M = SPH_READ_MATLABIN(FILE)
%   M = SPH_READ_MATLABIN(RUNDIR)  reads RUNDIR/matlabin
%
%   matlabin holds one value per line: np (number of particles), vlx, vly,
%   vlz (domain extents in m; vly is 0 in 2D), out (output interval in s),
%   nb (number of boundary particles: rows 1..nb of a PART file) and nbf
%   (number of fixed boundary particles: rows 1..nbf).
%
%   Result M: a struct with fields file, np, vlx, vly, vlz, out, nb, nbf.
%
%   Example:
%     m = sph_read_matlabin('run/Case1');
%     fprintf('%d particles, %d of them boundary\n', m.np, m.nb);
%
%   See also SPH_READ_PART, SPH_READ_RUN.
me = 'sph_read_matlabin';
if nargin < 1
  error('sph:args', '%s: usage: m = sph_read_matlabin(FILE_OR_RUNDIR)', me);
end
file = sph_file_in(file, 'matlabin');
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
A = sph_read_table(file, 1, 0, me);
if numel(A) ~= 7
  error('sph:badFile', '%s: %s: expected 7 lines (np vlx vly vlz out nb nbf), found %d', ...
        me, file, numel(A));
end
m = struct('file', file, 'np', A(1), 'vlx', A(2), 'vly', A(3), 'vlz', A(4), ...
           'out', A(5), 'nb', A(6), 'nbf', A(7));
if any([m.np m.nb m.nbf] ~= round([m.np m.nb m.nbf])) || m.nb > m.np || m.nbf > m.nb
  error('sph:badFile', '%s: %s: np = %g, nb = %g, nbf = %g: expected integers with nbf <= nb <= np', ...
        me, file, m.np, m.nb, m.nbf);
end
end
