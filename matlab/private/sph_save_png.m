function sph_save_png(fig, file, sz)
% SPH_SAVE_PNG  Print figure FIG to the PNG FILE of exactly SZ = [w h] pixels (private helper).
%   Uses print (not getframe, which needs a display). With Octave's gnuplot
%   toolkit the PNG is drawn by gnuplot's pngcairo terminal (no Ghostscript
%   needed; a gnuplot without it: -dpng through Ghostscript), at 72 pixels
%   per inch: the paper is SZ/72 inches. Otherwise (MATLAB, Octave's qt or
%   fltk toolkit) it prints with -dpng at 100 dpi on a paper of SZ/100
%   inches. If the result is slightly off SZ, the image is cropped or
%   padded with white to SZ.
[d, ~, ext] = fileparts(file);
if isempty(ext)
  file = [file '.png'];
end
if ~isempty(d) && exist(d, 'dir') ~= 7
  mkdir(d);
end
dpi = sph_png_dpi(fig);
if dpi == 72
  dev = {'-dpngcairo'};
else
  dev = {'-dpng', '-r100'};
end
set(fig, 'paperpositionmode', 'manual', 'paperunits', 'inches', ...
    'papersize', sz / dpi, 'paperposition', [0 0 sz / dpi]);
if exist(file, 'file') == 2
  delete(file);
end
drawnow();
% pngcairo needs no Ghostscript: Octave's warning that it is missing misleads
ws = warning('off', 'print:nogs');
try
  print(fig, file, dev{:});
catch err
  if dpi == 72 && exist(file, 'file') ~= 2
    % a gnuplot without pngcairo: its PNG through Ghostscript, at 72 dpi too
    try
      print(fig, file, '-dpng', '-r72');
    catch err2
      warning(ws);
      error('sph:print', 'could not write %s: %s; %s', file, err.message, err2.message);
    end
  else
    warning(ws);
    rethrow(err);
  end
end
warning(ws);
if exist(file, 'file') ~= 2
  error('sph:print', 'could not write %s', file);
end
[img, map] = imread(file);
if ~isempty(map)
  img = uint8(round(255 * ind2rgb(img, map)));
end
if size(img, 3) == 1
  img = repmat(img, [1 1 3]);
end
img = img(:, :, 1:3);
if ~isa(img, 'uint8')
  img = uint8(double(img) * 255 / double(intmax(class(img))));
end
[h, w, ~] = size(img);
if h == sz(2) && w == sz(1)
  return;
end
out = 255 * ones(sz(2), sz(1), 3, 'uint8');
hh = min(h, sz(2));
ww = min(w, sz(1));
% centred crop or pad
sy = floor((h - hh) / 2); sx = floor((w - ww) / 2);
dy = floor((sz(2) - hh) / 2); dx = floor((sz(1) - ww) / 2);
out(dy + (1:hh), dx + (1:ww), :) = img(sy + (1:hh), sx + (1:ww), :);
imwrite(out, file);
end
