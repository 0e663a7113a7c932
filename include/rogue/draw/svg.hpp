#pragma once
/// \file
/// A small SVG writer for top views of planar worlds: obstacles, trees, roadmaps and plans, in a
/// frame a person reads without the docs: a title above the world, axes in metres, a scale bar
/// and a legend beside the world (never over it).
///
/// World coordinates are metres with y up; the writer flips y for SVG. Coordinates are written to
/// 0.1 px, and many marks of one kind go into one path element, so pictures stay small and fast
/// to render. Files are written to a temporary name and renamed, so an interrupted run never
/// leaves a half-written picture.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rogue {

/// How a legend entry shows what it names.
enum class LegendGlyph { line, dot, area };

class SvgCanvas {
 public:
  /// A canvas showing the world rectangle [min_x, max_x] x [min_y, max_y], `pixels_per_metre` wide.
  SvgCanvas(double min_x, double min_y, double max_x, double max_y, double pixels_per_metre = 40.0)
      : min_x_(min_x), min_y_(min_y), max_x_(max_x), max_y_(max_y), scale_(pixels_per_metre) {
    if (!(max_x > min_x) || !(max_y > min_y) || !std::isfinite(max_x - min_x) ||
        !std::isfinite(max_y - min_y))
      throw std::invalid_argument("SvgCanvas: empty or unbounded world rectangle");
    if (!(pixels_per_metre > 0) || !std::isfinite(pixels_per_metre))
      throw std::invalid_argument("SvgCanvas: pixels_per_metre must be positive and finite");
    body_ << std::fixed << std::setprecision(1);
  }

  /// Plot coordinates (pixels from the world's top-left corner) of a world point.
  double px(double x) const { return (x - min_x_) * scale_; }
  double py(double y) const { return (max_y_ - y) * scale_; }

  /// Axis-aligned rectangle given by its centre and full size.
  void box(double cx, double cy, double w, double h, const std::string& style) {
    body_ << "<rect x=\"" << px(cx - w / 2) << "\" y=\"" << py(cy + h / 2) << "\" width=\""
          << w * scale_ << "\" height=\"" << h * scale_ << "\" style=\"" << style << "\"/>\n";
  }
  void circle(double cx, double cy, double r, const std::string& style) {
    body_ << "<circle cx=\"" << px(cx) << "\" cy=\"" << py(cy) << "\" r=\"" << r * scale_
          << "\" style=\"" << style << "\"/>\n";
  }
  /// Closed polygon through (x, y) points.
  void polygon(const std::vector<std::pair<double, double>>& pts, const std::string& style) {
    body_ << "<polygon points=\"";
    for (const auto& [x, y] : pts) body_ << px(x) << ',' << py(y) << ' ';
    body_ << "\" style=\"" << style << "\"/>\n";
  }
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& style) {
    if (pts.size() < 2) return;
    body_ << "<polyline points=\"";
    for (const auto& [x, y] : pts) body_ << px(x) << ',' << py(y) << ' ';
    body_ << "\" style=\"fill:none;" << style << "\"/>\n";
  }
  /// Many segments as a single path element: trees and roadmaps stay small and fast to render.
  void segments(const std::vector<std::array<double, 4>>& segs, const std::string& style) {
    if (segs.empty()) return;
    body_ << "<path d=\"";
    for (const auto& s : segs) {
      const double x0 = tenth(px(s[0])), y0 = tenth(py(s[1]));
      body_ << 'M' << compact(x0) << ' ' << compact(y0) << 'l' << compact(tenth(px(s[2])) - x0)
            << ' ' << compact(tenth(py(s[3])) - y0);
    }
    body_ << "\" style=\"fill:none;" << style << "\"/>\n";
  }
  /// Polylines (each at least two world points) as a single path of relative moves: a tree drawn
  /// branch by branch costs a few bytes per node.
  void polylines(const std::vector<std::vector<std::pair<double, double>>>& chains,
                 const std::string& style) {
    bool any = false;
    for (const auto& chain : chains) {
      if (chain.size() < 2) continue;
      body_ << (any ? "" : "<path d=\"");
      any = true;
      double x = tenth(px(chain[0].first)), y = tenth(py(chain[0].second));
      body_ << 'M' << compact(x) << ' ' << compact(y) << 'l';
      for (std::size_t i = 1; i < chain.size(); ++i) {
        const double nx = tenth(px(chain[i].first)), ny = tenth(py(chain[i].second));
        body_ << (i > 1 ? " " : "") << compact(nx - x) << ' ' << compact(ny - y);
        x = nx, y = ny;
      }
    }
    if (any) body_ << "\" style=\"fill:none;" << style << "\"/>\n";
  }
  /// Many dots of radius r (m) in one colour as a single path (round caps of zero-length strokes).
  void dots(const std::vector<std::pair<double, double>>& pts, double r,
            const std::string& colour) {
    if (pts.empty()) return;
    body_ << "<path d=\"";
    for (const auto& [x, y] : pts)
      body_ << 'M' << compact(tenth(px(x))) << ' ' << compact(tenth(py(y))) << "h0";
    body_ << "\" style=\"fill:none;stroke:" << colour << ";stroke-width:" << 2 * r * scale_
          << ";stroke-linecap:round\"/>\n";
  }
  /// Text at a world point.
  void text(double x, double y, const std::string& s, const std::string& style = "font-size:14px") {
    body_ << "<text x=\"" << px(x) << "\" y=\"" << py(y) << "\" style=\"" << style << "\">"
          << escape(s) << "</text>\n";
  }

  /// The title, drawn above the world.
  void title(std::string s) { title_ = std::move(s); }
  /// A legend entry beside the world (an entry with the same label is not repeated).
  void legend(LegendGlyph glyph, std::string style, std::string label) {
    for (const auto& e : legend_)
      if (e.label == label) return;
    legend_.push_back({glyph, std::move(style), std::move(label)});
  }

  std::string str() const {
    const double w = (max_x_ - min_x_) * scale_, h = (max_y_ - min_y_) * scale_;
    const double legend_h = 24.0 * static_cast<double>(legend_.size()) + 70.0;
    // Wide enough for the longest label (12 px sans-serif: about 7 px a character).
    std::size_t longest = 8;  // the scale bar's label
    for (const auto& e : legend_) longest = std::max(longest, e.label.size());
    const double width = kLeft + w + kGap + 44 + 7.0 * static_cast<double>(longest);
    const double height = kTop + std::max(h + kBottom, legend_h);
    std::ostringstream o;
    o << std::fixed << std::setprecision(1);
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" style=\"font-family:sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" style=\"fill:white\"/>\n";
    if (!title_.empty())
      o << "<text x=\"" << kLeft << "\" y=\"22\" style=\"font-size:15px\">" << escape(title_)
        << "</text>\n";
    // The world, clipped to its rectangle so nothing is drawn over the axes or the legend.
    o << "<clipPath id=\"world\"><rect width=\"" << w << "\" height=\"" << h
      << "\"/></clipPath>\n<g transform=\"translate(" << kLeft << ',' << kTop
      << ")\" clip-path=\"url(#world)\">\n"
      << body_.str() << "</g>\n";
    axes(o, w, h);
    legend_panel(o, kLeft + w + kGap, kTop);
    o << "</svg>\n";
    return o.str();
  }

  /// Writes atomically (temporary file, then rename). Throws std::runtime_error naming the path.
  void save(const std::string& path) const {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream f(tmp, std::ios::binary);
      if (!f) throw std::runtime_error(path + ": cannot open for writing");
      f << str();
      if (!f) throw std::runtime_error(path + ": write failed");
    }
    std::filesystem::rename(tmp, path);
  }

  /// The "nice" length (1, 2 or 5 times a power of ten, in metres) that is at least `min_px`
  /// pixels long at `pixels_per_metre`: the tick spacing of the axes and the scale bar's length.
  static double nice_length(double pixels_per_metre, double min_px) {
    const double m = min_px / pixels_per_metre;
    const double p = std::pow(10.0, std::floor(std::log10(m)));
    for (const double f : {1.0, 2.0, 5.0, 10.0})
      if (f * p >= m) return f * p;
    return 10 * p;
  }

 private:
  struct LegendEntry {
    LegendGlyph glyph;
    std::string style, label;
  };
  static constexpr double kLeft = 56, kTop = 34, kBottom = 44, kGap = 16;

  static std::string escape(const std::string& s) {
    std::string out;
    for (const char c : s) {
      if (c == '<')
        out += "&lt;";
      else if (c == '>')
        out += "&gt;";
      else if (c == '&')
        out += "&amp;";
      else
        out += c;
    }
    return out;
  }
  /// v rounded to a tenth of a pixel (relative moves are differences of rounded points, so
  /// rounding never accumulates along a path).
  static double tenth(double v) { return std::round(v * 10) / 10; }
  /// A tenth-rounded value in the fewest characters: "12", "-0.5", "3.2".
  static std::string compact(double v) {
    const long t = std::lround(v * 10);
    std::string out = t < 0 ? "-" : "";
    const long a = t < 0 ? -t : t;
    out += std::to_string(a / 10);
    if (a % 10) out += "." + std::to_string(a % 10);
    return out;
  }
  static std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 ? 0.0 : v);
    return buf;
  }

  /// Ticks every nice length along the bottom (x) and left (y) edges, labelled in metres.
  void axes(std::ostringstream& o, double w, double h) const {
    const double step = nice_length(scale_, 60);
    o << "<g style=\"font-size:11px;fill:#333\">\n<path d=\"M" << kLeft << ' ' << kTop << 'v' << h
      << 'h' << w << "\" style=\"fill:none;stroke:#333;stroke-width:1\"/>\n";
    std::ostringstream ticks;
    ticks << std::fixed << std::setprecision(1);
    for (long k = std::lround(std::ceil(min_x_ / step));
         static_cast<double>(k) * step <= max_x_ + 1e-9 * step; ++k) {
      const double x = static_cast<double>(k) * step, X = kLeft + px(x);
      ticks << 'M' << X << ' ' << kTop + h << "v5";
      o << "<text x=\"" << X << "\" y=\"" << kTop + h + 17 << "\" text-anchor=\"middle\">"
        << number(x) << "</text>\n";
    }
    for (long k = std::lround(std::ceil(min_y_ / step));
         static_cast<double>(k) * step <= max_y_ + 1e-9 * step; ++k) {
      const double y = static_cast<double>(k) * step, Y = kTop + py(y);
      ticks << 'M' << kLeft << ' ' << Y << "h-5";
      o << "<text x=\"" << kLeft - 8 << "\" y=\"" << Y + 4 << "\" text-anchor=\"end\">" << number(y)
        << "</text>\n";
    }
    o << "<path d=\"" << ticks.str() << "\" style=\"stroke:#333;stroke-width:1\"/>\n"
      << "<text x=\"" << kLeft + w / 2 << "\" y=\"" << kTop + h + 36
      << "\" text-anchor=\"middle\">x [m]</text>\n"
      << "<text transform=\"translate(14," << kTop + h / 2
      << ") rotate(-90)\" text-anchor=\"middle\">y [m]</text>\n</g>\n";
  }

  /// The legend's entries, then a scale bar.
  void legend_panel(std::ostringstream& o, double x, double y) const {
    o << "<g style=\"font-size:12px;fill:#222\">\n";
    double row = y + 8;
    for (const auto& e : legend_) {
      if (e.glyph == LegendGlyph::line)
        o << "<path d=\"M" << x << ' ' << row << "h26\" style=\"fill:none;" << e.style
          << ";stroke-width:2.5;stroke-opacity:1\"/>\n";
      else if (e.glyph == LegendGlyph::dot)
        o << "<circle cx=\"" << x + 13 << "\" cy=\"" << row << "\" r=\"5\" style=\"" << e.style
          << "\"/>\n";
      else
        o << "<rect x=\"" << x + 4 << "\" y=\"" << row - 7 << "\" width=\"18\" height=\"14\" "
          << "style=\"" << e.style << "\"/>\n";
      o << "<text x=\"" << x + 34 << "\" y=\"" << row + 4 << "\">" << escape(e.label)
        << "</text>\n";
      row += 24;
    }
    const double bar = nice_length(scale_, 60);
    row += 14;
    o << "<path d=\"M" << x << ' ' << row - 5 << "v5h" << bar * scale_ << "v-5\" "
      << "style=\"fill:none;stroke:#222;stroke-width:2\"/>\n<text x=\"" << x + bar * scale_ + 8
      << "\" y=\"" << row + 4 << "\">" << number(bar) << " m</text>\n</g>\n";
  }

  double min_x_, min_y_, max_x_, max_y_, scale_;
  std::ostringstream body_;
  std::string title_;
  std::vector<LegendEntry> legend_;
};

}  // namespace rogue
