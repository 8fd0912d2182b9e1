function fig = sph_plot_energy(e, varargin)
% SPH_PLOT_ENERGY  Plot the energy history (ENERGY) of a run.
%
%   FIG = SPH_PLOT_ENERGY(E)              E from sph_read_energy
%   FIG = SPH_PLOT_ENERGY(FILE_OR_RUNDIR)
%   FIG = SPH_PLOT_ENERGY(..., 'File', 'energy.png', 'Size', [800 600], ...
%                         'Part', 'fluid', 'Relative', true)
%
%   Plots against time the kinetic, potential and thermal energy and their
%   sum (J/m), of the fluid, the boundaries or both (two panels).
%
%   Options (name/value):
%     'Part'      'fluid' (default), 'boundary' or 'both'
%     'Relative'  true (default): potential energy and total as changes
%                 from their initial values (E - E(t0)), so that they share
%                 an axis with the kinetic energy; false: absolute values
%     'File'      write the figure to this PNG file (default: none)
%     'Size'      [width height] in pixels (default [800 600])
%     'Visible'   'on' or 'off' (default 'off' with 'File', else 'on')
%     'Title'     title text (default: 'Energy' and the file)
%   With 'File' and no output argument, the figure is closed after saving.
%
%   Example:
%     sph_plot_energy('run/Case1', 'File', 'run/Case1/energy.png');
%
%   See also SPH_READ_ENERGY, SPH_PLOT_DT.
me = 'sph_plot_energy';
if nargin < 1
  error('sph:args', '%s: usage: sph_plot_energy(E_OR_FILE, ...)', me);
end
if ischar(e)
  e = sph_read_energy(e);
end
if ~isstruct(e) || ~isfield(e, 'ek_fluid')
  error('sph:args', '%s: E must come from sph_read_energy', me);
end
o = sph_opts(me, struct('Part', 'fluid', 'Relative', true, 'File', '', 'Size', [800 600], ...
                        'Visible', '', 'Title', []), varargin);
sz = sph_check_size(o.Size, me);
vis = sph_visibility(o);
switch lower(o.Part)
  case 'fluid'
    parts = {'fluid'};
  case {'boundary', 'boundaries', 'bound'}
    parts = {'bound'};
  case 'both'
    parts = {'fluid', 'bound'};
  otherwise
    error('sph:options', '%s: Part: expected fluid, boundary or both, got ''%s''', me, o.Part);
end
ttl = o.Title;
if isempty(ttl)
  ttl = 'Energy';
  if isfield(e, 'file')
    ttl = sprintf('Energy (%s)', sph_short_name(e.file));
  end
end
fig = sph_new_figure([], sz, vis);
for i = 1:numel(parts)
  ax = subplot(numel(parts), 1, i, 'parent', fig);
  ek = e.(['ek_' parts{i}]);
  ep = e.(['ep_' parts{i}]);
  te = e.(['te_' parts{i}]);
  tot = ek + ep + te;
  labels = {'kinetic', 'potential', 'thermal', 'total'};
  if o.Relative && ~isempty(ep)
    ep = ep - ep(1);
    tot = tot - tot(1);
    labels = {'kinetic', 'potential - initial', 'thermal', 'total - initial'};
  end
  plot(ax, e.time, ek, '-', e.time, ep, '-', e.time, te, '-', e.time, tot, 'k-', ...
       'linewidth', 1.5);
  grid(ax, 'on');
  xlabel(ax, 't (s)');
  if strcmp(parts{i}, 'fluid')
    ylabel(ax, 'fluid energy (J/m)');
  else
    ylabel(ax, 'boundary energy (J/m)');
  end
  legend(ax, labels, 'location', 'eastoutside', 'interpreter', 'none');
  if i == 1
    title(ax, ttl, 'interpreter', 'none');
  end
end
sph_finish_figure(fig, o.File, sz, nargout > 0);
if nargout == 0
  clear fig;   % no 'ans = ...' for a call without a semicolon
end
end
