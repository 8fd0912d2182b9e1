function opts = sph_opts(fname, defaults, args)
% SPH_OPTS  Name/value options over a struct of defaults (private helper).
%   OPTS = SPH_OPTS(FNAME, DEFAULTS, ARGS) returns DEFAULTS with the pairs
%   in the cell array ARGS applied. Names are matched case-insensitively;
%   an unknown name or an odd number of arguments is an error that names
%   FNAME and lists the known options.
opts = defaults;
names = fieldnames(defaults);
if mod(numel(args), 2) ~= 0
  error('sph:options', '%s: options must come as name/value pairs (known: %s)', ...
        fname, strjoin(names', ', '));
end
for i = 1:2:numel(args)
  name = args{i};
  if ~ischar(name)
    error('sph:options', '%s: option %d: expected an option name, got a %s', ...
          fname, (i + 1) / 2, class(name));
  end
  k = find(strcmpi(name, names));
  if isempty(k)
    error('sph:options', '%s: unknown option ''%s'' (known: %s)', ...
          fname, name, strjoin(names', ', '));
  end
  opts.(names{k}) = args{i + 1};
end
end
