#pragma once
/// \file
/// A MuJoCo model shared read-only between systems, validity checkers and threads, and what the
/// adapter needs to know about it: which geoms are the robot's, which are ground, where the ground
/// is.
///
/// Conventions (see docs/mujoco.md):
/// - the robot is the body tree under one root body (by default the body named `robot`) whose
///   first joint is a free joint; every other body is static;
/// - ground geoms, which the robot may touch, are planes, height fields and geoms whose name
///   starts with a ground prefix (default `floor`); every other geom outside the robot is an
///   obstacle.
///
/// Compiled only where MuJoCo is installed (CMake target rogue::mujoco).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"

namespace rogue::mujoco {

/// Anything wrong with a model file or with what the adapter expects of it. what() reads
/// "<file>: <problem>".
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// A compiled mjModel, immutable once loaded and shared by every copy (cheap to copy).
class Model {
 public:
  /// Loads an MJCF file; throws ModelError with MuJoCo's message when it does not compile.
  static Model load(const std::string& path) {
    if (!std::filesystem::exists(path)) throw ModelError(path, "no such file");
    char error[1024] = {0};
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!m) throw ModelError(path, std::string("MuJoCo could not load the model: ") + error);
    return Model(m, path);
  }

  /// Compiles MJCF text held in memory (through MuJoCo's virtual file system); `label` names it in
  /// errors. Files it includes must then be absolute paths.
  static Model from_xml(std::string_view xml, const std::string& label = "model.xml") {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), label.c_str(), static_cast<int>(xml.size())) != 0)
      throw ModelError(label, "MuJoCo's virtual file system refused the text");
    const int i = mj_findFileVFS(vfs.get(), label.c_str());
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[i]));
    char error[1024] = {0};
    mjModel* m = mj_loadXML(label.c_str(), vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!m) throw ModelError(label, std::string("MuJoCo could not load the model: ") + error);
    return Model(m, label);
  }

  /// Takes ownership of a model the caller compiled (and perhaps edited) itself.
  Model(mjModel* owned, std::string label)
      : model_(owned, [](mjModel* p) { mj_deleteModel(p); }), label_(std::move(label)) {
    if (!owned) throw ModelError(label_, "null model");
    std::vector<unsigned char> bytes(static_cast<std::size_t>(mj_sizeModel(owned)));
    mj_saveModel(owned, nullptr, bytes.data(), static_cast<int>(bytes.size()));
    Fnv1a h;
    h.add_bytes(bytes.data(), bytes.size());
    hash_ = h.hex();
  }

  const mjModel* get() const { return model_.get(); }
  const mjModel* operator->() const { return model_.get(); }
  /// The file it came from (or the label given).
  const std::string& label() const { return label_; }
  /// Hash of the compiled model (every size, parameter and height-field sample), for fingerprints.
  const std::string& hash() const { return hash_; }
  double timestep() const { return model_->opt.timestep; }

  /// Id of the named object of type `type` (mjOBJ_BODY, ...), or -1.
  int id(mjtObj type, const std::string& name) const {
    return mj_name2id(model_.get(), type, name.c_str());
  }
  std::string name(mjtObj type, int id) const {
    const char* n = mj_id2name(model_.get(), type, id);
    return n ? n : "#" + std::to_string(id);
  }

 private:
  std::shared_ptr<const mjModel> model_;
  std::string label_;
  std::string hash_;
};

/// How the robot and the ground are recognised in a model.
struct RobotSpec {
  std::string root_body = "robot";  ///< root of the robot's body tree; its first joint is free
  std::string ground_prefix =
      "floor";  ///< geoms named so (besides planes and height fields) are ground
};

/// The robot's place in a model: its free joint's addresses and the class of every geom.
class RobotLayout {
 public:
  enum class GeomClass : std::uint8_t { robot, ground, obstacle };

  RobotLayout(const Model& model, const RobotSpec& spec) {
    const mjModel* m = model.get();
    root_ = model.id(mjOBJ_BODY, spec.root_body);
    if (root_ < 0)
      throw ModelError(model.label(), "no body named '" + spec.root_body +
                                          "' (RobotSpec::root_body: the robot's root body)");
    const int j = m->body_jntadr[root_];
    if (j < 0 || m->jnt_type[j] != mjJNT_FREE)
      throw ModelError(model.label(),
                       "body '" + spec.root_body + "' must have a free joint as its first joint");
    qpos_adr_ = m->jnt_qposadr[j];
    qvel_adr_ = m->jnt_dofadr[j];
    for (int b = 0; b < m->nbody; ++b)
      if (b != root_ && !in_robot(m, b) && m->body_jntadr[b] >= 0)
        throw ModelError(model.label(), "body '" + model.name(mjOBJ_BODY, b) +
                                            "' has joints but is not part of the robot '" +
                                            spec.root_body + "': obstacles must be static");
    classes_.resize(static_cast<std::size_t>(m->ngeom));
    for (int g = 0; g < m->ngeom; ++g) {
      const std::string name = model.name(mjOBJ_GEOM, g);
      if (in_robot(m, m->geom_bodyid[g]))
        classes_[g] = GeomClass::robot;
      else if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD ||
               (!spec.ground_prefix.empty() && name.rfind(spec.ground_prefix, 0) == 0))
        classes_[g] = GeomClass::ground;
      else
        classes_[g] = GeomClass::obstacle;
    }
  }

  int root_body() const { return root_; }
  /// Whether `body` is the root body or one of its descendants.
  bool is_robot_body(const mjModel* m, int body) const { return in_robot(m, body); }
  int root_qpos() const { return qpos_adr_; }  ///< x y z qw qx qy qz of the root
  int root_qvel() const { return qvel_adr_; }  ///< vx vy vz wx wy wz of the root
  GeomClass geom_class(int g) const { return classes_[static_cast<std::size_t>(g)]; }
  /// A contact between these two geoms is a collision: robot against obstacle.
  bool is_collision(int g1, int g2) const {
    const auto a = geom_class(g1), b = geom_class(g2);
    return (a == GeomClass::robot && b == GeomClass::obstacle) ||
           (a == GeomClass::obstacle && b == GeomClass::robot);
  }

 private:
  bool in_robot(const mjModel* m, int body) const {
    for (int b = body; b > 0; b = m->body_parentid[b])
      if (b == root_) return true;
    return false;
  }

  int root_ = -1, qpos_adr_ = 0, qvel_adr_ = 0;
  std::vector<GeomClass> classes_;
};

namespace detail {

/// One mjData, owned by one system or validity copy. Copying makes a fresh mjData for the same
/// model (the copy is for another thread) rather than sharing or cloning it. Use from one thread
/// at a time: `Use` throws std::logic_error when a second thread enters while one is inside.
class DataSlot {
 public:
  explicit DataSlot(const Model& model) : model_(model) { make(); }
  DataSlot(const DataSlot& o) : model_(o.model_) { make(); }
  DataSlot& operator=(const DataSlot& o) {
    if (this != &o) {
      model_ = o.model_;
      make();
    }
    return *this;
  }

  /// Scoped exclusive use of the data.
  class Use {
   public:
    explicit Use(const DataSlot& s) : s_(s) {
      if (s_.busy_.exchange(true, std::memory_order_acquire))
        throw std::logic_error(
            "rogue::mujoco: one system or validity object used by two threads at once; give each "
            "thread its own copy (copies share the model, not the mjData)");
    }
    ~Use() { s_.busy_.store(false, std::memory_order_release); }
    Use(const Use&) = delete;
    Use& operator=(const Use&) = delete;
    mjData* operator->() const { return s_.data_.get(); }
    mjData* get() const { return s_.data_.get(); }

   private:
    const DataSlot& s_;
  };

  const Model& model() const { return model_; }

 private:
  void make() {
    data_.reset(mj_makeData(model_.get()));
    if (!data_) throw ModelError(model_.label(), "MuJoCo could not allocate mjData");
  }

  struct Deleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  Model model_;
  std::unique_ptr<mjData, Deleter> data_;
  mutable std::atomic<bool> busy_{false};
};

/// Height of the highest ground geom below (x, y) (a vertical ray from far above, hitting ground
/// geoms only), or -infinity when there is none. Static geoms' poses must be current in d.
inline double ground_height(const mjModel* m, const mjData* d, const RobotLayout& layout, double x,
                            double y) {
  constexpr double top = 1e4;
  const mjtNum from[3] = {x, y, top};
  const mjtNum down[3] = {0, 0, -1};
  double best = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (layout.geom_class(g) != RobotLayout::GeomClass::ground) continue;
    double dist = -1;
    if (m->geom_type[g] == mjGEOM_HFIELD) {
      dist = mj_rayHfield(m, d, g, from, down);
    } else if (m->geom_type[g] == mjGEOM_PLANE) {
      // An infinite plane through geom_xpos with normal the geom's z axis (mju_rayGeom clips
      // planes to their visual size).
      const mjtNum* p = d->geom_xpos + 3 * g;
      const mjtNum* r = d->geom_xmat + 9 * g;
      const double nz = r[8];
      if (std::abs(nz) > 1e-9)
        dist = ((from[0] - p[0]) * r[2] + (from[1] - p[1]) * r[5] + (from[2] - p[2]) * nz) / nz;
    } else {
      dist = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, from,
                         down, m->geom_type[g]);
    }
    if (dist >= 0) best = std::max(best, top - dist);
  }
  return best;
}

}  // namespace detail
}  // namespace rogue::mujoco
