function b = sph_read_bodies(h, varargin)
% SPH_READ_BODIES  The floating bodies' history of a run, from its HDF5 output.
%
%   B = SPH_READ_BODIES(H)          H from sph_read_h5
%   B = SPH_READ_BODIES(FILE_OR_RUNDIR, ...)   reads PART.h5 (options as sph_read_h5)
%
%   The legacy solver's MovingBodyHistory.out stays empty; sphsolve keeps
%   each body's state in every snapshot of PART.h5 (run with --output hdf5
%   or legacy,hdf5): centre, velocity, angular velocity and the angle turned.
%
%   Result B: a struct with fields
%     file, n (bodies), time (k x 1: the snapshots' times, s),
%     xc, zc (k x n: centres, m), u, w (k x n: velocities, m/s),
%     omega (k x n: angular velocities about y, rad/s; positive turns x
%     towards -z, as the legacy's bigOmegaY), angle (k x n: turned since the
%     start, rad, the same sense), first, last (1 x n: each body's particles)
%
%   Example:
%     b = sph_read_bodies('run/Case6');
%     plot(b.time, b.zc);   % heave of every body
%
%   See also SPH_PLOT_BODIES, SPH_READ_H5.
me = 'sph_read_bodies';
if nargin < 1
  error('sph:args', '%s: usage: sph_read_bodies(H_OR_FILE, ...)', me);
end
if ischar(h)
  h = sph_read_h5(h, varargin{:});
end
if ~isstruct(h) || ~isfield(h, 'snap')
  error('sph:args', '%s: H must come from sph_read_h5', me);
end
s = h.snap;
has = arrayfun(@(x) ~isempty(x.bodies), s);
if ~any(has)
  error('sph:noBodies', '%s: %s: no snapshot holds floating bodies (body_centre)', me, h.file);
end
s = s(has);
n = numel(s(1).bodies.xc);
k = numel(s);
b = struct('file', h.file, 'n', n, 'time', zeros(k, 1));
f = {'xc', 'zc', 'u', 'w', 'omega', 'angle'};
for j = 1:numel(f)
  b.(f{j}) = zeros(k, n);
end
for i = 1:k
  if numel(s(i).bodies.xc) ~= n
    error('sph:badFile', '%s: %s: snapshot %d has %d bodies, the first %d', me, h.file, ...
          s(i).number, numel(s(i).bodies.xc), n);
  end
  b.time(i) = s(i).time;
  for j = 1:numel(f)
    b.(f{j})(i, :) = s(i).bodies.(f{j})(:)';
  end
end
b.first = s(1).bodies.first(:)';
b.last = s(1).bodies.last(:)';
end
