function s = sph_read_indat(file)
% SPH_READ_INDAT  Read the INDAT file (the solver's run parameters).
%
%   S = SPH_READ_INDAT(FILE)
%   S = SPH_READ_INDAT(RUNDIR)     reads RUNDIR/INDAT
%
%   INDAT has 47 lines of one value each, in the order the solver reads
%   them (formats/io_indat.c lists them): options, EoS constants, domain,
%   spacing, h, np, nb, nbf, times (dt, tmax, out, trec_ini, dtrec_det,
%   t_sta_det, t_end_det), solver settings.
%
%   Result S: a struct with one field per value, by its legacy name, except
%   i_periodicOBs, which is a 1 x 3 vector (x, y, z); and file, names
%   (the 47 legacy names in file order) and values (47 x 1).
%
%   Example:
%     k = sph_read_indat('run/Case1');
%     fprintf('tmax = %g s, output every %g s\n', k.tmax, k.out);
%
%   See also SPH_READ_MATLABIN, SPH_READ_RUN.
me = 'sph_read_indat';
if nargin < 1
  error('sph:args', '%s: usage: s = sph_read_indat(FILE_OR_RUNDIR)', me);
end
names = {'i_kernel', 'i_algorithm', 'i_densityFilter', 'i_viscos', 'iBC', ...
         'i_periodicOBs(1)', 'i_periodicOBs(2)', 'i_periodicOBs(3)', 'lattice', 'i_EoS', ...
         'h_SWL', 'B', 'gamma', 'coef', 'eps', 'rho0', 'viscos_val', 'visc_wall', ...
         'vlx', 'vly', 'vlz', 'dx', 'dy', 'dz', 'h', 'np', 'nb', 'nbf', 'ivar_dt', 'dt', ...
         'tmax', 'out', 'trec_ini', 'dtrec_det', 't_sta_det', 't_end_det', 'i_restartRun', ...
         'CFL_number', 'TE0', 'i_kernelcorrection', 'iRiemannSolver', 'iTVD', 'beta_lim', ...
         'i_vort', 'ndt_VerletPerform', 'ndt_FilterPerform', 'ndt_DBCPerform'};
file = sph_file_in(file, 'INDAT');
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
A = sph_read_table(file, 1, 0, me);
if numel(A) ~= numel(names)
  error('sph:badFile', '%s: %s: expected %d lines, found %d', me, file, numel(names), numel(A));
end
s = struct('file', file);
for i = 1:numel(names)
  if strncmp(names{i}, 'i_periodicOBs', 13)
    continue;
  end
  s.(names{i}) = A(i);
end
s.i_periodicOBs = A(6:8)';
s.names = names;
s.values = A(:);
end
