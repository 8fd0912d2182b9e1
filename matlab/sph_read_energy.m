function e = sph_read_energy(file)
% SPH_READ_ENERGY  Read the energy history file ENERGY.
%
%   E = SPH_READ_ENERGY(FILE)
%   E = SPH_READ_ENERGY(RUNDIR)    reads RUNDIR/ENERGY
%
%   ENERGY has 7 columns per row (7e16.8): time, then the kinetic,
%   potential and thermal energy of the fluid, then the same three for the
%   boundary particles (J/m: 2D, per metre of width). The first row is the
%   initial state; then a row roughly every output interval 'out' (not
%   exactly the PART cadence).
%
%   Result E: a struct with fields file, n (rows), time, ek_fluid,
%   ep_fluid, te_fluid, ek_bound, ep_bound, te_bound (n x 1 columns),
%   total_fluid (ek + ep + te of the fluid) and data (the n x 7 matrix).
%
%   Example:
%     e = sph_read_energy('run/Case1');
%     plot(e.time, e.total_fluid - e.total_fluid(1));
%
%   See also SPH_PLOT_ENERGY.
me = 'sph_read_energy';
if nargin < 1
  error('sph:args', '%s: usage: e = sph_read_energy(FILE_OR_RUNDIR)', me);
end
file = sph_file_in(file, 'ENERGY');
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
A = sph_read_table(file, 7, 0, me);
e = struct('file', file, 'n', size(A, 1), 'time', A(:, 1), ...
           'ek_fluid', A(:, 2), 'ep_fluid', A(:, 3), 'te_fluid', A(:, 4), ...
           'ek_bound', A(:, 5), 'ep_bound', A(:, 6), 'te_bound', A(:, 7), ...
           'total_fluid', A(:, 2) + A(:, 3) + A(:, 4), 'data', A);
end
