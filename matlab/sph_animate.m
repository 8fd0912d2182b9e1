function [files, video] = sph_animate(src, varargin)
% SPH_ANIMATE  Animate a run: one PNG per snapshot, and a video where possible.
%
%   FILES = SPH_ANIMATE(RUNDIR)
%   FILES = SPH_ANIMATE(H5FILE)                  the HDF5 output (sph_read_h5)
%   FILES = SPH_ANIMATE(RUN)                     from sph_read_run or sph_read_h5
%   [FILES, VIDEO] = SPH_ANIMATE(..., 'Quantity', 'p', 'Dir', 'frames', ...
%                                'Video', 'run.avi')
%
%   Draws every snapshot with sph_plot_snapshot into one invisible figure
%   and prints it to DIR/frame_0001.png, frame_0002.png, ... (numbered in
%   order, whatever the PART numbers), all with the same colour limits and
%   axes, so the frames can be compared. getframe is not used: it fails
%   without a display. With 'Video', the PNGs are also joined into a video:
%   with VideoWriter where it exists (MATLAB), else with the ffmpeg program
%   when it is on the PATH; otherwise a warning says so and only the PNGs
%   are written.
%
%   Arguments:
%     RUNDIR  a run directory (sph_read_run reads it); H5FILE a .h5 file;
%     RUN     a struct with a field snap (a struct array of snapshots), or
%             such a struct array itself
%
%   Options (name/value):
%     'Quantity'   'speed' (default), 'u', 'w', 'p' or 'rho'
%     'Dir'        folder for the PNGs (default RUNDIR/frames, or 'frames'
%                  in the current folder); created if needed. Frames left
%                  there by a longer earlier animation with the same prefix
%                  are removed, so that the series is exactly this one
%     'Prefix'     file name prefix (default 'frame_')
%     'Size'       [width height] in pixels (default [800 600])
%     'Numbers'    PART (snapshot) numbers to animate (default: all)
%     'CLim'       colour limits (default: the fluid's range over all frames)
%     'XLim', 'ZLim'  axis limits (default: the extent over all frames)
%     'Colormap', 'MarkerSize', 'Boundaries'  as for sph_plot_snapshot
%     'Video'      video file to write, .avi or .mp4 (default: none)
%     'FrameRate'  frames per second of the video (default 10)
%     'Verbose'    true: print one line per frame (default false)
%
%   Results: FILES, a cell array of the PNG paths; VIDEO, the video's path
%   ('' when none was written).
%
%   Example:
%     files = sph_animate('run/Case1', 'Quantity', 'speed', 'Size', [960 540], ...
%                         'Video', 'run/Case1/speed.avi');
%
%   See also SPH_PLOT_SNAPSHOT, SPH_READ_RUN, SPH_READ_H5.
me = 'sph_animate';
if nargin < 1
  error('sph:args', '%s: usage: files = sph_animate(RUNDIR_OR_RUN, ...)', me);
end
o = sph_opts(me, struct('Quantity', 'speed', 'Dir', '', 'Prefix', 'frame_', ...
                        'Size', [800 600], 'Numbers', [], 'CLim', [], 'XLim', [], 'ZLim', [], ...
                        'Colormap', 'jet', 'MarkerSize', [], 'Boundaries', true, ...
                        'Video', '', 'FrameRate', 10, 'Verbose', false), varargin);
sz = sph_check_size(o.Size, me);
outdir = o.Dir;
if ischar(src)
  [~, ~, ext] = fileparts(src);
  if exist(src, 'dir') == 7
    if isempty(outdir)
      outdir = fullfile(src, 'frames');
    end
    run = sph_read_run(src, 'Numbers', o.Numbers);
  elseif any(strcmpi(ext, {'.h5', '.hdf5', '.partial'}))
    run = sph_read_h5(src, 'Numbers', o.Numbers);
  else
    error('sph:args', '%s: %s: expected a run directory or an HDF5 file', me, src);
  end
  snaps = run.snap;
elseif isstruct(src) && isfield(src, 'snap')
  snaps = src.snap;
elseif isstruct(src) && isfield(src, 'x')
  snaps = src;
else
  error('sph:args', '%s: expected a run directory, an HDF5 file, a run struct or snapshots', me);
end
if ~ischar(src) && ~isempty(o.Numbers)
  [ok, idx] = ismember(o.Numbers, [snaps.number]);
  if ~all(ok)
    error('sph:args', '%s: no snapshot number %d', me, o.Numbers(find(~ok, 1)));
  end
  snaps = snaps(idx);
end
if isempty(snaps)
  error('sph:noFile', '%s: no snapshot to animate', me);
end
if isempty(outdir)
  outdir = 'frames';
end
if exist(outdir, 'dir') ~= 7
  mkdir(outdir);
end

% the same colour scale and axes in every frame
clim = o.CLim;
xl = o.XLim;
zl = o.ZLim;
lo = Inf; hi = -Inf; x0 = Inf; x1 = -Inf; z0 = Inf; z1 = -Inf;
for k = 1:numel(snaps)
  s = snaps(k);
  v = sph_quantity(s, o.Quantity, me);
  shown = true(numel(s.x), 1);
  if isfield(s, 'out_of_domain') && numel(s.out_of_domain) == numel(s.x)
    shown = ~s.out_of_domain(:);
  end
  f = shown;
  if isfield(s, 'kind') && numel(s.kind) == numel(s.x)
    f = f & s.kind(:) == 2;
  end
  vf = v(f & isfinite(v));
  if ~isempty(vf)
    lo = min(lo, min(vf)); hi = max(hi, max(vf));
  end
  if ~o.Boundaries
    shown = f;
  end
  if any(shown)
    x0 = min(x0, min(s.x(shown))); x1 = max(x1, max(s.x(shown)));
    z0 = min(z0, min(s.z(shown))); z1 = max(z1, max(s.z(shown)));
  end
end
if isempty(clim) && isfinite(lo)
  clim = [lo hi];
end
if isempty(xl) && isfinite(x0)
  xl = [x0 x1] + 0.02 * max(x1 - x0, eps) * [-1 1];
end
if isempty(zl) && isfinite(z0)
  zl = [z0 z1] + 0.02 * max(z1 - z0, eps) * [-1 1];
end

files = cell(1, numel(snaps));
fig = sph_new_figure([], sz, 'off');
cleanup = onCleanup(@() close_if(fig));
for k = 1:numel(snaps)
  files{k} = fullfile(outdir, sprintf('%s%04d.png', o.Prefix, k));
  sph_plot_snapshot(snaps(k), 'Figure', fig, 'File', files{k}, 'Size', sz, ...
                    'Quantity', o.Quantity, 'CLim', clim, 'XLim', xl, 'ZLim', zl, ...
                    'Colormap', o.Colormap, 'MarkerSize', o.MarkerSize, ...
                    'Boundaries', o.Boundaries);
  if o.Verbose
    fprintf('%s: %s\n', me, files{k});
  end
end
% frames of an earlier, longer series with the same prefix
old = dir(fullfile(outdir, [o.Prefix '*.png']));
for i = 1:numel(old)
  tok = regexp(old(i).name, ['^' regexptranslate('escape', o.Prefix) '(\d{4,})\.png$'], ...
               'tokens', 'once');
  if ~isempty(tok) && str2double(tok{1}) > numel(snaps)
    delete(fullfile(outdir, old(i).name));
  end
end

video = '';
if ~isempty(o.Video)
  video = write_video(o.Video, files, fullfile(outdir, [o.Prefix '%04d.png']), ...
                      o.FrameRate, me);
end
end

function close_if(fig)
if ishandle(fig)
  close(fig);
end
end

function video = write_video(file, files, pattern, rate, me)
video = '';
[~, ~, ext] = fileparts(file);
why = '';
if exist('VideoWriter') >= 2 %#ok<EXIST>
  try
    if strcmpi(ext, '.mp4')
      v = VideoWriter(file, 'MPEG-4');
    else
      v = VideoWriter(file);
    end
    v.FrameRate = rate;
    open(v);
    for k = 1:numel(files)
      writeVideo(v, imread(files{k}));
    end
    close(v);
    video = file;
    return;
  catch err
    why = sprintf('VideoWriter failed (%s); ', err.message);
  end
end
if ispc()
  quiet = ' >NUL 2>NUL';
else
  quiet = ' >/dev/null 2>&1';
end
[st, ~] = system(['ffmpeg -version' quiet]);
if st == 0
  cmd = sprintf(['ffmpeg -y -loglevel error -framerate %g -i "%s" ' ...
                 '-vf "pad=ceil(iw/2)*2:ceil(ih/2)*2" -pix_fmt yuv420p "%s"'], ...
                rate, pattern, file);
  [st, out] = system(cmd);
  if st == 0 && exist(file, 'file') == 2
    video = file;
    return;
  end
  why = sprintf('%sffmpeg failed: %s; ', why, strtrim(out));
else
  why = sprintf('%sno VideoWriter and no ffmpeg program; ', why);
end
warning('sph:noVideo', '%s: no video written (%sthe PNG frames are there: %s)', ...
        me, why, fileparts(pattern));
end
