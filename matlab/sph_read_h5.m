function h = sph_read_h5(file, varargin)
% SPH_READ_H5  Read the HDF5 output of sphsolve (PART.h5: the whole run in one file).
%
%   H = SPH_READ_H5(FILE)
%   H = SPH_READ_H5(RUNDIR)              reads RUNDIR/PART.h5
%   H = SPH_READ_H5(..., 'Numbers', [1 5], 'Load', true, 'Method', 'auto', 'H5dump', true)
%
%   Layout read (formats/io_h5.h):
%     /                  attributes np, nb, nbf (integers), code_version,
%                        git_revision, build_mode, precision (strings) and
%                        one per INDAT field by its legacy name
%     /snapshot_NNNN     NNNN = the number of the matching PART_NNNN;
%                        attributes time (double), step (int64), dt (double);
%                        datasets position (n x 2: x, z), velocity (n x 2:
%                        u, w), density, pressure, mass (n), kind (n, int8:
%                        0 fixed boundary, 1 moving, 2 fluid), out_of_domain
%                        (n, uint8); with floating bodies body_centre,
%                        body_velocity (nb x 2), body_angular_velocity,
%                        body_angle (nb), body_particles (nb x 2, int32)
%   A run still being written has the file under the name PART.h5.partial:
%   given a run directory without PART.h5, that one is read (with a warning).
%
%   Options (name/value):
%     'Numbers'  snapshot numbers to read (default: all)
%     'Load'     false: read only the attributes and the list of snapshots
%                (default true)
%     'Method'   'auto' (default), 'h5read' or 'load'. 'h5read' uses h5info,
%                h5read (MATLAB; Octave where a package provides them).
%                'load' is GNU Octave's own HDF5 reader (load -hdf5), which
%                reads datasets but not attributes: the attributes are then
%                taken from the h5dump program (Debian: hdf5-tools) when it
%                is on the PATH; else the times come from the DT and INDAT
%                files beside the HDF5 file (with a warning, sph:noTimes),
%                np, nb, nbf from the kind datasets, and step, dt are NaN.
%     'H5dump'   false: do not use h5dump even when it is there (default
%                true; for 'Method', 'load')
%
%   Result H: a struct with fields
%     file, np, nb, nbf, code_version, git_revision, build_mode, precision,
%     attributes (every root attribute, by name; 'i_periodicOBs(1)' becomes
%                 i_periodicOBs_1), indat (the INDAT fields, as sph_read_indat
%                 gives them, when all are there; else [])
%     all_numbers, all_times, numbers, time  (as sph_read_run)
%     snap  (1 x k struct array: file, number, n, time, step, dt, x, z, u, w,
%            rho, p, m (double columns), nb, nbf, kind (int8),
%            out_of_domain (logical), bodies) -- the fields of sph_read_part's
%            result, so sph_plot_snapshot and sph_animate take it too;
%            bodies: [] or, in a run with floating bodies, a struct of
%            columns (one row per body) xc, zc, u, w, omega, angle, first,
%            last (the body_* datasets; sph_read_bodies gathers them)
%     method  ('h5read' or 'load')
%
%   Example:
%     h = sph_read_h5('run/Case1');
%     s = h.snap(end);
%     sph_plot_snapshot(s, 'Quantity', 'p', 'File', 'p.png');
%
%   See also SPH_READ_RUN, SPH_READ_PART, SPH_ANIMATE.
me = 'sph_read_h5';
if nargin < 1 || ~ischar(file)
  error('sph:args', '%s: usage: h = sph_read_h5(FILE_OR_RUNDIR, ...)', me);
end
o = sph_opts(me, struct('Numbers', [], 'Load', true, 'Method', 'auto', 'H5dump', true), varargin);
if exist(file, 'dir') == 7
  f = fullfile(file, 'PART.h5');
  if exist(f, 'file') ~= 2 && exist([f '.partial'], 'file') == 2
    warning('sph:partial', '%s: %s has no PART.h5 (yet): reading PART.h5.partial', me, file);
    f = [f '.partial'];
  end
  file = f;
end
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
have_h5read = exist('h5info') >= 2 && exist('h5read') >= 2; %#ok<EXIST>
method = lower(o.Method);
switch method
  case 'auto'
    if have_h5read
      method = 'h5read';
    else
      method = 'load';
    end
  case 'h5read'
    if ~have_h5read
      error('sph:noHDF5', '%s: h5info/h5read are not available here (GNU Octave has no h5read; use ''Method'', ''load'')', me);
    end
  case 'load'
  otherwise
    error('sph:options', '%s: Method: expected ''auto'', ''h5read'' or ''load'', got ''%s''', me, o.Method);
end
if strcmp(method, 'h5read')
  [attrs, groups] = meta_h5info(file);
else
  if ~sph_is_octave()
    error('sph:noHDF5', '%s: ''Method'', ''load'' needs GNU Octave', me);
  end
  [attrs, groups] = meta_h5dump(file, o.H5dump);
end

h = struct();
h.file = file;
h.method = method;
h.attributes = attrs;
h.np = att(attrs, 'np', NaN);
h.nb = att(attrs, 'nb', NaN);
h.nbf = att(attrs, 'nbf', NaN);
h.code_version = att(attrs, 'code_version', '');
h.git_revision = att(attrs, 'git_revision', '');
h.build_mode = att(attrs, 'build_mode', '');
h.precision = att(attrs, 'precision', '');
h.indat = indat_from(attrs);

% the snapshot list and its times
data = [];
if strcmp(method, 'load')
  data = load_octave(file, me);
  if isempty(groups)
    groups = groups_from_load(data);
  end
end
nums = [groups.number];
[nums, order] = sort(nums);
groups = groups(order);
times = [groups.time];
if any(isnan(times))
  times = times_from_dt(file, nums, times, me);
  for k = 1:numel(groups)
    groups(k).time = times(k);
  end
end
h.all_numbers = nums;
h.all_times = times;
if isempty(o.Numbers)
  sel = 1:numel(nums);
else
  [ok, sel] = ismember(o.Numbers(:)', nums);
  if ~all(ok)
    bad = o.Numbers(~ok);
    error('sph:noSnapshot', '%s: %s has no /snapshot_%04d', me, file, bad(1));
  end
end
h.numbers = nums(sel);
h.time = times(sel);
h.snap = [];
if ~o.Load
  return;
end
c = cell(1, numel(sel));
for k = 1:numel(sel)
  g = groups(sel(k));
  if strcmp(method, 'h5read')
    rd = @(name) h5read(file, [g.path '/' name]);
  else
    gs = data.(g.name);
    rd = @(name) field_of(gs, name, file, g.path, me);
  end
  c{k} = read_snapshot(rd, g, file, me);
end
h.snap = [c{:}];
% np, nb, nbf from the kinds when the attributes could not be read
if ~isempty(h.snap)
  s = h.snap(1);
  if isnan(h.np)
    h.np = s.n;
  end
  if isnan(h.nb)
    h.nb = s.nb;
  end
  if isnan(h.nbf)
    h.nbf = s.nbf;
  end
end
end

% ---------------------------------------------------------------- metadata

function [attrs, groups] = meta_h5info(file)
info = h5info(file);
attrs = attrs_struct(info.Attributes);
groups = empty_groups();
for i = 1:numel(info.Groups)
  g = info.Groups(i);
  [~, name] = fileparts(g.Name);
  num = snapshot_number(name);
  if isnan(num)
    continue;
  end
  a = attrs_struct(g.Attributes);
  groups(end + 1) = struct('name', name, 'path', g.Name, 'number', num, ... %#ok<AGROW>
                           'time', att(a, 'time', NaN), 'step', att(a, 'step', NaN), ...
                           'dt', att(a, 'dt', NaN));
end
end

function a = attrs_struct(list)
a = struct();
for i = 1:numel(list)
  v = list(i).Value;
  if iscell(v) && numel(v) == 1
    v = v{1};
  end
  if ischar(v)
    v = deblank(strrep(v, char(0), ' '));
  elseif isnumeric(v)
    v = double(v);
  end
  a.(valid_name(list(i).Name)) = v;
end
end

function [attrs, groups] = meta_h5dump(file, use)
% Attributes through the h5dump program, when there is one (and USE).
attrs = struct();
groups = empty_groups();
if ~use
  return;
end
if ispc()
  quiet = ' 2>NUL';
else
  quiet = ' 2>/dev/null';
end
[st, ~] = system(['h5dump --version' quiet]);
if st ~= 0
  return;
end
[st, out] = system(sprintf('h5dump -A -m %%.17g "%s"', file));
if st ~= 0
  warning('sph:h5dump', 'sph_read_h5: h5dump -A failed on %s: attributes not read', file);
  return;
end
lines = regexp(out, '\n', 'split');
stack = {};   % kind:name of the open blocks
cur = '';     % the attribute being read
bygroup = struct();
for i = 1:numel(lines)
  s = strtrim(lines{i});
  if isempty(s)
    continue;
  end
  if strcmp(s, '}')
    if ~isempty(stack)
      if strncmp(stack{end}, 'ATTRIBUTE:', 10)
        cur = '';
      end
      stack(end) = [];
    end
    continue;
  end
  tok = regexp(s, '^(GROUP|DATASET|ATTRIBUTE) "([^"]*)" \{$', 'tokens', 'once');
  if ~isempty(tok)
    stack{end + 1} = [tok{1} ':' tok{2}]; %#ok<AGROW>
    if strcmp(tok{1}, 'ATTRIBUTE')
      cur = tok{2};
    end
    continue;
  end
  if s(end) == '{'
    stack{end + 1} = 'OTHER:'; %#ok<AGROW>
    continue;
  end
  val = regexp(s, '^\(0\): (.*)$', 'tokens', 'once');
  if isempty(val) || isempty(cur)
    continue;
  end
  % the owner: the innermost GROUP or DATASET around the attribute
  owner = '';
  for k = numel(stack) - 1:-1:1
    if strncmp(stack{k}, 'DATASET:', 8)
      owner = 'dataset';
      break;
    elseif strncmp(stack{k}, 'GROUP:', 6)
      owner = stack{k}(7:end);
      break;
    end
  end
  if isempty(owner) || strcmp(owner, 'dataset')
    continue;
  end
  v = val{1};
  if ~isempty(v) && v(1) == '"'
    v = regexprep(v, '^"(.*)"$', '$1');
  else
    v = str2double(v);
  end
  if strcmp(owner, '/')
    attrs.(valid_name(cur)) = v;
  else
    key = valid_name(owner);
    if ~isfield(bygroup, key)
      bygroup.(key) = struct('name', owner, 'a', struct());
    end
    bygroup.(key).a.(valid_name(cur)) = v;
  end
end
keys = fieldnames(bygroup);
for i = 1:numel(keys)
  b = bygroup.(keys{i});
  [~, name] = fileparts(b.name);
  num = snapshot_number(name);
  if isnan(num)
    continue;
  end
  groups(end + 1) = struct('name', name, 'path', ['/' name], 'number', num, ... %#ok<AGROW>
                           'time', att(b.a, 'time', NaN), 'step', att(b.a, 'step', NaN), ...
                           'dt', att(b.a, 'dt', NaN));
end
end

function groups = groups_from_load(data)
groups = empty_groups();
names = fieldnames(data);
for i = 1:numel(names)
  num = snapshot_number(names{i});
  if ~isnan(num)
    groups(end + 1) = struct('name', names{i}, 'path', ['/' names{i}], 'number', num, ... %#ok<AGROW>
                             'time', NaN, 'step', NaN, 'dt', NaN);
  end
end
end

function g = empty_groups()
g = struct('name', {}, 'path', {}, 'number', {}, 'time', {}, 'step', {}, 'dt', {});
end

function num = snapshot_number(name)
tok = regexp(name, '^snapshot_(\d+)$', 'tokens', 'once');
if isempty(tok)
  num = NaN;
else
  num = str2double(tok{1});
end
end

function times = times_from_dt(file, nums, times, me)
% Without time attributes: the DT (and INDAT) files beside the HDF5 file,
% told apart as sph_read_run does (an HDF5-only run has the DETPART rows
% in DT but no DETPART files).
d = fileparts(file);
dtfile = fullfile(d, 'DT');
if exist(dtfile, 'file') ~= 2
  warning('sph:noTimes', ['%s: %s: time attributes not readable here (install h5dump, Debian ' ...
                          'package hdf5-tools, or use MATLAB) and no DT file beside it: times are NaN'], ...
          me, file);
  return;
end
indat = [];
if exist(fullfile(d, 'INDAT'), 'file') == 2
  indat = sph_read_indat(d);
end
has_final = exist(fullfile(d, 'EPART'), 'file') == 2;
tpart = sph_output_times(sph_read_dt(dtfile), indat, max([nums 0]), Inf, has_final, d, me);
for k = 1:numel(nums)
  if isnan(times(k)) && nums(k) >= 1
    times(k) = tpart(nums(k));
  end
end
warning('sph:noTimes', '%s: %s: time attributes not read (h5dump not used); times taken from %s', ...
        me, file, dtfile);
end

function v = att(a, name, default)
if isfield(a, name)
  v = a.(name);
else
  v = default;
end
end

function n = valid_name(name)
n = regexprep(name, '\((\d+)\)', '_$1');
n = regexprep(n, '[^A-Za-z0-9_]', '_');
if isempty(n) || ~isletter(n(1))
  n = ['a_' n];
end
end

function k = indat_from(attrs)
% the INDAT fields, when the file has them all
names = {'i_kernel', 'i_algorithm', 'i_densityFilter', 'i_viscos', 'iBC', ...
         'i_periodicOBs_1', 'i_periodicOBs_2', 'i_periodicOBs_3', 'lattice', 'i_EoS', ...
         'h_SWL', 'B', 'gamma', 'coef', 'eps', 'rho0', 'viscos_val', 'visc_wall', ...
         'vlx', 'vly', 'vlz', 'dx', 'dy', 'dz', 'h', 'np', 'nb', 'nbf', 'ivar_dt', 'dt', ...
         'tmax', 'out', 'trec_ini', 'dtrec_det', 't_sta_det', 't_end_det', 'i_restartRun', ...
         'CFL_number', 'TE0', 'i_kernelcorrection', 'iRiemannSolver', 'iTVD', 'beta_lim', ...
         'i_vort', 'ndt_VerletPerform', 'ndt_FilterPerform', 'ndt_DBCPerform'};
k = [];
if ~all(isfield(attrs, names))
  return;
end
k = struct();
for i = 1:numel(names)
  if strncmp(names{i}, 'i_periodicOBs', 13)
    continue;
  end
  k.(names{i}) = attrs.(names{i});
end
k.i_periodicOBs = [attrs.i_periodicOBs_1, attrs.i_periodicOBs_2, attrs.i_periodicOBs_3];
end

% ---------------------------------------------------------------- datasets

function data = load_octave(file, me)
try
  data = load('-hdf5', file);
catch err
  error('sph:noHDF5', ['%s: %s: this Octave cannot read the HDF5 file (%s). Read it in MATLAB, ' ...
                       'or install an Octave package that provides h5read'], me, file, err.message);
end
end

function v = field_of(gs, name, file, path, me)
if ~isstruct(gs) || ~isfield(gs, name)
  error('sph:badFile', '%s: %s: %s has no dataset %s', me, file, path, name);
end
v = gs.(name);
end

function s = read_snapshot(rd, g, file, me)
rho = double(rd('density'));
n = numel(rho);
pos = two_columns(double(rd('position')), n, file, g.path, 'position', me);
vel = two_columns(double(rd('velocity')), n, file, g.path, 'velocity', me);
pr = double(rd('pressure'));
m = double(rd('mass'));
kind = int8(rd('kind'));
ood = rd('out_of_domain');
if numel(pr) ~= n || numel(m) ~= n || numel(kind) ~= n || numel(ood) ~= n
  error('sph:badFile', '%s: %s: %s: the datasets do not all have %d rows', me, file, g.path, n);
end
s = struct();
s.file = [file ':' g.path];
s.number = g.number;
s.n = n;
s.time = g.time;
s.step = g.step;
s.dt = g.dt;
s.x = pos(:, 1);
s.z = pos(:, 2);
s.u = vel(:, 1);
s.w = vel(:, 2);
s.rho = rho(:);
s.p = pr(:);
s.m = m(:);
s.kind = kind(:);
s.nb = sum(kind(:) < 2);
s.nbf = sum(kind(:) == 0);
s.out_of_domain = logical(ood(:));
% the floating bodies, where the run has them (empty otherwise)
s.bodies = [];
try
  bc = double(rd('body_centre'));
catch
  bc = [];
end
if ~isempty(bc)
  nb = numel(bc) / 2;
  c = two_columns(bc, nb, file, g.path, 'body_centre', me);
  v = two_columns(double(rd('body_velocity')), nb, file, g.path, 'body_velocity', me);
  k = two_columns(double(rd('body_particles')), nb, file, g.path, 'body_particles', me);
  b = struct();
  b.xc = c(:, 1);
  b.zc = c(:, 2);
  b.u = v(:, 1);
  b.w = v(:, 2);
  b.omega = reshape(double(rd('body_angular_velocity')), [], 1);
  b.angle = reshape(double(rd('body_angle')), [], 1);
  b.first = k(:, 1);
  b.last = k(:, 2);
  if numel(b.omega) ~= nb || numel(b.angle) ~= nb
    error('sph:badFile', '%s: %s: %s: the body datasets do not all have %d rows', me, file, ...
          g.path, nb);
  end
  s.bodies = b;
end
end

function c = two_columns(a, n, file, path, name, me)
% an n x 2 dataset in C order arrives as 2 x n (MATLAB, Octave)
if isequal(size(a), [2 n])
  c = a';
elseif isequal(size(a), [n 2])
  c = a;
else
  error('sph:badFile', '%s: %s: %s/%s: expected %d x 2 values, got %s', me, file, path, name, ...
        n, mat2str(size(a)));
end
end
