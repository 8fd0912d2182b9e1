function file = sph_file_in(path, name)
% SPH_FILE_IN  PATH itself, or PATH/NAME when PATH is a directory (private helper).
if ~ischar(path)
  error('sph:args', 'expected a file or directory name, got a %s', class(path));
end
if exist(path, 'dir') == 7
  file = fullfile(path, name);
else
  file = path;
end
end
