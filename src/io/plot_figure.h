#pragma once
// PNG figures drawn by gnuplot (Debian package gnuplot-nox, terminal pngcairo): we write the
// data and a script, gnuplot draws. Used by `vwsim report`.
#include <string>
#include <vector>

namespace vw::io {

struct PlotSeries {
  std::string title;                          // legend entry ("" for none)
  std::string spec = "using 1:2 with lines";  // gnuplot's using/with clause for this data
  std::vector<std::vector<double>> rows;      // an empty row ends a line segment (a blank line)
};

struct PlotFigure {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool equal_axes = false;            // maps and tracks: one metre is one metre both ways
  std::vector<std::string> settings;  // further gnuplot "set ..." lines
  std::vector<PlotSeries> series;
  int width_px = 1000;
  int height_px = 700;
};

// Draws the figure into png_path; the data and script are kept beside it as
// <png_path without .png>.gp and .<k>.dat, so a plot can be redrawn or restyled by hand.
// Throws std::runtime_error naming the file when gnuplot is missing or fails.
void write_plot_png(const PlotFigure& figure, const std::string& png_path);

// Escapes text for a double-quoted gnuplot string.
std::string gnuplot_text(const std::string& text);

}  // namespace vw::io
