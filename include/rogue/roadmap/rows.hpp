#pragma once
/// \file
/// A roadmap in rows: each milestone's out-edges in order, as a file stores them (12 bytes an
/// edge) and as the CSR graph is built from them. Roadmap, RoadmapRows (a file's, read in place)
/// and an update's result (UpdatedRoadmapRows) all read this way (the role, RoadmapInRows, and
/// OutEdge are in concepts/roadmap_in_rows.hpp), so one encoder writes them all and an update
/// can go from file to file without building a graph.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <cstddef>
#include <iterator>
#include <type_traits>

#include "rogue/concepts/roadmap_in_rows.hpp"  // OutEdge and RoadmapInRows

namespace rogue::detail {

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

}  // namespace rogue::detail
