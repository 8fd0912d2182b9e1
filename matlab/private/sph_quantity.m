function [v, label, key] = sph_quantity(s, q, me)
% SPH_QUANTITY  Values of a plotted quantity of snapshot S (private helper).
%   Q: 'speed' (aliases 'velocity', 'vel', 'v', '|u|'), 'u', 'w',
%   'p' ('pressure'), 'rho' ('density'). Returns the n x 1 values, the
%   colorbar label and the canonical key.
if ~ischar(q)
  error('sph:options', '%s: Quantity: expected a name', me);
end
switch lower(q)
  case {'speed', 'velocity', 'vel', 'v', '|u|', 'magnitude'}
    key = 'speed'; v = sqrt(s.u .^ 2 + s.w .^ 2); label = 'velocity magnitude (m/s)';
  case 'u'
    key = 'u'; v = s.u; label = 'u, horizontal velocity (m/s)';
  case 'w'
    key = 'w'; v = s.w; label = 'w, vertical velocity (m/s)';
  case {'p', 'pressure'}
    key = 'p'; v = s.p; label = 'pressure (Pa)';
  case {'rho', 'density'}
    key = 'rho'; v = s.rho; label = 'density (kg/m^3)';
  otherwise
    error('sph:options', '%s: Quantity: expected speed, u, w, p or rho, got ''%s''', me, q);
end
end
