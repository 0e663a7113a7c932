#pragma once
/// \file
/// Roadmap: the Roadmap with Gaps of RoGuE (Roadmaps with Gaps over Controllers) on Boost.Graph.
///
/// Milestones are configurations; a directed edge q_i -> q_j says that the controller, started at
/// rest at q_i, brought the robot into the ball B(q_j, eps) without collision, and its `duration`
/// is that rollout's duration in seconds. Chained edges are not dynamically feasible (each ends
/// near, not at, its target): these are the gaps. The graph is a
/// boost::compressed_sparse_row_graph<bidirectionalS> with bundled properties, so every
/// Boost.Graph algorithm runs on `graph()`; the backward wavefront needs the in-edges, hence
/// bidirectional.
///
/// Why compressed sparse rows: a roadmap is built once and then only read, and it is large (a
/// site's roadmap has millions of edges). An adjacency list allocates a node per edge and a vector
/// per vertex and direction; the CSR graph holds the edges in a few contiguous arrays (about 32
/// bytes an edge with its in-edge index), so it is made from a file in a few linear passes, with
/// no allocation per edge. The price: edges are added in batches (add_edges), each batch rebuilding
/// the arrays in O(V + E), which is what the builder and the loader do once.
///
/// Besides the graph a Roadmap holds:
/// - a KD-tree over the milestones under the roadmap's configuration metric, kept in step with the
///   graph (milestone v is point v of the tree), for the nearest-milestone lookup of RoGuE-Tree;
/// - the statistics of the build that produced it (RoadmapStats);
/// - a Fingerprint: ordered key=value pairs saying what it was built for, so that a saved roadmap
///   is never used for another world, system, controller or parameter set (see roadmap_io.hpp).
///
/// The graph is only reachable as const: milestones and edges are added through the Roadmap, so
/// the tree cannot drift from the graph. A query adds its start and goal to a QueryGraph overlay
/// (below), never to the roadmap, so one roadmap can serve concurrent queries.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/transform_iterator.hpp>
#include <cassert>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/nearest_neighbors.hpp"
#include "rogue/concepts/planning_roadmap.hpp"
#include "rogue/nn/kd_tree.hpp"
#include "rogue/roadmap/rows.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue {

/// Vertex bundle: the milestone's configuration.
template <class Config>
struct MilestoneProperties {
  Config q;
};

/// Edge bundle: the duration of the rollout that made the edge, seconds (>= 0).
struct EdgeProperties {
  double duration = 0.0;
};

/// An edge for Roadmap::add_edges: source -> target, the rollout's duration in seconds.
struct RoadmapEdge {
  std::size_t source = 0;
  std::size_t target = 0;
  double duration = 0.0;
};

/// The Boost.Graph type of a roadmap over Config: compressed sparse rows with in-edges. Out-edges
/// of a vertex keep the order they were added in; in-edges are ordered by source, then by that.
template <class Config>
using RoadmapGraph =
    boost::compressed_sparse_row_graph<boost::bidirectionalS, MilestoneProperties<Config>,
                                       EdgeProperties>;

namespace detail {

template <class Config>
concept FixedSizeConfig = requires {
  Config::RowsAtCompileTime;
}
&&(Config::RowsAtCompileTime > 0);

/// "(w0, w1, w2) wrapped (0, 0, 1)" for metrics that expose their weights and wrapped axes
/// (WeightedMetric), nullopt for others. The builder records it in the fingerprint.
template <class Metric>
std::optional<std::string> describe_metric(const Metric& m) {
  if constexpr (requires {
                  m.weights();
                  m.wrapped();
                }) {
    std::string s = "weights " + format_values(m.weights()) + " wrapped (";
    bool first = true;
    for (const bool w : m.wrapped()) {
      s += (first ? "" : ", ") + std::string(w ? "1" : "0");
      first = false;
    }
    return s + ")";
  } else {
    return std::nullopt;
  }
}

}  // namespace detail

/// A Roadmap with Gaps over fixed-size configurations (e.g. Eigen::Vector3d for x, y, heading).
/// `Metric` is the configuration metric of the nearest-milestone lookup; the builder uses the one
/// its rollouts use for the eps-ball. The default, WeightedMetric<N>, is the library's metric with
/// runtime weights; default-constructed it is plain Euclidean, so pass the metric you built with.
template <detail::FixedSizeConfig Config,
          AxisDecomposableDistance<Config> Metric = WeightedMetric<Config::RowsAtCompileTime>>
class Roadmap {
 public:
  using ConfigType = Config;
  using MetricType = Metric;
  using Graph = RoadmapGraph<Config>;
  using Vertex = typename boost::graph_traits<Graph>::vertex_descriptor;  // std::size_t, 0..n-1
  using Edge = typename boost::graph_traits<Graph>::edge_descriptor;
  /// Number of configuration axes.
  static constexpr int dimension = Config::RowsAtCompileTime;

  /// An empty roadmap whose nearest-milestone lookup uses `metric`.
  explicit Roadmap(Metric metric = Metric()) : metric_(metric), index_(std::move(metric)) {}

  /// The graph, read-only: add milestones and edges through the Roadmap.
  const Graph& graph() const { return graph_; }

  /// Adds a milestone; returns its vertex (0, 1, 2, ... in insertion order). Throws
  /// std::invalid_argument when q has a NaN or infinite coordinate.
  Vertex add_milestone(const Config& q) {
    if (!all_finite(q))
      throw std::invalid_argument("Roadmap::add_milestone: milestone " +
                                  std::to_string(num_milestones()) + " " +
                                  detail::format_values(q) + " is not finite");
    const Vertex v = boost::add_vertex(graph_, MilestoneProperties<Config>{q});
    [[maybe_unused]] const std::size_t id = index_.insert(q);
    // The lookup returns tree ids as vertices: both count from 0 in insertion order.
    assert(id == v);
    return v;
  }

  /// Adds the edges, each after the out-edges its source already has, in the order given.
  /// O(V + E) for the whole batch: add many edges at once rather than one by one. Throws, before
  /// changing anything, std::out_of_range for a vertex that is not a milestone and
  /// std::invalid_argument for a duration that is negative or not finite (the wavefront's
  /// Dijkstra needs non-negative weights). Parallel edges and self-loops are allowed.
  void add_edges(const std::vector<RoadmapEdge>& more) {
    const std::size_t n = num_milestones();
    for (const RoadmapEdge& e : more) {
      if (e.source >= n || e.target >= n)
        throw std::out_of_range("Roadmap::add_edge: edge " + std::to_string(e.source) + " -> " +
                                std::to_string(e.target) + " but the roadmap has " +
                                std::to_string(n) + " milestones");
      if (!(e.duration >= 0.0) || !std::isfinite(e.duration))
        throw std::invalid_argument("Roadmap::add_edge: duration of " + std::to_string(e.source) +
                                    " -> " + std::to_string(e.target) +
                                    " must be finite and >= 0, got " +
                                    detail::format_double(e.duration));
    }
    if (more.empty()) return;
    if (num_edges() == 0) {  // the builder's and the loader's case: no copy of the batch
      rebuild(more);
      return;
    }
    std::vector<RoadmapEdge> all;
    all.reserve(num_edges() + more.size());
    for (std::size_t v = 0; v < n; ++v)
      for (auto [e, end] = boost::out_edges(v, graph_); e != end; ++e)
        all.push_back({v, boost::target(*e, graph_), graph_[*e].duration});
    all.insert(all.end(), more.begin(), more.end());
    rebuild(all);
  }
  /// Gives a roadmap without edges its edges in rows, as a file stores them: milestone v's
  /// out-edges are edge_of(v, 0), ..., edge_of(v, degree_of(v) - 1) (each an OutEdge), in that
  /// order. The graph is built straight from the callables, with no edge list in between (which
  /// cost a large roadmap's load, and a build's or an update's assembly, more than their work).
  /// Both are called several times per milestone and edge (a check, then the CSR constructor's
  /// passes) and must give the same answers each time. Throws like add_edges, and
  /// std::logic_error when the roadmap has edges already.
  template <class DegreeOf, class EdgeOf>
  void assign_rows(DegreeOf degree_of, EdgeOf edge_of) {
    if (num_edges() != 0)
      throw std::logic_error("Roadmap::assign_rows: the roadmap has edges already");
    const std::size_t n = num_milestones();
    std::size_t m = 0;
    for (std::size_t u = 0; u < n; ++u) {
      const auto degree = static_cast<std::size_t>(degree_of(u));
      for (std::size_t j = 0; j < degree; ++j) {
        const OutEdge e = edge_of(u, j);
        if (e.target >= n)
          throw std::out_of_range("Roadmap::assign_rows: edge " + std::to_string(u) + " -> " +
                                  std::to_string(e.target) + " but the roadmap has " +
                                  std::to_string(n) + " milestones");
        if (!(e.duration >= 0.0) || !std::isfinite(e.duration))
          throw std::invalid_argument("Roadmap::assign_rows: duration of " + std::to_string(u) +
                                      " -> " + std::to_string(e.target) +
                                      " must be finite and >= 0, got " +
                                      detail::format_double(e.duration));
      }
      m += degree;
    }
    if (m == 0) return;
    auto ends = [&edge_of](std::size_t v, std::size_t j) {
      return std::pair<std::size_t, std::size_t>(v, edge_of(v, j).target);
    };
    auto property = [&edge_of](std::size_t v, std::size_t j) {
      return EdgeProperties{edge_of(v, j).duration};
    };
    using Ends = detail::RowIterator<DegreeOf, decltype(ends)>;
    using Property = detail::RowIterator<DegreeOf, decltype(property)>;
    Graph rebuilt(boost::edges_are_unsorted_multi_pass, Ends(0, n, &degree_of, &ends),
                  Ends(n, n, &degree_of, &ends), Property(0, n, &degree_of, &property), n);
    for (std::size_t v = 0; v < n; ++v) rebuilt[v] = graph_[v];
    graph_ = std::move(rebuilt);
  }
  /// Adds the edge u -> v with a rollout duration in seconds: add_edges with one edge, so
  /// O(V + E); see there for the errors.
  Edge add_edge(Vertex u, Vertex v, double duration) {
    add_edges({RoadmapEdge{u, v, duration}});
    auto [first, end] = boost::out_edges(u, graph_);
    return *(first + (boost::out_degree(u, graph_) - 1));
  }

  std::size_t num_milestones() const { return boost::num_vertices(graph_); }
  std::size_t num_edges() const { return boost::num_edges(graph_); }
  bool empty() const { return num_milestones() == 0; }
  /// The configuration of milestone v (v < num_milestones()).
  const Config& milestone(Vertex v) const { return graph_[v].q; }
  /// The duration of edge e, seconds.
  double duration(const Edge& e) const { return graph_[e].duration; }
  /// Milestone v's out-edges in rows, as assign_rows takes them and a file stores them.
  std::size_t out_degree(Vertex v) const { return boost::out_degree(v, graph_); }
  OutEdge out_edge(Vertex v, std::size_t j) const {
    const Edge e = *(boost::out_edges(v, graph_).first + static_cast<std::ptrdiff_t>(j));
    return {boost::target(e, graph_), graph_[e].duration};
  }
  /// Milestone v's in-edges, by source, then in the sources' out-edge order (PlanningRoadmap);
  /// in_edge is O(j) (Boost's in-edge iterator only steps forward: walk graph() for all of them).
  std::size_t in_degree(Vertex v) const { return boost::in_degree(v, graph_); }
  InEdge in_edge(Vertex v, std::size_t j) const {
    const Edge e = *std::next(boost::in_edges(v, graph_).first, static_cast<std::ptrdiff_t>(j));
    return {boost::source(e, graph_), graph_[e].duration};
  }

  /// The milestone closest to q under the metric (ties: smallest vertex) with its distance;
  /// nullopt when the roadmap is empty. O(log n) expected.
  std::optional<Neighbor> nearest_milestone(const Config& q) const { return index_.nearest(q); }
  /// Replaces out with the min(k, n) milestones closest to q, ascending by (distance, vertex).
  void k_nearest_milestones(const Config& q, std::size_t k, std::vector<Neighbor>& out) const {
    index_.k_nearest(q, k, out);
  }
  /// Replaces out with every milestone within distance r of q, in no particular order.
  void milestones_within(const Config& q, double r, std::vector<Neighbor>& out) const {
    index_.within(q, r, out);
  }

  const Metric& metric() const { return metric_; }
  /// Statistics of the build (set by the builder and the loader; yours to update otherwise).
  RoadmapStats& stats() { return stats_; }
  const RoadmapStats& stats() const { return stats_; }
  /// What the roadmap was built for; add your own keys with `fingerprint().set(key, value)`.
  Fingerprint& fingerprint() { return fingerprint_; }
  const Fingerprint& fingerprint() const { return fingerprint_; }

 private:
  /// The graph with the same milestones and exactly `edges`, read in place through iterators.
  /// The counting sort by source keeps the given order within a source (out-edge order).
  void rebuild(const std::vector<RoadmapEdge>& edges) {
    auto ends = [](const RoadmapEdge& e) {
      return std::pair<std::size_t, std::size_t>(e.source, e.target);
    };
    auto property = [](const RoadmapEdge& e) { return EdgeProperties{e.duration}; };
    Graph rebuilt(boost::edges_are_unsorted_multi_pass,
                  boost::make_transform_iterator(edges.begin(), ends),
                  boost::make_transform_iterator(edges.end(), ends),
                  boost::make_transform_iterator(edges.begin(), property), num_milestones());
    for (std::size_t v = 0; v < num_milestones(); ++v) rebuilt[v] = graph_[v];
    graph_ = std::move(rebuilt);
  }

  Graph graph_;
  Metric metric_;
  KdTree<Config, Metric> index_;
  RoadmapStats stats_;
  Fingerprint fingerprint_;
};

/// The Roadmap of anything in rows (RoadmapInRows: a file's RoadmapRows, an update's result):
/// its milestones, edges, statistics and fingerprint, looked up with `metric`.
template <class Metric, RoadmapInRows R>
auto roadmap_from_rows(const R& rows, Metric metric) {
  using Config = std::decay_t<decltype(rows.milestone(0))>;
  Roadmap<Config, Metric> roadmap(std::move(metric));
  for (std::size_t v = 0; v < rows.num_milestones(); ++v) roadmap.add_milestone(rows.milestone(v));
  roadmap.assign_rows([&](std::size_t v) { return rows.out_degree(v); },
                      [&](std::size_t v, std::size_t j) { return rows.out_edge(v, j); });
  roadmap.stats() = rows.stats();
  roadmap.fingerprint() = rows.fingerprint();
  return roadmap;
}

/// The per-query part of a roadmap: extra milestones (the query's start M(x0) and goal qG) and
/// extra edges, laid over a shared Roadmap that stays untouched.
///
/// Why an overlay rather than a copy: a planning run answers many queries against one roadmap,
/// possibly from several threads. Adding the query's milestones to the roadmap itself would make
/// queries interfere; copying the roadmap per query costs a copy of every adjacency list and of
/// the KD-tree. The overlay holds only what the query adds (two vertices and the few hundred edges
/// their rollouts found), and compute_wavefront and nearest_milestone take it into account.
///
/// Vertex ids continue the roadmap's: the overlay of a roadmap with n milestones numbers its own
/// milestones n, n+1, ... in the order they are added, so a wavefront over roadmap + overlay is
/// indexed by one id space. An overlay belongs to the roadmap it was made for (same n).
template <class Config>
class QueryGraph {
 public:
  /// An overlay edge; at least one endpoint is usually an overlay milestone.
  struct Edge {
    std::size_t source;
    std::size_t target;
    double duration;  ///< seconds, >= 0
  };

  /// An empty overlay over a roadmap of `base_milestones` milestones.
  explicit QueryGraph(std::size_t base_milestones = 0) : base_(base_milestones) {}
  /// An empty overlay over `roadmap` (a Roadmap, a MappedRoadmap).
  template <PlanningRoadmap Map>
  explicit QueryGraph(const Map& roadmap) : QueryGraph(roadmap.num_milestones()) {}

  /// Adds a milestone; returns its id (base_milestones() + number added before it). Throws
  /// std::invalid_argument when q is not finite.
  std::size_t add_milestone(const Config& q) {
    if (!all_finite(q))
      throw std::invalid_argument("QueryGraph::add_milestone: " + detail::format_values(q) +
                                  " is not finite");
    configs_.push_back(q);
    return base_ + configs_.size() - 1;
  }
  /// Adds the edge u -> v. Throws std::out_of_range for an id beyond num_vertices() and
  /// std::invalid_argument for a negative or non-finite duration.
  void add_edge(std::size_t u, std::size_t v, double duration) {
    if (u >= num_vertices() || v >= num_vertices())
      throw std::out_of_range("QueryGraph::add_edge: edge " + std::to_string(u) + " -> " +
                              std::to_string(v) + " but roadmap + overlay have " +
                              std::to_string(num_vertices()) + " milestones");
    if (!(duration >= 0.0) || !std::isfinite(duration))
      throw std::invalid_argument("QueryGraph::add_edge: duration must be finite and >= 0, got " +
                                  detail::format_double(duration));
    edges_.push_back(Edge{u, v, duration});
  }

  /// Milestones of the roadmap underneath.
  std::size_t base_milestones() const { return base_; }
  /// Roadmap milestones plus overlay milestones: the size of a wavefront over both.
  std::size_t num_vertices() const { return base_ + configs_.size(); }
  /// Overlay milestones only.
  std::size_t num_extra() const { return configs_.size(); }
  bool is_extra(std::size_t v) const { return v >= base_ && v < num_vertices(); }
  /// The configuration of overlay milestone v (is_extra(v)).
  const Config& milestone(std::size_t v) const {
    assert(is_extra(v));
    return configs_[v - base_];
  }
  /// The overlay's edges in the order they were added.
  const std::vector<Edge>& edges() const { return edges_; }
  /// Forgets every overlay milestone and edge (for the next query over the same roadmap).
  void clear() {
    configs_.clear();
    edges_.clear();
  }

 private:
  std::size_t base_;
  std::vector<Config> configs_;
  std::vector<Edge> edges_;
};

/// The configuration of v in roadmap + overlay.
template <PlanningRoadmap Map, class Config = typename Map::ConfigType>
const Config& milestone(const Map& roadmap, const QueryGraph<Config>& overlay, std::size_t v) {
  return v < roadmap.num_milestones() ? roadmap.milestone(v) : overlay.milestone(v);
}

/// The milestone of roadmap + overlay closest to q under the roadmap's metric (ties: smallest
/// id, so a roadmap milestone wins a tie); nullopt when both are empty. The overlay is scanned:
/// it holds a query's few milestones.
template <PlanningRoadmap Map, class Config = typename Map::ConfigType>
std::optional<Neighbor> nearest_milestone(const Map& roadmap, const QueryGraph<Config>& overlay,
                                          const Config& q) {
  std::optional<Neighbor> best = roadmap.nearest_milestone(q);
  for (std::size_t v = overlay.base_milestones(); v < overlay.num_vertices(); ++v) {
    const double d = roadmap.metric().distance(overlay.milestone(v), q);
    if (!best || d < best->distance) best = Neighbor{v, d};
  }
  return best;
}

/// Whether two roadmaps have the same milestones (bit for bit, in the same order) and the same
/// out-edges per milestone (targets and durations bit for bit, in the same order). Statistics and
/// fingerprints are not compared.
template <class Config, class Metric>
bool same_graph(const Roadmap<Config, Metric>& a, const Roadmap<Config, Metric>& b) {
  if (a.num_milestones() != b.num_milestones() || a.num_edges() != b.num_edges()) return false;
  for (std::size_t v = 0; v < a.num_milestones(); ++v) {
    if (a.milestone(v) != b.milestone(v)) return false;
    auto [ai, ae] = boost::out_edges(v, a.graph());
    auto [bi, be] = boost::out_edges(v, b.graph());
    for (; ai != ae && bi != be; ++ai, ++bi)
      if (boost::target(*ai, a.graph()) != boost::target(*bi, b.graph()) ||
          std::bit_cast<std::uint64_t>(a.duration(*ai)) !=
              std::bit_cast<std::uint64_t>(b.duration(*bi)))
        return false;
    if (ai != ae || bi != be) return false;
  }
  return true;
}

}  // namespace rogue
