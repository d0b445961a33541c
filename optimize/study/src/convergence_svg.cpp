// convergence.svg: the best feasible objective so far against the evaluations of each
// search, with the reference's objective for scale. Plain SVG, so the command needs no
// plotting library; scripts/plot_convergence.py draws a fuller figure from the CSV.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/study/optimize_report.hpp"
#include "hydroride/studies/atomic_file.hpp"

namespace hydroride::optimize {

namespace {

constexpr double kWidth = 820, kHeight = 500, kLeft = 70, kRight = 230, kTop = 40, kBottom = 50;
constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

struct Curve {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (evaluation, best feasible objective so far)
};

}  // namespace

void write_convergence_svg(const std::filesystem::path& file, const OptimizeRun& run) {
  std::vector<Curve> curves(run.searches.size());
  for (std::size_t k = 0; k < run.searches.size(); ++k)
    curves[k].label = std::to_string(k) + ": " + run.searches[k].outcome.global_algorithm;
  std::vector<double> best(run.searches.size(), INFINITY);
  double x_max = 1.0, y_min = INFINITY, y_max = run.reference_objective;
  for (const auto& row : run.evaluations) {
    if (row.search < 0) continue;
    x_max = std::max(x_max, static_cast<double>(row.eval));
    if (!row.score.feasible || !(row.score.objective < best[row.search])) continue;
    best[row.search] = row.score.objective;
    curves[row.search].points.emplace_back(row.eval, row.score.objective);
    y_min = std::min(y_min, row.score.objective);
  }
  if (!std::isfinite(y_min)) y_min = 0.0;
  if (!(y_max > y_min)) y_max = y_min + 1.0;
  const double pad = 0.05 * (y_max - y_min);
  y_min -= pad;
  y_max += pad;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto sx = [&](double x) { return kLeft + plot_w * x / x_max; };
  auto sy = [&](double y) { return kTop + plot_h * (1.0 - (std::min(y, y_max) - y_min) / (y_max - y_min)); };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(kWidth) << "\" height=\"" << num(kHeight)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(kLeft) << "\" y=\"22\" font-size=\"14\">Best feasible objective so far, per search "
      << "(lower is better)</text>\n<rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(plot_w)
      << "\" height=\"" << num(plot_h) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int t = 0; t <= 5; ++t) {
    const double x = x_max * t / 5.0, y = y_min + (y_max - y_min) * t / 5.0;
    svg << "<text x=\"" << num(sx(x)) << "\" y=\"" << num(kTop + plot_h + 18) << "\" text-anchor=\"middle\">"
        << num(std::round(x)) << "</text>\n<text x=\"" << num(kLeft - 6) << "\" y=\"" << num(sy(y) + 4)
        << "\" text-anchor=\"end\">" << num(y) << "</text>\n<line x1=\"" << num(kLeft) << "\" x2=\""
        << num(kLeft + plot_w) << "\" y1=\"" << num(sy(y)) << "\" y2=\"" << num(sy(y)) << "\" stroke=\"#ddd\"/>\n";
  }
  const double ref_y = sy(run.reference_objective);
  svg << "<text x=\"" << num(kLeft + plot_w / 2) << "\" y=\"" << num(kHeight - 12)
      << "\" text-anchor=\"middle\">evaluation within the search</text>\n<line x1=\"" << num(kLeft) << "\" x2=\""
      << num(kLeft + plot_w) << "\" y1=\"" << num(ref_y) << "\" y2=\"" << num(ref_y)
      << "\" stroke=\"black\" stroke-dasharray=\"6 4\"/>\n<text x=\"" << num(kLeft + plot_w + 8) << "\" y=\""
      << num(ref_y + 4) << "\">reference</text>\n";
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const char* colour = kColours[k % (sizeof kColours / sizeof *kColours)];
    const auto& points = curves[k].points;
    if (!points.empty()) {
      svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
      for (std::size_t p = 0; p < points.size(); ++p) {
        // A staircase: the best so far holds until the next improvement.
        if (p > 0) svg << num(sx(points[p].first)) << "," << num(sy(points[p - 1].second)) << " ";
        svg << num(sx(points[p].first)) << "," << num(sy(points[p].second)) << " ";
      }
      svg << num(sx(x_max)) << "," << num(sy(points.back().second)) << "\"/>\n";
    }
    const double ly = kTop + 14.0 * static_cast<double>(k) + 8;
    svg << "<line x1=\"" << num(kWidth - kRight + 30) << "\" x2=\"" << num(kWidth - kRight + 50) << "\" y1=\""
        << num(ly) << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n<text x=\""
        << num(kWidth - kRight + 55) << "\" y=\"" << num(ly + 4) << "\">" << curves[k].label << "</text>\n";
  }
  svg << "</svg>\n";
  studies::write_file_atomically(file, svg.str());
}

}  // namespace hydroride::optimize
