function fig = sph_plot_snapshot(s, varargin)
% SPH_PLOT_SNAPSHOT  Plot one snapshot: boundaries in one colour, fluid coloured by a quantity.
%
%   FIG = SPH_PLOT_SNAPSHOT(S)
%   FIG = SPH_PLOT_SNAPSHOT(FILE)              a PART/EPART/IPART file
%   FIG = SPH_PLOT_SNAPSHOT(RUNDIR, NUMBER)    PART_nnnn of RUNDIR, its time from DT
%   FIG = SPH_PLOT_SNAPSHOT(..., 'Quantity', 'p', 'File', 'p.png', 'Size', [800 600])
%
%   As the legacy SPHYSICS2D_Plot: the boundary particles in one colour, the
%   fluid particles coloured by the chosen quantity, equal axes, a colorbar
%   and the time in the title. Headless (no display) it works with the
%   figure invisible, which is the default when 'File' is given.
%
%   Arguments:
%     S       a snapshot struct: from sph_read_part, an element of
%             sph_read_run(...).snap or sph_read_h5(...).snap (fields x, z,
%             u, w, rho, p, kind and time are used)
%
%   Options (name/value):
%     'Quantity'       'speed' (velocity magnitude, default), 'u', 'w',
%                      'p' (pressure) or 'rho' (density)
%     'File'           write the figure to this PNG file (default: none)
%     'Size'           [width height] of the PNG and figure in pixels
%                      (default [800 600])
%     'CLim'           colour limits [lo hi] (default: the fluid's range)
%     'Colormap'       a colormap name ('jet', default) or an m x 3 matrix
%     'MarkerSize'     marker diameter in points of the boundary particles,
%                      the fluid's 1.4 times it (default: the particle
%                      spacing sqrt(m/rho) on the axes)
%     'BoundaryColor'  RGB of the boundary particles (default dark grey)
%     'Boundaries'     false: leave the boundary particles out (default true)
%     'XLim', 'ZLim'   axis limits (default: the particles' extent)
%     'Equal'          true (default): the same scale on x and z, the
%                      shorter range widened to fit the axes; false: the
%                      limits as they are
%     'Title'          title text (default: quantity and time)
%     'Visible'        'on' or 'off' (default 'off' with 'File', else 'on')
%     'Figure'         draw into this existing figure, cleared (default: a
%                      new one; sph_animate reuses one for all frames)
%   With 'File' and no output argument, the figure is closed after saving.
%
%   Example:
%     run = sph_read_run('run/Case1');
%     sph_plot_snapshot(run.snap(10), 'Quantity', 'p', 'File', 'p10.png', ...
%                       'Size', [1024 512]);
%     sph_plot_snapshot('run/Case1', 10, 'Quantity', 'u');
%
%   See also SPH_ANIMATE, SPH_READ_RUN, SPH_READ_PART.
me = 'sph_plot_snapshot';
args = varargin;
if ischar(s)
  if ~isempty(args) && isnumeric(args{1})
    r = sph_read_run(s, 'Numbers', args{1});
    s = r.snap(1);
    args = args(2:end);
  else
    s = sph_read_part(s);
  end
end
if ~isstruct(s) || ~all(isfield(s, {'x', 'z', 'u', 'w', 'rho', 'p'}))
  error('sph:args', '%s: S must be a snapshot struct (sph_read_part, sph_read_run, sph_read_h5)', me);
end
o = sph_opts(me, struct('Quantity', 'speed', 'File', '', 'Size', [800 600], 'CLim', [], ...
                        'Colormap', 'jet', 'MarkerSize', [], 'BoundaryColor', [0.3 0.3 0.3], ...
                        'Boundaries', true, 'XLim', [], 'ZLim', [], 'Title', [], ...
                        'Equal', true, 'Visible', '', 'Figure', []), args);
sz = sph_check_size(o.Size, me);
[v, label, key] = sph_quantity(s, o.Quantity, me);
vis = sph_visibility(o);
n = numel(s.x);
if isfield(s, 'kind') && numel(s.kind) == n
  fluid = s.kind(:) == 2;
else
  fluid = true(n, 1);
end
shown = true(n, 1);
if isfield(s, 'out_of_domain') && numel(s.out_of_domain) == n
  shown = ~s.out_of_domain(:);
end
bnd = ~fluid & shown;
fluid = fluid & shown;

fig = sph_new_figure(o.Figure, sz, vis);
if ischar(o.Colormap)
  cmap = feval(o.Colormap, 256);
else
  cmap = o.Colormap;
end
set(fig, 'colormap', cmap);
% the layout in pixels, so that it is the same in every toolkit and at any
% size: margins for the tick labels, axis labels, title and colorbar
fs = 10;
if min(sz) < 400
  fs = 8;
end
ml = 6.5 * fs; mb = 5 * fs; mt = 3 * fs; mr = 12.5 * fs;
aw = max(sz(1) - ml - mr, 16); ah = max(sz(2) - mb - mt, 16);
ax = axes('parent', fig, 'units', 'normalized', 'fontsize', fs, ...
          'position', [ml / sz(1), mb / sz(2), aw / sz(1), ah / sz(2)]);
hold(ax, 'on');
box(ax, 'on');
xs = s.x(shown);
zs = s.z(shown);
if ~o.Boundaries
  xs = s.x(fluid);
  zs = s.z(fluid);
end
xl = o.XLim;
zl = o.ZLim;
if isempty(xl)
  xl = pad_range([min(xs) max(xs)]);
end
if isempty(zl)
  zl = pad_range([min(zs) max(zs)]);
end
if o.Equal
  % equal scales on x and z (as axis equal, but the same in every toolkit):
  % widen the range that is too short for the axes' shape
  if diff(xl) / aw > diff(zl) / ah
    zl = mean(zl) + [-0.5 0.5] * diff(xl) * ah / aw;
  else
    xl = mean(xl) + [-0.5 0.5] * diff(zl) * aw / ah;
  end
end
ms = o.MarkerSize;
if isempty(ms)
  % about the particle spacing: sqrt(m / rho) of the fluid (2D), in pixels
  % on the axes, in points as the PNG will be printed
  ms = 250 / sqrt(max(n, 1)) * min(aw, ah) / 400;
  if isfield(s, 'm') && numel(s.m) == n && any(fluid)
    sp = sqrt(median(s.m(fluid) ./ s.rho(fluid)));
    if isfinite(sp) && sp > 0
      ms = sp * aw / diff(xl) * 72 / sph_png_dpi(fig);
    end
  end
  ms = min(12, max(1, ms));
end
if o.Boundaries && any(bnd)
  plot(ax, s.x(bnd), s.z(bnd), 'o', 'markersize', ms, ...
       'markerfacecolor', o.BoundaryColor, 'markeredgecolor', o.BoundaryColor, ...
       'linestyle', 'none');
end
if any(fluid)
  % a little larger than the spacing, so that the fluid looks continuous
  scatter(ax, s.x(fluid), s.z(fluid), (1.4 * ms) ^ 2, v(fluid), 'filled');
end
clim = o.CLim;
if isempty(clim)
  vf = v(fluid & isfinite(v));
  if isempty(vf)
    clim = [0 1];
  else
    clim = [min(vf) max(vf)];
  end
end
if ~(clim(2) > clim(1))
  d = max(abs(clim(1)) * 1e-6, 1e-12);
  clim = [clim(1) - d, clim(1) + d];
end
caxis(ax, clim);
cb = colorbar(ax);
set(cb, 'fontsize', fs);
try
  ylabel(cb, label, 'fontsize', fs);
catch
  set(get(cb, 'Label'), 'String', label);
end
% colorbar() moves the axes: put both where the layout says
set(ax, 'position', [ml / sz(1), mb / sz(2), aw / sz(1), ah / sz(2)]);
set(cb, 'position', [(ml + aw + 1.5 * fs) / sz(1), mb / sz(2), 1.5 * fs / sz(1), ah / sz(2)]);
xlim(ax, xl);
ylim(ax, zl);
xlabel(ax, 'x (m)', 'fontsize', fs);
ylabel(ax, 'z (m)', 'fontsize', fs);
ttl = o.Title;
if isempty(ttl)
  names = struct('speed', 'velocity magnitude', 'u', 'u', 'w', 'w', 'p', 'pressure', ...
                 'rho', 'density');
  if isfield(s, 'time') && isfinite(s.time)
    ttl = sprintf('%s, t = %.4f s', names.(key), s.time);
  elseif isfield(s, 'file')
    [~, base, ext] = fileparts(s.file);
    ttl = sprintf('%s, %s%s', names.(key), base, ext);
  else
    ttl = names.(key);
  end
end
title(ax, ttl, 'interpreter', 'none', 'fontsize', fs);
hold(ax, 'off');
sph_finish_figure(fig, o.File, sz, nargout > 0 || ~isempty(o.Figure));
if nargout == 0
  clear fig;   % no 'ans = ...' for a call without a semicolon
end
end

function r = pad_range(r)
if isempty(r) || ~all(isfinite(r))
  r = [0 1];
end
d = r(2) - r(1);
if d <= 0
  d = max(abs(r(1)), 1);
end
r = [r(1) - 0.02 * d, r(2) + 0.02 * d];
end
