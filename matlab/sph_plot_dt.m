function fig = sph_plot_dt(d, varargin)
% SPH_PLOT_DT  Plot the time-step history (DT) of a run.
%
%   FIG = SPH_PLOT_DT(D)                   D from sph_read_dt
%   FIG = SPH_PLOT_DT(FILE_OR_RUNDIR)
%   FIG = SPH_PLOT_DT(..., 'File', 'dt.png', 'Size', [800 600], 'Log', true)
%
%   Plots against time the force-based bound dt1, the Courant/viscous
%   bound dt2 and the time step chosen for the next step dt_new, one point
%   per particle output.
%
%   Options (name/value):
%     'Log'      true: logarithmic dt axis (default: true unless some value
%                is not positive, as with a fixed time step, where all are 0)
%     'File'     write the figure to this PNG file (default: none)
%     'Size'     [width height] in pixels (default [800 600])
%     'Visible'  'on' or 'off' (default 'off' with 'File', else 'on')
%     'Title'    title text (default: 'Time step' and the file)
%   With 'File' and no output argument, the figure is closed after saving.
%
%   Example:
%     sph_plot_dt('run/Case1', 'File', 'run/Case1/dt.png', 'Size', [640 480]);
%
%   See also SPH_READ_DT, SPH_PLOT_ENERGY.
me = 'sph_plot_dt';
if nargin < 1
  error('sph:args', '%s: usage: sph_plot_dt(D_OR_FILE, ...)', me);
end
if ischar(d)
  d = sph_read_dt(d);
end
if ~isstruct(d) || ~isfield(d, 'dt_new')
  error('sph:args', '%s: D must come from sph_read_dt', me);
end
o = sph_opts(me, struct('Log', [], 'File', '', 'Size', [800 600], 'Visible', '', ...
                        'Title', []), varargin);
sz = sph_check_size(o.Size, me);
vis = sph_visibility(o);
uselog = o.Log;
vals = [d.dt1; d.dt2; d.dt_new];
if isempty(uselog)
  uselog = ~isempty(vals) && all(vals > 0);
end
ttl = o.Title;
if isempty(ttl)
  ttl = 'Time step';
  if isfield(d, 'file')
    ttl = sprintf('Time step (%s)', sph_short_name(d.file));
  end
end
fig = sph_new_figure([], sz, vis);
ax = axes('parent', fig);
plot(ax, d.time, d.dt1, '.-', d.time, d.dt2, '.-', d.time, d.dt_new, 'k.-', 'linewidth', 1);
if uselog
  set(ax, 'yscale', 'log');
end
grid(ax, 'on');
xlabel(ax, 't (s)');
ylabel(ax, 'dt (s)');
legend(ax, {'dt1 (force)', 'dt2 (Courant, viscous)', 'dt_new'}, 'location', 'eastoutside', ...
       'interpreter', 'none');
title(ax, ttl, 'interpreter', 'none');
sph_finish_figure(fig, o.File, sz, nargout > 0);
if nargout == 0
  clear fig;   % no 'ans = ...' for a call without a semicolon
end
end
