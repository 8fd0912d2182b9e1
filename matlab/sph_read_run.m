function run = sph_read_run(rundir, varargin)
% SPH_READ_RUN  Read a whole run directory: all PART files, their times, DT, ENERGY.
%
%   RUN = SPH_READ_RUN(RUNDIR)
%   RUN = SPH_READ_RUN(RUNDIR, 'Numbers', [1 5 10], 'Load', true, ...
%                      'Detailed', false, 'Final', false)
%
%   Reads the PART_nnnn files of RUNDIR (sphgen + sphsolve output), with
%   the number of boundary particles from matlabin (or INDAT) and the time
%   of each file from DT. DT has one row per particle output in the order
%   written: with no DETPART files, row k is PART_k; with DETPART files the
%   rows are told apart with INDAT's out and trec_ini (PART_k is written in
%   the first step that starts at t >= trec_ini + k*out).
%
%   Options (name/value):
%     'Numbers'   PART numbers to read (default: every PART file there)
%     'Load'      false: read no particle file, only the list of files,
%                 their times, matlabin, INDAT, DT and ENERGY (default true)
%     'Detailed'  true: also read the DETPART_nnnn files into RUN.detail
%                 (default false)
%     'Final'     true: also read EPART into RUN.final (default false)
%
%   Result RUN: a struct with fields
%     dir, np, nb, nbf, vlx, vlz, out     (from matlabin, else INDAT)
%     matlabin, indat                     (structs, [] when the file is absent)
%     dt, energy                          (sph_read_dt / sph_read_energy, or [])
%     all_numbers, all_times              (every PART file there, its time)
%     numbers, time                       (the files read, 1 x k)
%     files                               (their paths, a cell array)
%     snap                                (1 x k struct array, as sph_read_part
%                                          returns, with time and kind set)
%     detail, final                       (when asked for; else [])
%   Times that cannot be known (no DT file, too few rows) are NaN, with a
%   warning.
%
%   Example:
%     run = sph_read_run('run/Case1');
%     s = run.snap(end);
%     fprintf('%s at t = %.4f s: %d particles\n', s.file, s.time, s.n);
%     meta = sph_read_run('run/Case1', 'Load', false);  % times only
%
%   See also SPH_READ_PART, SPH_READ_DT, SPH_ANIMATE, SPH_READ_H5.
me = 'sph_read_run';
if nargin < 1 || ~ischar(rundir)
  error('sph:args', '%s: usage: run = sph_read_run(RUNDIR, ...)', me);
end
o = sph_opts(me, struct('Numbers', [], 'Load', true, 'Detailed', false, 'Final', false), ...
             varargin);
if exist(rundir, 'dir') ~= 7
  error('sph:noFile', '%s: no such directory: %s', me, rundir);
end
run = struct();
run.dir = rundir;
run.matlabin = [];
run.indat = [];
if exist(fullfile(rundir, 'matlabin'), 'file') == 2
  run.matlabin = sph_read_matlabin(rundir);
end
if exist(fullfile(rundir, 'INDAT'), 'file') == 2
  run.indat = sph_read_indat(rundir);
end
if ~isempty(run.matlabin)
  src = run.matlabin;
elseif ~isempty(run.indat)
  src = run.indat;
else
  error('sph:noFile', '%s: %s has neither matlabin nor INDAT: the number of boundary particles is unknown', ...
        me, rundir);
end
run.np = src.np;
run.nb = src.nb;
run.nbf = src.nbf;
run.vlx = src.vlx;
run.vlz = src.vlz;
run.out = src.out;
run.dt = [];
run.energy = [];
if exist(fullfile(rundir, 'DT'), 'file') == 2
  run.dt = sph_read_dt(rundir);
end
if exist(fullfile(rundir, 'ENERGY'), 'file') == 2
  run.energy = sph_read_energy(rundir);
end

partnums = list_numbers(rundir, 'PART');
detnums = list_numbers(rundir, 'DETPART');
has_final = exist(fullfile(rundir, 'EPART'), 'file') == 2;
[tpart, tdet, tfinal] = sph_output_times(run.dt, run.indat, max([partnums 0]), ...
                                          max([detnums 0]), has_final, run.dir, me);
run.all_numbers = partnums;
run.all_times = tpart(partnums);
if isempty(partnums)
  run.all_times = zeros(1, 0);
end

if isempty(o.Numbers)
  nums = partnums;
else
  nums = o.Numbers(:)';
  missing = setdiff(nums, partnums);
  if ~isempty(missing)
    error('sph:noFile', '%s: %s has no PART_%04d', me, rundir, missing(1));
  end
end
run.numbers = nums;
run.time = zeros(1, numel(nums));
run.files = cell(1, numel(nums));
for k = 1:numel(nums)
  run.time(k) = tpart(nums(k));
  run.files{k} = fullfile(rundir, sph_name('PART', nums(k)));
end
run.snap = [];
if o.Load
  run.snap = read_files(run, run.files, run.time, nums);
end
run.detail = [];
if o.Detailed && ~isempty(detnums)
  files = cell(1, numel(detnums));
  for k = 1:numel(detnums)
    files{k} = fullfile(rundir, sph_name('DETPART', detnums(k)));
  end
  run.detail = read_files(run, files, tdet(detnums), detnums);
end
run.final = [];
if o.Final && has_final
  run.final = sph_read_part(fullfile(rundir, 'EPART'), 'nb', run.nb, 'nbf', run.nbf, ...
                            'np', run.np, 'time', tfinal);
end
end

function name = sph_name(prefix, k)
name = sprintf('%s_%04d', prefix, k);
end

function nums = list_numbers(rundir, prefix)
% the numbers nnnn of the files PREFIX_nnnn in RUNDIR, ascending
d = dir(fullfile(rundir, [prefix '_*']));
nums = zeros(1, 0);
for i = 1:numel(d)
  tok = regexp(d(i).name, ['^' prefix '_(\d+)$'], 'tokens', 'once');
  if ~isempty(tok) && ~d(i).isdir
    nums(end + 1) = str2double(tok{1}); %#ok<AGROW>
  end
end
nums = sort(nums);
end

function snaps = read_files(run, files, times, nums)
c = cell(1, numel(files));
for k = 1:numel(files)
  c{k} = sph_read_part(files{k}, 'nb', run.nb, 'nbf', run.nbf, 'np', run.np, ...
                       'time', times(k));
  c{k}.number = nums(k);
end
snaps = [c{:}];
end
