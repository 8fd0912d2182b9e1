function sph_finish_figure(fig, file, sz, keep)
% SPH_FINISH_FIGURE  Save FIG to the PNG FILE (when not empty) and close it
%   unless KEEP (private helper): a plot called for its file alone leaves no
%   figure behind; one whose figure the caller asked for stays open.
if isempty(file)
  return;
end
sph_save_png(fig, file, sz);
if ~keep
  close(fig);
end
end
