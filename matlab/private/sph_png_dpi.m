function dpi = sph_png_dpi(fig)
% SPH_PNG_DPI  Pixels per inch of the PNGs sph_save_png prints FIG to (private helper).
%   72 with Octave's gnuplot toolkit (gnuplot's pngcairo terminal), else 100.
dpi = 100;
if sph_is_octave() && strcmp(get(fig, '__graphics_toolkit__'), 'gnuplot')
  dpi = 72;
end
end
