#pragma once
/// \file
/// The wavefront of RoGuE-Tree: cost-to-go to a goal milestone over edge durations, and each
/// milestone's successor toward it, computed all at once (compute_wavefront) or as it is asked
/// for (LazyWavefront).
///
/// Both run Dijkstra's algorithm backward from the goal: it settles milestones in order of
/// cost-to-go and relaxes the in-edges of each, so that W(goal) = 0 and
/// W(v) = min over edges v -> u of duration(v, u) + W(u). successor(v) is the out-neighbour u that
/// attains W(v), exactly: the W(v) stored is the double duration + W(u) computed for that u. It is
/// none (-1) where W is infinite (the goal is unreachable from v) and at the goal itself.
///
/// Why lazily: a query in a large roadmap needs the cost-to-go of the milestones its tree
/// reaches, which for a near query are a small part of the roadmap. A LazyWavefront is the same
/// search paused: asked about v, it settles milestones until v is settled, and resumes from there
/// at the next question. Dijkstra's settled values are final, so every answer, and the order in
/// which milestones are settled, is the one the whole search gives (compute_wavefront is the lazy
/// search run to the end). Its storage is zero-filled on demand (calloc: the pages a query never
/// touches are never written), so preparing it costs O(1) in the roadmap's size; a question about
/// a milestone the goal cannot be reached from settles everything the goal can be reached from.
///
/// Why our own binary-heap Dijkstra rather than boost::dijkstra_shortest_paths on
/// boost::make_reverse_graph: the query's start and goal live in a QueryGraph overlay, not in the
/// Boost graph, and one search must see both; a search that pauses and resumes is not Boost's; and
/// a mapped roadmap (MappedRoadmap) is no Boost graph: its in-edges are compressed sparse rows in
/// its file. Both kinds of roadmap list a milestone's in-edges in the same order (by source, then
/// out-edge order), so the search, ties included, is the same on either. A lazy-deletion binary
/// heap over roadmap in-edges plus overlay in-edges does that with one code path for the plain and
/// the overlaid case. O((V + E) log V) when run to the end. Equal keys are settled in vertex order,
/// so the result does not depend on the heap's layout.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "rogue/concepts/planning_roadmap.hpp"
#include "rogue/roadmap/roadmap.hpp"

namespace rogue {

/// Cost-to-go and successors toward one goal, indexed by milestone (roadmap milestones first,
/// then overlay milestones when computed over an overlay).
struct Wavefront {
  /// The successor of a milestone that has none.
  static constexpr std::int64_t none = -1;

  std::size_t goal = 0;
  /// Seconds to the goal along roadmap edges; +infinity where the goal is unreachable.
  std::vector<double> cost_to_go;
  /// The out-neighbour attaining cost_to_go, or none (unreachable, and the goal itself).
  std::vector<std::int64_t> successor;
  /// The search's work, counted so that tests can check its O((V + E) log V) bound without a
  /// clock: edges relaxed (each in-edge of a settled milestone once, so at most E plus the
  /// overlay's) and heap insertions (at most one per relaxation that lowered a cost, plus one).
  std::size_t relaxations = 0;
  std::size_t heap_pushes = 0;

  std::size_t size() const { return cost_to_go.size(); }
  bool reachable(std::size_t v) const {
    return cost_to_go[v] != std::numeric_limits<double>::infinity();
  }
  /// successor[v] as an id; nullopt for none.
  std::optional<std::size_t> successor_of(std::size_t v) const {
    if (successor[v] == none) return std::nullopt;
    return static_cast<std::size_t>(successor[v]);
  }
};

/// What a wavefront says about one milestone.
struct WavefrontEntry {
  double cost_to_go = std::numeric_limits<double>::infinity();  ///< s; +infinity: unreachable
  std::int64_t successor = Wavefront::none;
};

namespace detail {

/// n zero-filled values of a trivially copyable T, from calloc: a large block comes zeroed from
/// the operating system page by page, so its pages cost only when they are touched.
template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n) : n_(n), p_(n ? allocate(n) : nullptr) {}
  ZeroedArray(const ZeroedArray& o) : ZeroedArray(o.n_) {
    if (n_) std::memcpy(p_.get(), o.p_.get(), n_ * sizeof(T));
  }
  ZeroedArray(ZeroedArray&& o) noexcept : n_(std::exchange(o.n_, 0)), p_(std::move(o.p_)) {}
  ZeroedArray& operator=(ZeroedArray o) noexcept {
    std::swap(n_, o.n_);
    std::swap(p_, o.p_);
    return *this;
  }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }
  std::size_t size() const { return n_; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  static T* allocate(std::size_t n) {
    auto* p = static_cast<T*>(std::calloc(n, sizeof(T)));
    if (!p) throw std::bad_alloc();
    return p;
  }
  std::size_t n_ = 0;
  std::unique_ptr<T[], Free> p_;
};

}  // namespace detail

/// The wavefront toward one goal over a roadmap (and an overlay), settled as it is asked about.
/// Every answer equals compute_wavefront's, bit for bit, whatever the order of the questions
/// (see the file comment). The questions are const and may come from several threads: the search
/// behind them is guarded by a mutex. It refers to the roadmap's in-edges (a Roadmap's graph, a
/// MappedRoadmap's arrays), which must outlive it (a RoadmapQuery keeps its roadmap); the
/// overlay's edges are copied. Indexed by roadmap then overlay ids, like Wavefront.
template <class Config>
class LazyWavefront {
 public:
  /// A wavefront of no milestones.
  LazyWavefront() = default;
  /// Toward roadmap milestone `goal`. Throws std::out_of_range for a goal that is not one.
  template <PlanningRoadmap Map>
  LazyWavefront(const Map& roadmap, std::size_t goal)
      : LazyWavefront(in_edges_of(roadmap), roadmap.num_milestones(), nullptr, goal) {}
  /// Toward `goal` of roadmap + overlay (typically the vertex connect_goal returned). Throws
  /// std::invalid_argument for an overlay made for another roadmap, std::out_of_range for a goal
  /// that is not a milestone of either.
  template <PlanningRoadmap Map>
  LazyWavefront(const Map& roadmap, const QueryGraph<Config>& overlay, std::size_t goal)
      : LazyWavefront(in_edges_of(roadmap), roadmap.num_milestones(), &overlay, goal) {}
  /// A wavefront computed already (compute_wavefront): every milestone settled.
  LazyWavefront(Wavefront full) {  // NOLINT: implicit, a full wavefront is a finished lazy one
    s_.full = std::move(full);
    s_.finished = true;
  }
  LazyWavefront(const LazyWavefront& o) {
    const std::lock_guard lock(o.mutex_);
    s_ = o.s_;
  }
  LazyWavefront(LazyWavefront&& o) noexcept {
    const std::lock_guard lock(o.mutex_);
    s_ = std::move(o.s_);
  }
  LazyWavefront& operator=(const LazyWavefront& o) {
    if (this != &o) {
      const std::scoped_lock lock(mutex_, o.mutex_);
      s_ = o.s_;
    }
    return *this;
  }
  LazyWavefront& operator=(LazyWavefront&& o) noexcept {
    if (this != &o) {
      const std::scoped_lock lock(mutex_, o.mutex_);
      s_ = std::move(o.s_);
    }
    return *this;
  }

  /// Milestones it is indexed by (roadmap + overlay).
  std::size_t size() const {
    const std::lock_guard lock(mutex_);
    return s_.finished ? s_.full.size() : s_.state.size();
  }
  std::size_t goal() const {
    const std::lock_guard lock(mutex_);
    return s_.finished ? s_.full.goal : s_.goal;
  }
  /// v's cost-to-go and successor, settling milestones until v is settled. Throws
  /// std::out_of_range for v >= size().
  WavefrontEntry entry(std::size_t v) const {
    const std::lock_guard lock(mutex_);
    if (!s_.finished) {
      if (v >= s_.state.size())
        throw std::out_of_range("wavefront: milestone " + std::to_string(v) + " of " +
                                std::to_string(s_.state.size()));
      while (s_.state[v] != settled && settle_next()) {
      }
      if (!s_.finished) return s_.label[v];
    }
    if (v >= s_.full.size())
      throw std::out_of_range("wavefront: milestone " + std::to_string(v) + " of " +
                              std::to_string(s_.full.size()));
    return {s_.full.cost_to_go[v], s_.full.successor[v]};
  }
  double cost_to_go(std::size_t v) const { return entry(v).cost_to_go; }
  bool reachable(std::size_t v) const {
    return entry(v).cost_to_go != std::numeric_limits<double>::infinity();
  }
  /// The out-neighbour attaining v's cost-to-go; nullopt where unreachable and at the goal.
  std::optional<std::size_t> successor_of(std::size_t v) const {
    const std::int64_t s = entry(v).successor;
    if (s == Wavefront::none) return std::nullopt;
    return static_cast<std::size_t>(s);
  }
  /// Settles every milestone whose cost-to-go is at most `bound` s (the set below a cost, for a
  /// caller that needs a global view); afterwards settled_below() > bound.
  void settle_up_to(double bound) const {
    const std::lock_guard lock(mutex_);
    while (!s_.finished && !s_.heap.empty() && s_.heap.front().first <= bound) settle_next();
    if (!s_.finished && s_.heap.empty()) finish();
  }
  /// Every milestone whose cost-to-go is below this is settled (no unsettled one is cheaper);
  /// +infinity once the search is over.
  double settled_below() const {
    const std::lock_guard lock(mutex_);
    if (s_.finished || s_.heap.empty()) return std::numeric_limits<double>::infinity();
    return s_.heap.front().first;
  }
  /// Runs the search to the end: the whole wavefront, as compute_wavefront gives it. The
  /// reference stays valid, and unchanged, as long as this object is neither assigned nor
  /// destroyed.
  const Wavefront& settle_all() const& {
    const std::lock_guard lock(mutex_);
    while (settle_next()) {
    }
    return s_.full;
  }
  /// The same, moved out of a wavefront that is not needed any more.
  Wavefront settle_all() && {
    settle_all();
    const std::lock_guard lock(mutex_);
    return std::move(s_.full);
  }
  /// Whether every milestone is settled (the search is over).
  bool finished() const {
    const std::lock_guard lock(mutex_);
    return s_.finished;
  }
  /// Milestones settled so far (at the end: those the goal can be reached from).
  std::size_t settled_count() const {
    const std::lock_guard lock(mutex_);
    return s_.settled_count;
  }
  /// The search's work so far, as Wavefront counts it.
  std::size_t relaxations() const {
    const std::lock_guard lock(mutex_);
    return s_.finished ? s_.full.relaxations : s_.relaxations;
  }
  std::size_t heap_pushes() const {
    const std::lock_guard lock(mutex_);
    return s_.finished ? s_.full.heap_pushes : s_.heap_pushes;
  }

 private:
  static constexpr std::uint8_t labelled = 1, settled = 2;  // state; 0: not reached yet
  struct In {
    std::size_t target, source;
    double duration;
  };
  using Item = std::pair<double, std::size_t>;
  /// A roadmap's in-edges: a Roadmap's Boost graph, or in-edge rows (a MappedRoadmap's arrays).
  struct InEdges {
    const RoadmapGraph<Config>* graph = nullptr;
    const std::uint64_t* rows = nullptr;
    const std::uint32_t* sources = nullptr;
    const double* durations = nullptr;
  };
  template <class Map>
  static InEdges in_edges_of(const Map& roadmap) {
    static_assert(std::is_same_v<typename Map::ConfigType, Config>,
                  "rogue: a wavefront over a roadmap of another configuration type");
    if constexpr (requires { roadmap.graph(); }) {
      return {&roadmap.graph()};
    } else {
      static_assert(
          requires {
            roadmap.in_row_starts();
            roadmap.in_sources();
            roadmap.in_durations();
          },
          "rogue: LazyWavefront reads a Roadmap's graph or a MappedRoadmap's in-edge rows");
      return {nullptr, roadmap.in_row_starts(), roadmap.in_sources(), roadmap.in_durations()};
    }
  }
  struct Search {
    InEdges in;
    std::size_t base = 0;
    std::size_t goal = 0;
    std::vector<In> overlay_in;  ///< grouped by target, in insertion order within a target
    detail::ZeroedArray<WavefrontEntry> label;  ///< meaningful where state != 0
    detail::ZeroedArray<std::uint8_t> state;
    std::vector<Item> heap;  ///< a min-heap by (cost, vertex), stale entries included
    std::size_t settled_count = 0, relaxations = 0, heap_pushes = 0;
    bool finished = false;
    Wavefront full;  ///< once finished
  };

  LazyWavefront(InEdges in, std::size_t base, const QueryGraph<Config>* overlay, std::size_t goal) {
    const std::size_t n = overlay ? overlay->num_vertices() : base;
    if (overlay && overlay->base_milestones() != base)
      throw std::invalid_argument("wavefront: the overlay was made for a roadmap of " +
                                  std::to_string(overlay->base_milestones()) +
                                  " milestones, this one has " + std::to_string(base));
    if (goal >= n)
      throw std::out_of_range("wavefront: goal " + std::to_string(goal) + " but there are " +
                              std::to_string(n) + " milestones");
    s_.in = in;
    s_.base = base;
    s_.goal = goal;
    if (overlay) {
      for (const auto& e : overlay->edges())
        s_.overlay_in.push_back(In{e.target, e.source, e.duration});
      std::stable_sort(s_.overlay_in.begin(), s_.overlay_in.end(),
                       [](const In& a, const In& b) { return a.target < b.target; });
    }
    s_.label = detail::ZeroedArray<WavefrontEntry>(n);
    s_.state = detail::ZeroedArray<std::uint8_t>(n);
    s_.label[goal] = {0.0, Wavefront::none};
    s_.state[goal] = labelled;
    s_.heap.emplace_back(0.0, goal);
    s_.heap_pushes = 1;
  }

  /// Settles the next milestone; false (and the search finished) when none is left.
  bool settle_next() const {
    if (s_.finished) return false;
    auto& heap = s_.heap;
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<Item>());
      const auto [c, u] = heap.back();
      heap.pop_back();
      if (s_.state[u] == settled || c != s_.label[u].cost_to_go) continue;  // a stale entry
      s_.state[u] = settled;
      ++s_.settled_count;
      if (u < s_.base) {
        if (const auto* g = s_.in.graph) {
          for (auto [e, end] = boost::in_edges(u, *g); e != end; ++e)
            relax(boost::source(*e, *g), u, (*g)[*e].duration, c);
        } else {
          for (std::uint64_t k = s_.in.rows[u], end = s_.in.rows[u + 1]; k < end; ++k)
            relax(s_.in.sources[k], u, s_.in.durations[k], c);
        }
      }
      if (!s_.overlay_in.empty()) {
        auto it = std::lower_bound(s_.overlay_in.begin(), s_.overlay_in.end(), u,
                                   [](const In& a, std::size_t t) { return a.target < t; });
        for (; it != s_.overlay_in.end() && it->target == u; ++it)
          relax(it->source, u, it->duration, c);
      }
      return true;
    }
    finish();
    return false;
  }
  void relax(std::size_t from, std::size_t to, double duration, double cost_to) const {
    ++s_.relaxations;
    const double c = duration + cost_to;
    WavefrontEntry& l = s_.label[from];
    if (s_.state[from] == 0 || c < l.cost_to_go) {
      l = {c, static_cast<std::int64_t>(to)};
      s_.state[from] = labelled;
      s_.heap.emplace_back(c, from);
      std::push_heap(s_.heap.begin(), s_.heap.end(), std::greater<Item>());
      ++s_.heap_pushes;
    }
  }
  /// Every milestone still unlabelled is unreachable: the labels become the Wavefront.
  void finish() const {
    const std::size_t n = s_.state.size();
    Wavefront& w = s_.full;
    w.goal = s_.goal;
    w.cost_to_go.assign(n, std::numeric_limits<double>::infinity());
    w.successor.assign(n, Wavefront::none);
    for (std::size_t v = 0; v < n; ++v)
      if (s_.state[v] != 0) {
        w.cost_to_go[v] = s_.label[v].cost_to_go;
        w.successor[v] = s_.label[v].successor;
      }
    w.relaxations = s_.relaxations;
    w.heap_pushes = s_.heap_pushes;
    s_.label = {};
    s_.state = {};
    s_.heap = {};
    s_.overlay_in = {};
    s_.finished = true;
  }

  mutable std::mutex mutex_;
  mutable Search s_;
};

/// The wavefront toward roadmap milestone `goal`, every milestone settled. Throws
/// std::out_of_range for a goal that is not a milestone.
template <PlanningRoadmap Map>
Wavefront compute_wavefront(const Map& roadmap, std::size_t goal) {
  return LazyWavefront<typename Map::ConfigType>(roadmap, goal).settle_all();
}

/// The wavefront over roadmap + overlay toward `goal` (a roadmap or overlay milestone, typically
/// the vertex connect_goal returned), every milestone settled; indexed by roadmap then overlay ids.
template <PlanningRoadmap Map>
Wavefront compute_wavefront(const Map& roadmap, const QueryGraph<typename Map::ConfigType>& overlay,
                            std::size_t goal) {
  return LazyWavefront<typename Map::ConfigType>(roadmap, overlay, goal).settle_all();
}

/// The milestones from v to the goal along successors (v first, the goal last); empty when the
/// goal is unreachable from v. For a Wavefront or a LazyWavefront (which it settles as far as v,
/// hence every milestone on v's path).
template <class W>
requires requires(const W& w, std::size_t v) {
  { w.reachable(v) } -> std::convertible_to<bool>;
  { w.successor_of(v) } -> std::convertible_to<std::optional<std::size_t>>;
}
std::vector<std::size_t> wavefront_path(const W& w, std::size_t v) {
  std::vector<std::size_t> path;
  if (!w.reachable(v)) return path;
  path.push_back(v);
  while (const auto s = w.successor_of(path.back())) path.push_back(*s);
  return path;
}

}  // namespace rogue
