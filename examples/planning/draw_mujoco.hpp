#pragma once
/// \file
/// Top views of MuJoCo scenes: obstacles from the model's geoms (boxes as rotated rectangles,
/// round geoms as circles), height fields shaded by height, ground patches by friction, and the
/// robot's pose from its root body. Compiled only where MuJoCo is installed.

#if ROGUE_HAS_MUJOCO

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "rogue/draw/svg.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/mujoco/system.hpp"

namespace rogue::mujoco {

/// The top-view pose of a MuJoCo robot: its root body's position and yaw. Found by argument-
/// dependent lookup from rogue's drawing functions (draw/planar.hpp).
template <int NX, int NU, class State>
std::array<double, 3> top_view_pose(const MujocoSystem<NX, NU>& s, const State& x) {
  const int a = s.layout().root_qpos();
  return {x[a], x[a + 1], yaw_of(x.data() + a + 3)};
}

}  // namespace rogue::mujoco

namespace rogue::examples {

/// The canvas of a MuJoCo scene: the root-position bounds, every obstacle whose bottom is below
/// the robot's height range (a ceiling above it is left out), height fields and ground patches.
inline SvgCanvas mujoco_scene_canvas(const Scenario& sc, const mujoco::Model& model,
                                     const mujoco::RobotLayout& layout,
                                     double pixels_per_metre = 36.0) {
  const mjModel* m = model.get();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double z_top = sc.z_range ? (*sc.z_range)[1] : std::numeric_limits<double>::infinity();
  // Extent: the bounds and every static geom that has a finite size.
  double lo_x = sc.world.min().x(), lo_y = sc.world.min().y();
  double hi_x = sc.world.max().x(), hi_y = sc.world.max().y();
  auto corners = [&](int g) {
    const double* p = d->geom_xpos + 3 * g;
    const double* R = d->geom_xmat + 9 * g;
    const double* sz = m->geom_size + 3 * g;
    std::vector<std::pair<double, double>> pts;
    for (const auto& [u, v] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
      pts.emplace_back(p[0] + R[0] * u * sz[0] + R[1] * v * sz[1],
                       p[1] + R[3] * u * sz[0] + R[4] * v * sz[1]);
    return pts;
  };
  for (int g = 0; g < m->ngeom; ++g) {
    if (layout.geom_class(g) == mujoco::RobotLayout::GeomClass::robot) continue;
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    for (const auto& [x, y] : corners(g)) {
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
      lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  }
  SvgCanvas c(lo_x, lo_y, hi_x, hi_y, pixels_per_metre);
  for (int g = 0; g < m->ngeom; ++g) {
    const auto cls = layout.geom_class(g);
    if (cls == mujoco::RobotLayout::GeomClass::robot) continue;
    const double* p = d->geom_xpos + 3 * g;
    const double* sz = m->geom_size + 3 * g;
    const int type = m->geom_type[g];
    if (type == mjGEOM_HFIELD) {
      const int h = m->geom_dataid[g];
      const int nr = m->hfield_nrow[h], nc = m->hfield_ncol[h];
      const double sx = m->hfield_size[4 * h], sy = m->hfield_size[4 * h + 1];
      const float* data = m->hfield_data + m->hfield_adr[h];
      const int step = std::max(1, std::max(nr, nc) / 50);
      c.legend(LegendGlyph::area, "fill:rgb(185,185,175)", "height field (darker: higher)");
      for (int r = 0; r + step <= nr; r += step)
        for (int k = 0; k + step <= nc; k += step) {
          const double v = data[r * nc + k];  // in [0, 1]
          const int shade = static_cast<int>(245 - 120 * v);
          char style[96];
          std::snprintf(style, sizeof style, "fill:rgb(%d,%d,%d);stroke:none", shade, shade,
                        shade - 10);
          const double cx = p[0] - sx + 2 * sx * (k + 0.5 * step) / (nc - 1);
          const double cy = p[1] - sy + 2 * sy * (r + 0.5 * step) / (nr - 1);
          c.box(cx, cy, 2 * sx * step / (nc - 1) + 0.01, 2 * sy * step / (nr - 1) + 0.01, style);
        }
      continue;
    }
    if (cls == mujoco::RobotLayout::GeomClass::ground) {
      if (type != mjGEOM_BOX) continue;  // planes: the background
      // Patches: darker means more slippery (lower sliding friction).
      const double mu = m->geom_friction[3 * g];
      const int shade = static_cast<int>(std::clamp(150 + 100 * mu, 150.0, 250.0));
      char style[96];
      std::snprintf(style, sizeof style, "fill:rgb(%d,%d,255);stroke:#fff;stroke-width:1",
                    shade - 40, shade - 20);
      c.polygon(corners(g), style);
      c.legend(LegendGlyph::area, "fill:rgb(160,180,255)", "ground patch (darker: slipperier)");
      char label[32];
      std::snprintf(label, sizeof label, "mu %.2g", mu);
      c.text(p[0] - 0.35, p[1] - 0.1, label, "font-size:11px;fill:#335");
      continue;
    }
    // Obstacles below the top of the robot's height range.
    double bottom = p[2] - m->geom_rbound[g];
    if (type == mjGEOM_BOX) bottom = p[2] - std::abs(d->geom_xmat[9 * g + 8]) * sz[2];
    if (type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE) bottom = p[2] - sz[1];
    if (bottom >= z_top) continue;
    const std::string style = "fill:#8c8c8c;stroke:none";
    c.legend(LegendGlyph::area, "fill:#8c8c8c", "obstacle");
    if (type == mjGEOM_BOX)
      c.polygon(corners(g), style);
    else if (type == mjGEOM_SPHERE || type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE)
      c.circle(p[0], p[1], sz[0], style);
    else
      c.circle(p[0], p[1], m->geom_rbound[g], style);
  }
  const auto mid = 0.5 * (sc.world.min() + sc.world.max());
  const auto size = sc.world.max() - sc.world.min();
  c.box(mid.x(), mid.y(), size.x(), size.y(),
        "fill:none;stroke:#333;stroke-width:1;stroke-dasharray:4,3");
  c.legend(LegendGlyph::line, "stroke:#333;stroke-dasharray:4,3", "bounds of the robot's position");
  mj_deleteData(d);
  return c;
}

}  // namespace rogue::examples

#endif  // ROGUE_HAS_MUJOCO
