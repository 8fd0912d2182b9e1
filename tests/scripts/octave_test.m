function octave_test(mdir, rundir, outdir, logfile, h5file)
% OCTAVE_TEST  Exercise every function of matlab/ on a short run (tests/scripts/octave.sh).
%   OCTAVE_TEST(MDIR, RUNDIR, OUTDIR, LOGFILE, H5FILE): MDIR the matlab/
%   folder, RUNDIR a run of sphsolve (with DETPART files), OUTDIR where the
%   PNGs go (and OUTDIR/manifest.txt: one 'file width height' line per PNG,
%   for the shell script to check), LOGFILE sphsolve's progress lines (the
%   independent record of the PART times), H5FILE the run's PART.h5
%   (sphsolve --output legacy,hdf5) or '' when there is none. Errors out at
%   the first failed check.
addpath(mdir);
nchecks = 0;
manifest = {};
least = [Inf Inf Inf];   % the fewest colours; the least colourful share: snapshots, line plots

% ---- matlabin, INDAT, IPART
mi = sph_read_matlabin(rundir);
k = sph_read_indat(rundir);
check(mi.np == k.np && mi.nb == k.nb && mi.nbf == k.nbf, 'matlabin and INDAT agree on np, nb, nbf');
check(abs(k.tmax - 0.045) < 1e-7 && abs(k.out - 0.01) < 1e-7, 'INDAT tmax and out as edited');
check(numel(k.i_periodicOBs) == 3 && numel(k.names) == 47, 'INDAT: 47 values');
ipfile = fullfile(rundir, 'IPART');
ip = sph_read_part(ipfile);
check(ip.n == mi.np, sprintf('IPART has np = %d rows (got %d)', mi.np, ip.n));
check(ip.nb == mi.nb && ip.nbf == mi.nbf, 'IPART: nb and nbf taken from matlabin');
check(sum(ip.kind == 0) == mi.nbf && sum(ip.kind == 1) == mi.nb - mi.nbf && ...
      sum(ip.kind == 2) == mi.np - mi.nb, 'IPART: kinds from nb, nbf');
% values against an independent parse of some lines
lines = read_lines(ipfile);
for i = unique([1, mi.nbf, mi.nb, mi.nb + 1, round(mi.np / 2), mi.np])
  ref = str2double(regexp(strtrim(lines{i}), '\s+', 'split'));
  got = [ip.x(i) ip.z(i) ip.u(i) ip.w(i) ip.rho(i) ip.p(i) ip.m(i)];
  check(isequal(ref, got), sprintf('IPART line %d read as written', i));
end
check(all(ip.rho > 0) && all(ip.m > 0), 'IPART: densities and masses positive');
[~, A] = sph_read_part(ipfile, 'nb', mi.nb);
check(isequal(size(A), [mi.np 7]), 'the matrix output is np x 7');

% ---- Fortran number forms and error messages
tmp = fullfile(outdir, 'fortran_forms');
fid = fopen(tmp, 'w');
fprintf(fid, '  0.12345678-100  0.10000000D+01 -0.25000000E+00  0.00000000E+00  0.10000000E+04  0.12345678+101  0.45000000E+00\n');
fprintf(fid, '  0.10000000E+01  0.20000000E+01  0.30000000E+01  0.40000000E+01  0.50000000E+01  0.60000000E+01  0.70000000E+01\n');
fprintf(fid, ' -0.50000000-100  0.25000000d-01 -0.10000000D-99  1.5 -2  0.10000000+100             NaN\n');
fclose(fid);
s = sph_read_part(tmp);
check(s.n == 3 && s.x(3) == -0.5e-100 && s.z(3) == 0.025 && s.u(3) == -0.1e-99 && ...
      s.w(3) == 1.5 && s.rho(3) == -2 && s.p(3) == 1e99 && isnan(s.m(3)), ...
      'Fortran forms: negative mantissas, d exponents, plain numbers, NaN');
check(abs(s.x(1) / 0.12345678e-100 - 1) < 1e-15 && s.z(1) == 1 && ...
      s.u(1) == -0.25 && s.w(1) == 0 && s.rho(1) == 1000 && ...
      abs(s.p(1) / 0.12345678e101 - 1) < 1e-15 && s.m(1) == 0.45 && ...
      isequal([s.x(2) s.z(2) s.u(2) s.w(2) s.rho(2) s.p(2) s.m(2)], 1:7), ...
      'Fortran forms: 3-digit exponents without E, D exponents');
check(isempty(s.kind) && isnan(s.nb), 'no matlabin beside the file: kinds unknown');
fid = fopen(tmp, 'a');
fprintf(fid, '  0.10000000E+01  0.20000000E+01  oops\n');
fclose(fid);
msg = error_of(@() sph_read_part(tmp));
check(~isempty(strfind(msg, [tmp ':4:'])), ['a bad line is named: ' msg]);
msg = error_of(@() sph_read_part(fullfile(rundir, 'PART_9999')));
check(~isempty(strfind(msg, 'PART_9999')), ['a missing file is named: ' msg]);
msg = error_of(@() sph_read_run(rundir, 'Bogus', 1));
check(~isempty(strfind(msg, 'Bogus')) && ~isempty(strfind(msg, 'Numbers')), ...
      ['an unknown option is named, the known ones listed: ' msg]);
msg = error_of(@() sph_read_part(ipfile, 'np', 3));
check(~isempty(strfind(msg, 'expected 3 particle rows')), ['np is checked: ' msg]);

% ---- DT, ENERGY
d = sph_read_dt(rundir);
nparts = numel(dir(fullfile(rundir, 'PART_*')));
ndet = numel(dir(fullfile(rundir, 'DETPART_*')));
check(nparts >= 3, sprintf('the run has PART files (%d)', nparts));
check(ndet >= 1, sprintf('the run has DETPART files (%d)', ndet));
check(strcmp(d.header, ' time dt1 dt2 dt_new'), 'DT header');
check(d.n == nparts + ndet + 1, sprintf('DT: one row per PART, DETPART and EPART (%d rows for %d + %d + 1)', ...
                                        d.n, nparts, ndet));
check(all(isfinite([d.time; d.dt1; d.dt2; d.dt_new])) && all(d.dt_new > 0) && ...
      all(diff(d.time) >= 0), 'DT: finite, positive steps, times non-decreasing');
e = sph_read_energy(rundir);
check(e.n >= 2 && isequal(size(e.data), [e.n 7]) && all(isfinite(e.data(:))), ...
      'ENERGY: finite rows of 7 columns');
check(e.time(1) == 0 && e.ep_fluid(1) > 0 && all(e.ek_fluid >= 0), 'ENERGY: starts at t = 0');
check(max(abs(e.total_fluid - e.total_fluid(1))) < 0.01 * abs(e.total_fluid(1)), ...
      'ENERGY: the fluid energy changes by less than 1 %');

% ---- the whole run
run = sph_read_run(rundir, 'Detailed', true, 'Final', true);
check(isequal(run.numbers, 1:nparts) && numel(run.snap) == nparts, 'every PART file read');
check(run.np == mi.np && run.nb == mi.nb, 'run: np and nb from matlabin');
logt = progress_times(logfile, nparts);
check(max(abs(run.time - logt) ./ max(abs(logt), 1e-3)) < 2e-6, ...
      sprintf('PART times from DT match sphsolve''s progress lines (max rel. diff %.2g)', ...
              max(abs(run.time - logt) ./ max(abs(logt), 1e-3))));
check(all(abs([run.snap.time] - run.time) == 0), 'snap(k).time is time(k)');
check(numel(run.detail) == ndet && all(isfinite([run.detail.time])) && ...
      all([run.detail.time] >= k.t_sta_det - 1e-6) && all([run.detail.time] <= k.t_end_det + 1e-6), ...
      'DETPART files read, their times inside the detailed-output window');
alltimes = sort([run.time, run.detail.time, run.final.time]);
check(max(abs(alltimes(:) - d.time(:))) == 0, 'PART, DETPART and EPART times are the DT rows');
check(abs(run.final.time - d.time(end)) == 0 && run.final.n == mi.np, 'EPART: the last DT row');
fixed = ip.kind == 0;
for j = 1:nparts
  sj = run.snap(j);
  check(sj.n == mi.np && isequal(sj.kind, ip.kind) && sj.number == j, ...
        sprintf('PART_%04d: np rows, kinds', j));
  check(max(abs([sj.x(fixed) - ip.x(fixed); sj.z(fixed) - ip.z(fixed)])) <= 1e-7 * max(abs(ip.x)), ...
        sprintf('PART_%04d: fixed boundary particles where IPART put them', j));
  check(max(abs(sj.m - ip.m)) <= 1e-7 * max(ip.m), sprintf('PART_%04d: masses as in IPART', j));
  check(all(isfinite([sj.x; sj.z; sj.u; sj.w; sj.rho; sj.p])) && all(sj.rho > 0), ...
        sprintf('PART_%04d: finite values', j));
end
check(max(abs(run.snap(end).u(ip.kind == 2))) > 0, 'the fluid moves');
meta = sph_read_run(rundir, 'Load', false);
check(isempty(meta.snap) && isequal(meta.time, run.time), '''Load'', false: times only');
sub = sph_read_run(rundir, 'Numbers', [nparts 1]);
check(isequal([sub.snap.number], [nparts 1]) && sub.time(1) == run.time(end), '''Numbers'' picks files');

% ---- plots
% the least share of colourful pixels (max - min of R, G, B > 50) a PNG
% must have: the data are drawn in colour, axes, text and boundary
% particles in black and grey. Measured with the gnuplot toolkit: the
% snapshots here 6-15 %, the same plot without particles 1.9 % (its
% colorbar); energy and dt 0.3-0.5 %, without data 0.02 %.
snapshot = 0.03;
lineplot = 0.001;
sz = [640 480];
for q = {'speed', 'u', 'w', 'p', 'rho'}
  f = fullfile(outdir, ['snapshot_' q{1} '.png']);
  sph_plot_snapshot(run.snap(end), 'Quantity', q{1}, 'File', f, 'Size', sz);
  png_ok(f, sz, snapshot);
end
f = fullfile(outdir, 'snapshot_dir_number.png');
sph_plot_snapshot(rundir, 2, 'Quantity', 'p', 'File', f, 'Size', [500 300], 'CLim', [0 5000]);
png_ok(f, [500 300], snapshot);
f = fullfile(outdir, 'ipart.png');
sph_plot_snapshot(ip, 'File', f, 'Size', [400 400], 'Quantity', 'rho', 'Boundaries', false);
png_ok(f, [400 400], snapshot);
fig = sph_plot_snapshot(run.snap(1), 'Visible', 'off');
check(ishandle(fig), 'a figure handle is returned');
close(fig);
f = fullfile(outdir, 'energy.png');
sph_plot_energy(e, 'File', f, 'Size', [800 400], 'Part', 'both');
png_ok(f, [800 400], lineplot);
f = fullfile(outdir, 'energy_dir.png');
sph_plot_energy(rundir, 'File', f);
png_ok(f, [800 600], lineplot);
f = fullfile(outdir, 'dt.png');
sph_plot_dt(rundir, 'File', f, 'Size', [700 500]);
png_ok(f, [700 500], lineplot);
fdir = fullfile(outdir, 'frames');
lastwarn('');
[files, video] = sph_animate(run, 'Dir', fdir, 'Size', [320 240], 'Quantity', 'speed', ...
                             'Video', fullfile(outdir, 'run.avi'));
check(numel(files) == nparts, 'one frame per PART file');
for j = 1:numel(files)
  check(strcmp(files{j}, fullfile(fdir, sprintf('frame_%04d.png', j))), 'frames numbered in order');
  png_ok(files{j}, [320 240], snapshot);
end
[~, wid] = lastwarn();
check(~isempty(video) || strcmp(wid, 'sph:noVideo'), 'a video, or a warning saying why not');
if ~isempty(video)
  vd = dir(video);
  check(numel(vd) == 1 && vd.bytes > 1000, 'the video exists');
  fprintf('octave_test: video written: %s (%d bytes)\n', video, vd.bytes);
end
files2 = sph_animate(rundir, 'Dir', fdir, 'Numbers', [1 2], 'Quantity', 'p', 'Size', [320 240]);
check(numel(files2) == 2 && numel(dir(fullfile(fdir, 'frame_*.png'))) == 2, ...
      'a shorter series replaces the frames of a longer one');
keep = true(size(manifest, 1), 1);
for i = 1:size(manifest, 1)
  keep(i) = exist(manifest{i, 1}, 'file') == 2;
end
manifest = manifest(keep, :);
for j = 1:numel(files2)
  png_ok(files2{j}, [320 240], snapshot);
end

% ---- HDF5 (when the run has one): the same run written by sphsolve --output hdf5
if ~isempty(h5file)
  h = sph_read_h5(h5file);
  [st, ~] = system('h5dump --version 2>/dev/null');
  fprintf('octave_test: HDF5 read with method %s (h5dump %s)\n', h.method, ...
          ternary(st == 0, 'used for the attributes', 'not installed: times from DT'));
  check(isequal(h.numbers, run.numbers), 'HDF5: one snapshot per PART file');
  check(h.np == mi.np && h.nb == mi.nb && h.nbf == mi.nbf, 'HDF5: np, nb, nbf');
  check(max(abs(h.time - run.time) ./ max(abs(run.time), 1e-3)) < 1e-6, 'HDF5: times as DT');
  if st == 0
    % the attributes, through h5dump
    check(strcmp(h.precision, 'double') || strcmp(h.precision, 'single'), ...
          ['HDF5: precision attribute: ' h.precision]);
    check(~isempty(h.code_version) && ~isempty(h.build_mode), 'HDF5: code_version, build_mode');
    check(isstruct(h.indat) && h.indat.np == k.np && abs(h.indat.tmax - k.tmax) < 1e-6 && ...
          isequal(h.indat.i_periodicOBs, k.i_periodicOBs), 'HDF5: the INDAT attributes');
    check(all(isfinite([h.snap.step])) && all(diff([h.snap.step]) > 0) && all([h.snap.dt] > 0), ...
          'HDF5: step and dt attributes');
    % without h5dump: the times from DT and INDAT beside the file
    lastwarn('');
    h2 = sph_read_h5(h5file, 'H5dump', false, 'Load', false);
    [~, wid] = lastwarn();
    check(strcmp(wid, 'sph:noTimes') && isempty(h2.snap) && isequal(h2.numbers, h.numbers), ...
          'HDF5 without h5dump: a warning, the snapshot list');
    check(max(abs(h2.time - h.time) ./ h.time) < 1e-6, ...
          sprintf('HDF5 without h5dump: times from DT as the time attributes (max rel. diff %.2g)', ...
                  max(abs(h2.time - h.time) ./ h.time)));
  end
  maxrel = 0;
  for j = 1:numel(h.snap)
    a = h.snap(j);
    b = run.snap(j);
    check(a.n == b.n && isequal(a.kind, b.kind) && ~any(a.out_of_domain) && a.number == b.number, ...
          sprintf('HDF5 snapshot %d: rows, kinds', j));
    for c = {'x', 'z', 'u', 'w', 'rho', 'p', 'm'}
      % PART files hold 8 significant digits (e16.8): equal to within their rounding
      va = a.(c{1});
      vb = b.(c{1});
      err = abs(va - vb);
      lim = 5.01e-8 * abs(vb) + 1e-12 * max(abs(vb));
      check(all(err <= lim), sprintf('HDF5 snapshot %d: %s as in PART_%04d (max abs. diff %.3g)', ...
                                     j, c{1}, j, max(err)));
      nz = vb ~= 0;
      maxrel = max([maxrel; err(nz) ./ abs(vb(nz))]);
    end
  end
  fprintf('octave_test: HDF5 equals the PART files to %.2g (relative)\n', maxrel);
  f = fullfile(outdir, 'snapshot_h5.png');
  sph_plot_snapshot(h.snap(end), 'File', f, 'Size', sz);
  png_ok(f, sz, snapshot);
  hdir = fullfile(outdir, 'frames_h5');
  files3 = sph_animate(h5file, 'Dir', hdir, 'Numbers', h.numbers(end), 'Size', [320 240], ...
                       'Prefix', 'h5_');
  check(numel(files3) == 1 && strcmp(files3{1}, fullfile(hdir, 'h5_0001.png')), ...
        'sph_animate of the HDF5 file: the frames asked for, with the prefix');
  png_ok(files3{1}, [320 240], snapshot);
else
  fprintf('octave_test: no HDF5 output to read: sph_read_h5 not tested\n');
end

fid = fopen(fullfile(outdir, 'manifest.txt'), 'w');
for i = 1:size(manifest, 1)
  fprintf(fid, '%s %d %d\n', manifest{i, 1}, manifest{i, 2}, manifest{i, 3});
end
fclose(fid);
fprintf(['octave_test: PNGs: at least %d colours; colourful pixels at least %.2f %% ' ...
         '(snapshots), %.2f %% (line plots)\n'], least(1), 100 * least(2), 100 * least(3));
fprintf('octave_test: ok: %d checks passed, %d PNGs (graphics toolkit %s, Octave %s)\n', ...
        nchecks, size(manifest, 1), graphics_toolkit(), OCTAVE_VERSION);

  function check(ok, what)
    nchecks = nchecks + 1;
    if ~ok
      error('octave_test:fail', 'FAIL: %s', what);
    end
  end

  function png_ok(file, sz, mincolour)
    check(exist(file, 'file') == 2, ['written: ' file]);
    img = imread(file);
    check(size(img, 1) == sz(2) && size(img, 2) == sz(1), ...
          sprintf('%s: %d x %d pixels (got %d x %d)', file, sz(1), sz(2), size(img, 2), size(img, 1)));
    % not blank: many colours, pixel values that vary, some pixels that
    % are not the background, and enough colourful ones (the data)
    c = double(reshape(img, [], size(img, 3)));
    check(size(c, 2) == 3, sprintf('%s: an RGB image', file));
    code = c * [65536; 256; 1];
    ncol = numel(unique(code));
    share = mean(code ~= mode(code));
    colourful = mean(max(c, [], 2) - min(c, [], 2) > 50);
    sd = std(c(:));
    check(ncol > 10 && sd > 1 && share > 0.01 && colourful > mincolour, ...
          sprintf(['%s: not blank (%d colours, %.1f %% not the background, %.2f %% ' ...
                   'colourful (> %.2f %%), std %.1f)'], ...
                  file, ncol, 100 * share, 100 * colourful, 100 * mincolour, sd));
    if mincolour == snapshot
      least = min(least, [ncol colourful Inf]);
    else
      least = min(least, [Inf Inf colourful]);
    end
    manifest(end + 1, :) = {file, sz(1), sz(2)};
  end
end

function msg = error_of(f)
msg = '';
try
  f();
catch err
  msg = err.message;
end
if isempty(msg)
  error('octave_test:fail', 'FAIL: expected an error');
end
end

function lines = read_lines(file)
fid = fopen(file, 'r');
txt = fread(fid, Inf, '*char')';
fclose(fid);
lines = regexp(txt, '\n', 'split');
end

function t = progress_times(logfile, n)
% sphsolve's progress lines: 'PART_0001  t = 0.02032921   step ...'
txt = fileread(logfile);
tok = regexp(txt, 'PART_(\d+)\s+t = (\S+)', 'tokens');
t = nan(1, n);
for i = 1:numel(tok)
  k = str2double(tok{i}{1});
  if k >= 1 && k <= n
    t(k) = str2double(tok{i}{2});
  end
end
if any(isnan(t))
  error('octave_test:fail', 'FAIL: %s: no progress line for some PART files', logfile);
end
end

function v = ternary(c, a, b)
if c
  v = a;
else
  v = b;
end
end
