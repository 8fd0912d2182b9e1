function [tpart, tdet, tfinal] = sph_output_times(dt, indat, np_, nd_, has_final, where, me)
% SPH_OUTPUT_TIMES  Times of PART_k, DETPART_k and EPART from the DT rows (private helper).
%   [TPART, TDET, TFINAL] = SPH_OUTPUT_TIMES(DT, INDAT, NP, ND, HAS_FINAL, WHERE, ME)
%   DT: sph_read_dt's result ([] when there is no DT file); INDAT:
%   sph_read_indat's result or []; NP: the highest PART number wanted; ND:
%   the number of DETPART files (Inf: unknown, as for an HDF5-only run,
%   which writes the DETPART rows of DT but no DETPART files); HAS_FINAL:
%   whether there is an EPART (its row is DT's last). WHERE names the run
%   in warnings, ME the calling function.
%   DT has one row per output in the order written. With no detailed output
%   row k is PART_k. Otherwise the rows are told apart with INDAT's out and
%   trec_ini: sphsolve writes PART_k in the first step that starts at
%   t >= trec_ini + k*out; the row's time is the time after that step, whose
%   length is about dt_new (or INDAT's dt with a fixed step). TPART(k) is
%   NaN where the time cannot be known (with a warning).
tpart = nan(1, np_);
tdet = nan(1, 0);
if isfinite(nd_)
  tdet = nan(1, nd_);
end
tfinal = NaN;
if np_ + nd_ == 0 && ~has_final
  return;
end
if isempty(dt)
  warning('sph:noTimes', '%s: %s has no DT file: the times are unknown (NaN)', me, where);
  return;
end
t = dt.time(:)';
rows = numel(t);
plain = nd_ == 0 || (~isfinite(nd_) && isempty(indat) && rows == np_ + has_final);
if plain
  % row k is PART_k (sphsolve --trace too), the last row EPART
  m = min(rows, np_);
  tpart(1:m) = t(1:m);
  if rows < np_
    warning('sph:noTimes', '%s: %s: DT has %d rows for PART files up to PART_%04d: later times are NaN', ...
            me, where, rows, np_);
  end
  if has_final && rows > np_
    tfinal = t(end);
  end
  return;
end
if isempty(indat)
  warning('sph:noTimes', '%s: %s has detailed output rows in DT but no INDAT: the PART times are unknown (NaN)', ...
          me, where);
  return;
end
k = 1;
j = 0;
step = dt.dt_new(:)';
step(~(step > 0)) = indat.dt;
last = rows;
if has_final && rows > 0
  tfinal = t(rows); % EPART: the last row
  last = rows - 1;
end
for r = 1:last
  thr = indat.trec_ini + k * indat.out;
  if k <= np_ && t(r) - step(r) >= thr - 1e-9 * max(1, abs(thr))
    tpart(k) = t(r);
    k = k + 1;
  elseif j < nd_
    j = j + 1;
    tdet(j) = t(r);
  end
end
if k <= np_
  warning('sph:noTimes', '%s: %s: DT rows matched PART files only up to PART_%04d: later times are NaN', ...
          me, where, k - 1);
end
end
