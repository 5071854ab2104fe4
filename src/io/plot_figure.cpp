#include "io/plot_figure.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace vw::io {
namespace {

std::string stem_of(const std::string& png_path) {
  const auto n = png_path.size();
  return (n > 4 && png_path.compare(n - 4, 4, ".png") == 0) ? png_path.substr(0, n - 4) : png_path;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string gnuplot_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    // '_' and '^' are sub/superscript markers in enhanced text mode.
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}')
      out += "\\\\";
    out += c;
  }
  return out;
}

void write_plot_png(const PlotFigure& figure, const std::string& png_path) {
  const std::string stem = stem_of(png_path);
  const std::string script_path = stem + ".gp";
  std::ofstream gp(script_path);
  if (!gp) throw std::runtime_error("cannot write " + script_path);
  gp << "set terminal pngcairo size " << figure.width_px << "," << figure.height_px
     << " enhanced font 'Sans,11'\n"
     << "set output \"" << png_path << "\"\n"
     << "set title \"" << gnuplot_text(figure.title) << "\"\n"
     << "set xlabel \"" << gnuplot_text(figure.x_label) << "\"\n"
     << "set ylabel \"" << gnuplot_text(figure.y_label) << "\"\n"
     << "set grid\nset key outside right top\n";
  if (figure.equal_axes) gp << "set size ratio -1\n";
  for (const auto& s : figure.settings) gp << s << "\n";
  std::string plot;
  for (std::size_t k = 0; k < figure.series.size(); ++k) {
    const PlotSeries& s = figure.series[k];
    const std::string data_path = stem + "." + std::to_string(k) + ".dat";
    std::FILE* f = std::fopen(data_path.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + data_path);
    for (const auto& row : s.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (std::isnan(row[i])) {
          std::fprintf(f, "%sNaN", i ? " " : "");
        } else {
          std::fprintf(f, "%s%.9g", i ? " " : "", row[i]);
        }
      }
      std::fputc('\n', f);
    }
    std::fclose(f);
    plot += (plot.empty() ? "plot " : ", \\\n     ") + std::string("\"") + data_path + "\" " +
            s.spec + (s.title.empty() ? " notitle" : " title \"" + gnuplot_text(s.title) + "\"");
  }
  if (plot.empty()) throw std::runtime_error(png_path + ": a figure needs at least one series");
  gp << plot << "\n";
  gp.close();
  const std::string command =
      "gnuplot " + shell_quote(script_path) + " 2>" + shell_quote(stem + ".log");
  const int status = std::system(command.c_str());
  if (status != 0) {
    throw std::runtime_error("gnuplot failed on " + script_path + " (see " + stem +
                             ".log; is the Debian package gnuplot-nox installed?)");
  }
}

}  // namespace vw::io
