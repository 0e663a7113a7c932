#pragma once
/// \file
/// A small SVG writer for top views of planar worlds: obstacles, trees, roadmaps and plans.
///
/// World coordinates are metres with y up; the writer flips y for SVG. Files are written to a
/// temporary name and renamed, so an interrupted run never leaves a half-written picture.

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rogue {

class SvgCanvas {
 public:
  /// A canvas showing the world rectangle [min_x, max_x] x [min_y, max_y], `pixels_per_metre` wide.
  SvgCanvas(double min_x, double min_y, double max_x, double max_y, double pixels_per_metre = 40.0)
      : min_x_(min_x), min_y_(min_y), max_x_(max_x), max_y_(max_y), scale_(pixels_per_metre) {
    if (!(max_x > min_x) || !(max_y > min_y))
      throw std::invalid_argument("SvgCanvas: empty world rectangle");
  }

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
    for (const auto& s : segs)
      body_ << 'M' << px(s[0]) << ' ' << py(s[1]) << 'L' << px(s[2]) << ' ' << py(s[3]);
    body_ << "\" style=\"fill:none;" << style << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, const std::string& style = "font-size:14px") {
    body_ << "<text x=\"" << px(x) << "\" y=\"" << py(y) << "\" style=\"" << style << "\">" << s
          << "</text>\n";
  }

  std::string str() const {
    std::ostringstream o;
    const double w = (max_x_ - min_x_) * scale_, h = (max_y_ - min_y_) * scale_;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" viewBox=\"0 0 " << w << ' ' << h << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" style=\"fill:white\"/>\n"
      << body_.str() << "</svg>\n";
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

 private:
  double min_x_, min_y_, max_x_, max_y_, scale_;
  std::ostringstream body_;
};

}  // namespace rogue
