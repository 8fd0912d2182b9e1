function fig = sph_new_figure(fig, sz, visible)
% SPH_NEW_FIGURE  A cleared figure of SZ = [width height] pixels (private helper).
%   FIG empty: a new figure, visible or not as VISIBLE ('on'/'off') says;
%   else FIG is cleared and reused (sph_animate draws every frame in one).
if isempty(fig)
  fig = figure('visible', visible, 'color', 'w', 'numbertitle', 'off');
else
  clf(fig);
end
set(fig, 'position', [50 50 sz(1) sz(2)], 'paperpositionmode', 'manual', ...
    'paperunits', 'inches', 'papersize', sz / 100, 'paperposition', [0 0 sz / 100], ...
    'color', 'w', 'inverthardcopy', 'off');
end
