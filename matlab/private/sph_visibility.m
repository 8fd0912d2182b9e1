function vis = sph_visibility(o)
% SPH_VISIBILITY  'on' or 'off' for a plot's figure (private helper).
%   O.Visible when given; else off when the plot goes to a file (O.File),
%   on when it is meant for the screen.
vis = o.Visible;
if isempty(vis)
  if isempty(o.File)
    vis = 'on';
  else
    vis = 'off';
  end
end
end
