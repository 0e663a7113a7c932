#pragma once
/// \file
/// How the program builds a roadmap: the options a user, a scenario file and a robot's
/// description (cli/robot.hpp) set.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

namespace rogue::cli {

/// How a roadmap is built (the paper's defaults: 1 m grid, 4 headings, T_max 10 s, eps 0.5, each
/// controller decision held 1 s).
struct RoadmapOptions {
  double spacing = 1.0;  ///< m, in x and y
  int headings = 4;
  double t_max = 10.0;          ///< s
  double eps = 0.5;             ///< edge goal radius in the roadmap metric
  double control_period = 1.0;  ///< s
  double heading_weight = 0.5;  ///< roadmap metric: metres per radian
  double z_spacing = 2.0;       ///< m, between the height levels of a flying robot's grid
  /// Pairs further apart than this (position, m) are not tried; <= 0: the exact bound from the
  /// system's max speed and T_max (every pair that could connect).
  double reach_radius = 0.0;
  /// 0: the dense roadmap; >= 1: thinned by rogue::sparsify_roadmap with this stretch (every
  /// cost-to-go within stretch x the dense one's).
  double sparse = 0.0;
  /// Add milestones in passages narrower than the grid (rogue::passage_milestones: bridges up to
  /// the spacing long, points merged within half of it).
  bool passages = false;
  unsigned threads = 0;  ///< 0: all cores
  bool progress = true;  ///< progress lines on stderr

  /// Which fields the user set (command-line flags): for_scenario leaves those alone.
  enum Field : unsigned {
    kSpacing = 1,
    kHeadings = 2,
    kTmax = 4,
    kEps = 8,
    kControlPeriod = 16,
    kReach = 32,
    kZSpacing = 64
  };
  unsigned given = 0;
};

}  // namespace rogue::cli
