function fig = sph_plot_bodies(b, varargin)
% SPH_PLOT_BODIES  Plot the floating bodies' trajectories of a run.
%
%   FIG = SPH_PLOT_BODIES(B)                B from sph_read_bodies
%   FIG = SPH_PLOT_BODIES(FILE_OR_RUNDIR)   reads RUNDIR/PART.h5
%   FIG = SPH_PLOT_BODIES(..., 'File', 'bodies.png', 'Size', [800 800])
%
%   Three panels: each body's centre in the x-z plane (its path, a circle
%   at the start), its heave z(t) - z(0) and surge x(t) - x(0) against
%   time, and the angle it turned (degrees) against time.
%
%   Options (name/value):
%     'File'      write the figure to this PNG file (default: none)
%     'Size'      [width height] in pixels (default [800 800])
%     'Visible'   'on' or 'off' (default 'off' with 'File', else 'on')
%     'Title'     title text (default: 'Floating bodies' and the file)
%   With 'File' and no output argument, the figure is closed after saving.
%
%   Example:
%     sph_plot_bodies('run/Case6', 'File', 'run/Case6/bodies.png');
%
%   See also SPH_READ_BODIES.
me = 'sph_plot_bodies';
if nargin < 1
  error('sph:args', '%s: usage: sph_plot_bodies(B_OR_FILE, ...)', me);
end
if ischar(b)
  b = sph_read_bodies(b);
end
if ~isstruct(b) || ~isfield(b, 'xc') || ~isfield(b, 'angle')
  error('sph:args', '%s: B must come from sph_read_bodies', me);
end
o = sph_opts(me, struct('File', '', 'Size', [800 800], 'Visible', '', 'Title', []), varargin);
sz = sph_check_size(o.Size, me);
vis = sph_visibility(o);
ttl = o.Title;
if isempty(ttl)
  ttl = sprintf('Floating bodies (%s)', sph_short_name(b.file));
end
names = arrayfun(@(k) sprintf('body %d', k), 1:b.n, 'UniformOutput', false);
fig = sph_new_figure([], sz, vis);
ax = subplot(3, 1, 1, 'parent', fig);
plot(ax, b.xc, b.zc, '-', 'linewidth', 1.5);
hold(ax, 'on');
plot(ax, b.xc(1, :), b.zc(1, :), 'ko');
hold(ax, 'off');
grid(ax, 'on');
xlabel(ax, 'x (m)');
ylabel(ax, 'z (m)');
title(ax, ttl, 'interpreter', 'none');
legend(ax, names, 'location', 'eastoutside', 'interpreter', 'none');
ax = subplot(3, 1, 2, 'parent', fig);
dz = b.zc - repmat(b.zc(1, :), size(b.zc, 1), 1);
dx = b.xc - repmat(b.xc(1, :), size(b.xc, 1), 1);
plot(ax, b.time, dz, '-', b.time, dx, '--', 'linewidth', 1.5);
grid(ax, 'on');
xlabel(ax, 't (s)');
ylabel(ax, 'heave (-), surge (--) (m)');
ax = subplot(3, 1, 3, 'parent', fig);
plot(ax, b.time, b.angle * 180 / pi, '-', 'linewidth', 1.5);
grid(ax, 'on');
xlabel(ax, 't (s)');
ylabel(ax, 'angle (deg)');
sph_finish_figure(fig, o.File, sz, nargout > 0);
if nargout == 0
  clear fig;
end
end
