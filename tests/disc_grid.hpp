#pragma once
// A cheap connectivity oracle for planar worlds, shared by the scenario and site tests.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

#include "rogue/environment/planar_world.hpp"

namespace rogue::test {

// A cheap connectivity oracle: the cells of a grid of pitch h (cell centres at min + h/2 + h i)
// where a disc of the given radius is free, labelled by 4-connected component (breadth first);
// -1 for occupied cells.
class DiscGrid {
 public:
  DiscGrid(const PlanarWorld& world, double radius, double h = 0.1)
      : origin_(world.min() + Eigen::Vector2d::Constant(0.5 * h)),
        h_(h),
        nx_(static_cast<int>(std::floor((world.max().x() - world.min().x()) / h))),
        ny_(static_cast<int>(std::floor((world.max().y() - world.min().y()) / h))),
        label_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -1) {
    const auto disc = Footprint::disc(radius);
    std::vector<bool> free(label_.size());
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector2d c = centre(i, j);
        free[index(i, j)] = world.is_free(disc, {c.x(), c.y(), 0.0});
      }
    std::deque<std::pair<int, int>> open;
    for (int j0 = 0; j0 < ny_; ++j0)
      for (int i0 = 0; i0 < nx_; ++i0) {
        if (!free[index(i0, j0)] || label_[index(i0, j0)] >= 0) continue;
        label_[index(i0, j0)] = components_;
        open.emplace_back(i0, j0);
        while (!open.empty()) {
          const auto [i, j] = open.front();
          open.pop_front();
          const std::pair<int, int> next[] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
          for (const auto& [u, v] : next) {
            if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
            if (!free[index(u, v)] || label_[index(u, v)] >= 0) continue;
            label_[index(u, v)] = components_;
            open.emplace_back(u, v);
          }
        }
        ++components_;
      }
  }

  int components() const { return components_; }
  // The component of the cell nearest to p; -1 when that cell is occupied.
  int label(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d f = (p - origin_) / h_;
    const int i = std::clamp(static_cast<int>(std::lround(f.x())), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>(std::lround(f.y())), 0, ny_ - 1);
    return label_[index(i, j)];
  }
  // Whether the start and goal positions of q (anything with start and goal vectors) are in one
  // component.
  template <class Q>
  bool connects(const Q& q) const {
    const int a = label(q.start.template head<2>());
    return a >= 0 && a == label(q.goal.template head<2>());
  }

 private:
  Eigen::Vector2d centre(int i, int j) const {
    return origin_ + h_ * Eigen::Vector2d(static_cast<double>(i), static_cast<double>(j));
  }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }

  Eigen::Vector2d origin_;
  double h_;
  int nx_, ny_;
  std::vector<int> label_;
  int components_ = 0;
};

}  // namespace rogue::test
