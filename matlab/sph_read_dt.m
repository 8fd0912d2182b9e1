function d = sph_read_dt(file)
% SPH_READ_DT  Read the time-step history file DT.
%
%   D = SPH_READ_DT(FILE)
%   D = SPH_READ_DT(RUNDIR)        reads RUNDIR/DT
%
%   DT has a header line (' time dt1 dt2 dt_new') and then one row per
%   particle output, in the order sphsolve wrote them: every PART_nnnn,
%   every DETPART_nnnn and the final EPART. Columns: the time after the
%   step, the force-based bound dt1, the Courant/viscous bound dt2 and the
%   time step for the next step dt_new (all 0 with a fixed time step).
%
%   Result D: a struct with fields file, n (rows), header (the first line),
%   time, dt1, dt2, dt_new (n x 1 columns).
%
%   Example:
%     d = sph_read_dt('run/Case1');
%     semilogy(d.time, d.dt_new);
%
%   See also SPH_PLOT_DT, SPH_READ_RUN.
me = 'sph_read_dt';
if nargin < 1
  error('sph:args', '%s: usage: d = sph_read_dt(FILE_OR_RUNDIR)', me);
end
file = sph_file_in(file, 'DT');
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
fid = fopen(file, 'r');
if fid < 0
  error('sph:noFile', '%s: cannot open %s', me, file);
end
header = fgetl(fid);
fclose(fid);
if ~ischar(header)
  error('sph:badFile', '%s: %s: empty file (expected the header '' time dt1 dt2 dt_new'')', ...
        me, file);
end
A = sph_read_table(file, 4, 1, me);
d = struct('file', file, 'n', size(A, 1), 'header', header, 'time', A(:, 1), ...
           'dt1', A(:, 2), 'dt2', A(:, 3), 'dt_new', A(:, 4));
end
