#pragma once
/// \file
/// A roadmap in rows: each milestone's out-edges in order, as a file stores them (12 bytes an
/// edge) and as the CSR graph is built from them. Roadmap, RoadmapRows (a file's, read in place)
/// and an update's result (UpdatedRoadmapRows) all read this way, so one encoder writes them all
/// and an update can go from file to file without building a graph.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>
#include <iterator>
#include <type_traits>

namespace rogue {

/// One out-edge of a milestone given in rows (Roadmap::assign_rows): its target and the
/// rollout's duration in seconds.
struct OutEdge {
  std::size_t target = 0;
  double duration = 0.0;
};

/// What reads like a roadmap in rows: Roadmap, RoadmapRows (a file's, roadmap_io.hpp), an
/// update's result (UpdatedRoadmapRows, update.hpp). Milestone v's out-edges are out_edge(v, 0),
/// ..., out_edge(v, out_degree(v) - 1); save_roadmap writes any of them.
template <class R>
concept RoadmapInRows = requires(const R& r, std::size_t v) {
  { R::dimension } -> std::convertible_to<int>;
  { r.num_milestones() } -> std::convertible_to<std::size_t>;
  { r.num_edges() } -> std::convertible_to<std::size_t>;
  r.milestone(v);
  { r.out_degree(v) } -> std::convertible_to<std::size_t>;
  { r.out_edge(v, v) } -> std::convertible_to<OutEdge>;
  r.stats();
  r.fingerprint();
};

namespace detail {

/// A forward iterator over the edges of a roadmap given in rows (Roadmap::assign_rows), for the
/// CSR graph's constructor, which reads its input twice (degrees, then placement): edge j of
/// milestone v, for v ascending and j < degree_of(v), yielded as `yield(v, j)` (the (source,
/// target) pair or the edge's properties). Nothing is copied: a file's rows are read in place.
template <class DegreeOf, class Yield>
class RowIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = std::invoke_result_t<const Yield&, std::size_t, std::size_t>;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = value_type;

  RowIterator() = default;
  RowIterator(std::size_t v, std::size_t n, const DegreeOf* degree_of, const Yield* yield)
      : v_(v), n_(n), degree_of_(degree_of), yield_(yield) {
    if (v_ < n_) degree_ = static_cast<std::size_t>((*degree_of_)(v_));
    skip_finished_rows();
  }
  value_type operator*() const { return (*yield_)(v_, j_); }
  RowIterator& operator++() {
    ++j_;
    skip_finished_rows();
    return *this;
  }
  RowIterator operator++(int) {
    RowIterator was = *this;
    ++*this;
    return was;
  }
  bool operator==(const RowIterator& o) const { return v_ == o.v_ && j_ == o.j_; }

 private:
  // The current row's degree is kept: the constructor walks the edges several times.
  void skip_finished_rows() {
    while (j_ >= degree_ && v_ < n_) {
      if (++v_ < n_) degree_ = static_cast<std::size_t>((*degree_of_)(v_));
      j_ = 0;
    }
  }
  std::size_t v_ = 0, j_ = 0, n_ = 0, degree_ = 0;
  const DegreeOf* degree_of_ = nullptr;
  const Yield* yield_ = nullptr;
};

}  // namespace detail

}  // namespace rogue
