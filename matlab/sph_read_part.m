function [s, A] = sph_read_part(file, varargin)
% SPH_READ_PART  Read a particle file: PART_nnnn, DETPART_nnnn, EPART or IPART.
%
%   S = SPH_READ_PART(FILE)
%   S = SPH_READ_PART(RUNDIR, NUMBER)          reads RUNDIR/PART_nnnn
%   S = SPH_READ_PART(..., 'nb', NB, 'nbf', NBF, 'np', NP, 'time', T)
%   [S, A] = SPH_READ_PART(...)
%
%   The file has one particle per line, 7 columns 'x z u w rho p m' written
%   by Fortran (7e16.8), boundary particles first (fixed, then moving),
%   fluid last. Fortran number forms are accepted (E or D exponents, and
%   '0.12345678-100' for a 3-digit exponent).
%
%   Arguments:
%     FILE    the particle file, or a run directory with NUMBER
%     NUMBER  the PART file number: 5 reads RUNDIR/PART_0005
%
%   Options (name/value):
%     'nb'    number of boundary particles (default: from the matlabin file
%             beside FILE if there is one, else unknown: S.kind is empty)
%     'nbf'   number of fixed boundary particles (default: from matlabin,
%             else nb)
%     'np'    expected number of particles: a file with another count is
%             an error (default: not checked)
%     'time'  time of the snapshot, copied to S.time (default NaN; see
%             sph_read_run for the times of a run)
%
%   Result S: a struct with fields
%     file, number (the nnnn of PART_nnnn, else NaN), n (particles), time,
%     x, z, u, w, rho, p, m (n x 1 columns),
%     nb, nbf (NaN when unknown), kind (n x 1 int8: 0 fixed boundary,
%     1 moving boundary, 2 fluid; empty when nb is unknown),
%     out_of_domain (n x 1 logical, all false: text files do not say).
%   A is the n x 7 matrix of the file.
%
%   Example:
%     s = sph_read_part('run/Case1/PART_0010');
%     f = s.kind == 2;  plot(s.x(f), s.z(f), '.');
%     s0 = sph_read_part('run/Case1/IPART');
%
%   See also SPH_READ_RUN, SPH_READ_MATLABIN, SPH_PLOT_SNAPSHOT.
me = 'sph_read_part';
number = NaN;
args = varargin;
if ~isempty(args) && isnumeric(args{1})
  number = args{1};
  args = args(2:end);
  if ~isscalar(number) || number < 0 || number ~= round(number)
    error('sph:args', '%s: NUMBER must be a non-negative integer', me);
  end
  file = fullfile(file, sprintf('PART_%04d', number));
end
if ~ischar(file)
  error('sph:args', '%s: FILE must be a file name', me);
end
o = sph_opts(me, struct('nb', [], 'nbf', [], 'np', [], 'time', NaN), args);
if exist(file, 'file') ~= 2
  error('sph:noFile', '%s: no such file: %s', me, file);
end
A = sph_read_table(file, 7, 0, me);
n = size(A, 1);
if ~isempty(o.np) && n ~= o.np
  error('sph:badFile', '%s: %s: expected %d particle rows, found %d', me, file, o.np, n);
end
[~, base] = fileparts(file);
tok = regexp(base, '^(?:DET)?PART_(\d+)$', 'tokens', 'once');
if isnan(number) && ~isempty(tok)
  number = str2double(tok{1});
end
nb = o.nb;
nbf = o.nbf;
if isempty(nb)
  mfile = fullfile(fileparts(file), 'matlabin');
  if isempty(fileparts(file))
    mfile = 'matlabin';
  end
  if exist(mfile, 'file') == 2
    mi = sph_read_matlabin(mfile);
    if mi.np == n
      nb = mi.nb;
      if isempty(nbf)
        nbf = mi.nbf;
      end
    end
  end
end
s = struct();
s.file = file;
s.number = number;
s.n = n;
s.time = o.time;
s.x = A(:, 1);
s.z = A(:, 2);
s.u = A(:, 3);
s.w = A(:, 4);
s.rho = A(:, 5);
s.p = A(:, 6);
s.m = A(:, 7);
s.kind = int8([]);
s.nb = NaN;
s.nbf = NaN;
if ~isempty(nb)
  if isempty(nbf)
    nbf = nb;
  end
  if nb < 0 || nb > n || nbf < 0 || nbf > nb
    error('sph:args', '%s: %s: nb = %d and nbf = %d do not fit %d particles', ...
          me, file, nb, nbf, n);
  end
  s.nb = nb;
  s.nbf = nbf;
  s.kind = sph_kind(n, nb, nbf);
end
s.out_of_domain = false(n, 1);
end

function k = sph_kind(n, nb, nbf)
k = 2 * ones(n, 1, 'int8');
k(1:nb) = 1;
k(1:nbf) = 0;
end
