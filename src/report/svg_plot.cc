#include "d2k/report/svg_plot.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "d2k/report/html_text.h"

namespace d2k {
namespace {

// plot area margins, px
constexpr double kLeft = 66, kRight = 18, kBottom = 46;
constexpr double kTitleHeight = 28, kLegendRow = 16;  // px: above the plot area
constexpr int kTickCount = 6;  // intervals asked of nice_ticks

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return std::string(buf) == "-0.0" ? "0.0" : buf;
}

// the step of nice_ticks: 1, 2 or 5 times a power of ten near span / count
double nice_step(double span, int count) {
  const double raw = span / std::max(count, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// the shown range: given ends, else the data's, never empty, widened to the ticks
std::vector<double> axis_ticks(const PlotAxis& a, Range data) {
  double lo = std::isfinite(a.lo) ? a.lo : data.lo;
  double hi = std::isfinite(a.hi) ? a.hi : data.hi;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    const double pad = lo == 0 ? 1 : 0.1 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  std::vector<double> ticks = nice_ticks(lo, hi, kTickCount);
  if (a.integer && ticks[1] - ticks[0] < 1) {
    // a short whole-number range (span under 8): one tick per unit
    const double first = std::floor(lo), last = std::max(std::ceil(hi), first + 1);
    ticks.clear();
    for (double t = first; t <= last; ++t) ticks.push_back(t);
  }
  return ticks;
}

// maps data to pixels over the ticks' range
struct Scale {
  double d0, d1, p0, p1;
  double operator()(double v) const { return p0 + (v - d0) / (d1 - d0) * (p1 - p0); }
};

// indices of runs of consecutive points whose coordinates are finite
std::vector<std::pair<size_t, size_t>> finite_runs(const PlotSeries& s) {
  std::vector<std::pair<size_t, size_t>> runs;
  const size_t n = std::min(s.x.size(), s.y.size());
  size_t start = 0;
  auto ok = [&](size_t i) {
    return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) &&
           (s.mark != PlotMark::Band || (i < s.y_upper.size() && std::isfinite(s.y_upper[i])));
  };
  for (size_t i = 0; i <= n; ++i) {
    if (i < n && ok(i)) continue;
    if (i > start) runs.push_back({start, i});
    start = i + 1;
  }
  return runs;
}

// each label at the first corner beside its point where it overlaps no earlier label,
// preferring the side away from the right edge; the first corner when all overlap
std::string point_labels_svg(const PlotSeries& s, const Scale& sx, const Scale& sy) {
  struct Box {
    double x0, y0, x1, y1;
  };
  std::string out = "<g class=\"point-label\" font-size=\"10\" fill=\"#333\">";
  std::vector<Box> placed;
  const size_t n = std::min(s.x.size(), s.y.size());
  for (size_t i = 0; i < n && i < s.labels.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || s.labels[i].empty()) continue;
    const double px = sx(s.x[i]), py = sy(s.y[i]), w = 6.0 * static_cast<double>(s.labels[i].size()), h = 10;
    const bool right_first = px + s.size + 2 + w < sx.p1;
    Box best{};
    bool found = false;
    for (int k = 0; k < 4 && !found; ++k) {
      const bool right = (k < 2) == right_first, above = k % 2 == 0;
      const double x0 = right ? px + s.size + 2 : px - s.size - 2 - w;
      const double y1 = above ? py - s.size - 1 : py + s.size + 1 + h;
      const Box b{x0, y1 - h, x0 + w, y1};
      found = std::none_of(placed.begin(), placed.end(), [&](const Box& o) {
        return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
      });
      if (found || k == 0) best = b;
    }
    placed.push_back(best);
    out += "<text x=\"" + num(best.x0) + "\" y=\"" + num(best.y1) + "\">" + html_escape(s.labels[i]) + "</text>";
  }
  return out + "</g>";
}

std::string series_svg(const PlotSeries& s, const Scale& sx, const Scale& sy) {
  std::string out;
  const std::string color = html_escape(s.color);
  const std::string opacity = s.opacity < 1 ? " opacity=\"" + num(s.opacity) + "\"" : "";
  const size_t n = std::min(s.x.size(), s.y.size());
  if (s.mark == PlotMark::Dots) {
    out += "<g fill=\"" + color + "\"" + opacity + ">";
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      out += "<circle cx=\"" + num(sx(s.x[i])) + "\" cy=\"" + num(sy(s.y[i])) + "\" r=\"" + num(s.size) + "\"/>";
    }
    out += "</g>";
    if (!s.labels.empty()) out += point_labels_svg(s, sx, sy);
    return out;
  }
  for (const auto& [a, b] : finite_runs(s)) {
    std::string pts;
    auto add = [&](double x, double y) { pts += (pts.empty() ? "" : " ") + num(sx(x)) + "," + num(sy(y)); };
    if (s.mark == PlotMark::Band) {
      for (size_t i = a; i < b; ++i) add(s.x[i], s.y_upper[i]);
      for (size_t i = b; i-- > a;) add(s.x[i], s.y[i]);
      out += "<polygon points=\"" + pts + "\" fill=\"" + color + "\"" + opacity + " stroke=\"none\"/>";
      continue;
    }
    for (size_t i = a; i < b; ++i) {
      if (s.mark == PlotMark::Steps && i > a) add(s.x[i], s.y[i - 1]);
      add(s.x[i], s.y[i]);
    }
    out += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" + num(s.size) +
           "\" stroke-linejoin=\"round\"" + (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + opacity + "/>";
  }
  return out;
}

// legend entries in rows under the title, wrapped at the plot's width; returns the rows used
int legend_svg(const Plot& p, std::string* out) {
  *out = "<g class=\"legend\" font-size=\"11\">";
  double x = kLeft;
  int row = 0;
  for (const auto& s : p.series) {
    if (s.name.empty()) continue;
    const double w = 16 + 6.3 * static_cast<double>(s.name.size()) + 14;  // DejaVu Sans 11 px: ~6.3 px a character
    if (x > kLeft && x + w > p.width - kRight) {
      x = kLeft;
      ++row;
    }
    const double y = kTitleHeight + 4 + kLegendRow * row;
    const std::string color = html_escape(s.color);
    if (s.mark == PlotMark::Dots) {
      *out += "<circle cx=\"" + num(x + 6) + "\" cy=\"" + num(y - 4) + "\" r=\"" + num(std::max(3.0, s.size)) +
              "\" fill=\"" + color + "\"/>";
    } else if (s.mark == PlotMark::Band) {
      *out += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 9) + "\" width=\"12\" height=\"10\" fill=\"" + color +
              "\" opacity=\"" + num(std::max(0.3, s.opacity)) + "\"/>";
    } else {
      *out += "<line x1=\"" + num(x) + "\" y1=\"" + num(y - 4) + "\" x2=\"" + num(x + 12) + "\" y2=\"" + num(y - 4) +
              "\" stroke=\"" + color + "\" stroke-width=\"" + num(std::max(2.0, s.size)) + "\"" +
              (s.dashed ? " stroke-dasharray=\"4 2\"" : "") + "/>";
    }
    *out += "<text x=\"" + num(x + 16) + "\" y=\"" + num(y) + "\">" + html_escape(s.name) + "</text>";
    x += w;
  }
  *out += "</g>";
  return x > kLeft ? row + 1 : row;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  const double step = nice_step(hi - lo, count);
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9);
  const double last = std::ceil(hi / step - 1e-9);
  for (double k = first; k <= last && ticks.size() < 100; ++k) ticks.push_back(k * step);
  if (ticks.size() < 2) ticks.push_back(ticks.empty() ? lo : ticks.back() + step);
  return ticks;
}

std::string format_tick(double value, double step) {
  char buf[32];
  if (std::fabs(value) < 1e-9 * step) value = 0;
  const double mag = std::max(std::fabs(value), step);
  if (mag >= 1e6 || step < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  } else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

std::string axis_title(const PlotAxis& a) { return a.unit.empty() ? a.label : a.label + " [" + a.unit + "]"; }

namespace {

// the grid lines and the ticks with their values
std::string grid_svg(const std::vector<double>& tx, const std::vector<double>& ty, const Scale& sx, const Scale& sy,
                     double top, double w, double h) {
  const double step_x = tx[1] - tx[0], step_y = ty[1] - ty[0];
  std::string out = "<g class=\"grid\" stroke=\"#e4e4e4\" stroke-width=\"1\">";
  for (double t : tx) out += "<line x1=\"" + num(sx(t)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(sx(t)) + "\" y2=\"" + num(h - kBottom) + "\"/>";
  for (double t : ty) out += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(sy(t)) + "\" x2=\"" + num(w - kRight) + "\" y2=\"" + num(sy(t)) + "\"/>";
  out += "</g><g class=\"ticks\" font-size=\"11\" fill=\"#333\">";
  for (double t : tx) {
    out += "<line x1=\"" + num(sx(t)) + "\" y1=\"" + num(h - kBottom) + "\" x2=\"" + num(sx(t)) + "\" y2=\"" +
           num(h - kBottom + 5) + "\" stroke=\"#333\"/>";
    out += "<text x=\"" + num(sx(t)) + "\" y=\"" + num(h - kBottom + 17) + "\" text-anchor=\"middle\">" +
           format_tick(t, step_x) + "</text>";
  }
  for (double t : ty) {
    out += "<line x1=\"" + num(kLeft - 5) + "\" y1=\"" + num(sy(t)) + "\" x2=\"" + num(kLeft) + "\" y2=\"" + num(sy(t)) +
           "\" stroke=\"#333\"/>";
    out += "<text x=\"" + num(kLeft - 8) + "\" y=\"" + num(sy(t) + 4) + "\" text-anchor=\"end\">" +
           format_tick(t, step_y) + "</text>";
  }
  return out + "</g>";
}

}  // namespace

std::string plot_svg(const Plot& p) {
  // data ranges over every series and marker
  Range rx, ry;
  for (const auto& s : p.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      rx.add(s.x[i]);
      ry.add(s.y[i]);
      if (s.mark == PlotMark::Band && i < s.y_upper.size()) ry.add(s.y_upper[i]);
    }
  }
  for (const auto& m : p.markers) rx.add(m.x);
  const std::vector<double> tx = axis_ticks(p.x, rx), ty = axis_ticks(p.y, ry);
  std::string legend;
  // the plot area starts under the legend rows; rows past the first make the picture taller
  const int rows = legend_svg(p, &legend);
  const double top = kTitleHeight + kLegendRow * rows + 6;
  const int height = p.height + static_cast<int>(kLegendRow) * std::max(0, rows - 1);
  const double w = p.width, h = height;
  const Scale sx{tx.front(), tx.back(), kLeft, w - kRight};
  const Scale sy{ty.front(), ty.back(), h - kBottom, top};

  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" + std::to_string(p.width) +
                    "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(p.width) + " " +
                    std::to_string(height) + "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\"" +
                    " role=\"img\" aria-label=\"" + html_escape(p.title) + "\">";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
  out += "<text class=\"title\" x=\"" + num(kLeft) + "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">" +
         html_escape(p.title) + "</text>";

  out += grid_svg(tx, ty, sx, sy, top, w, h);

  // data, then markers over it, then the frame
  for (const auto& s : p.series) out += series_svg(s, sx, sy);
  for (const auto& m : p.markers) {
    if (!std::isfinite(m.x)) continue;
    const double x = sx(m.x);
    out += "<g class=\"marker\"><line x1=\"" + num(x) + "\" y1=\"" + num(top) + "\" x2=\"" + num(x) + "\" y2=\"" +
           num(h - kBottom) + "\" stroke=\"#8e44ad\" stroke-width=\"1.2\" stroke-dasharray=\"4 3\"/>";
    out += "<text x=\"" + num(x + 3) + "\" y=\"" + num(top + 11) + "\" font-size=\"10\" fill=\"#8e44ad\">" +
           html_escape(m.text) + "</text></g>";
  }
  out += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(top) + "\" width=\"" + num(w - kLeft - kRight) + "\" height=\"" +
         num(h - top - kBottom) + "\" fill=\"none\" stroke=\"#333\"/>";
  out += legend;

  // axis titles
  out += "<text class=\"axis-label\" x=\"" + num(0.5 * (kLeft + w - kRight)) + "\" y=\"" + num(h - 8) +
         "\" text-anchor=\"middle\" font-size=\"12\">" + html_escape(axis_title(p.x)) + "</text>";
  const double cy = 0.5 * (top + h - kBottom);
  out += "<text class=\"axis-label\" x=\"14\" y=\"" + num(cy) + "\" transform=\"rotate(-90 14 " + num(cy) +
         ")\" text-anchor=\"middle\" font-size=\"12\">" + html_escape(axis_title(p.y)) + "</text>";
  return out + "</svg>";
}

}  // namespace d2k
