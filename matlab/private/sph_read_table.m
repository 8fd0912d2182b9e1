function A = sph_read_table(file, ncol, nskip, fname)
% SPH_READ_TABLE  Numbers of a legacy text file as a matrix (private helper).
%   A = SPH_READ_TABLE(FILE, NCOL, NSKIP, FNAME) reads FILE, skips its first
%   NSKIP lines, and returns its numbers as an N x NCOL matrix, one row per
%   non-blank line. Fortran forms are accepted: E and D exponents, and the
%   exponent without its letter that Ew.d writes for |exponent| > 99
%   ('0.12345678-100'). A line without exactly NCOL numbers is an error
%   naming FILE:LINE (FNAME is the calling function, for the message).
fid = fopen(file, 'r');
if fid < 0
  error('sph:noFile', '%s: cannot open %s', fname, file);
end
txt = fread(fid, Inf, '*char')';
fclose(fid);
line0 = 0;
for k = 1:nskip
  nl = find(txt == char(10), 1);
  if isempty(nl)
    txt = '';
  else
    txt = txt(nl + 1:end);
  end
  line0 = line0 + 1;
end
% Fortran spellings that sscanf does not read
if any(txt == 'd') || any(txt == 'D')
  txt = regexprep(txt, '([0-9.])[dD]([+-]?[0-9])', '$1E$2');
end
if ~isempty(regexp(txt, '[0-9.][+-][0-9]', 'once'))
  txt = regexprep(txt, '([0-9.])([+-][0-9])', '$1E$2');
end
if ~isempty(strfind(txt, 'Infinity'))
  txt = strrep(txt, 'Infinity', 'Inf');
end
nrows = numel(regexp(txt, '^[ \t\r]*[^ \t\r\n]', 'start', 'lineanchors'));
[v, count] = sscanf(txt, '%f');
if count == nrows * ncol
  A = reshape(v, ncol, nrows)';
  return;
end
% find the first line that is not NCOL numbers, to name it
lines = regexp(txt, '\n', 'split');
for i = 1:numel(lines)
  s = strtrim(lines{i});
  if isempty(s)
    continue;
  end
  [v, count, msg] = sscanf(s, '%f');
  if count ~= ncol || ~isempty(msg)
    error('sph:badFile', '%s: %s:%d: expected %d numbers, got ''%s''', ...
          fname, file, line0 + i, ncol, s);
  end
end
error('sph:badFile', '%s: %s: expected %d numbers per line', fname, file, ncol);
end
