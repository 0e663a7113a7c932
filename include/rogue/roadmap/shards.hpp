#pragma once
/// \file
/// Joining the parts of a roadmap build that was shared out over processes.
///
/// A build with RoadmapBuildParams::shard = {k, count} has every milestone and only the
/// out-edges of the sources i with i % count == k. merge_roadmap_shards takes the `count` parts
/// (in any order) and returns the roadmap one whole build makes: the same milestones, each
/// source's out-edges in the order its own part found them (targets ascending, as the builder
/// tries them), and statistics summed over the parts. Saved, it is byte for byte the file of a
/// single-process build, because nothing in the file depends on how the work was shared.
///
/// The parts must agree: same milestones (bit for bit), same fingerprint, same rejected count,
/// and each part's edges must come from the sources of exactly one shard; std::invalid_argument
/// names the first disagreement (a part of another build, or two copies of one part).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "rogue/roadmap/roadmap.hpp"

namespace rogue {

template <class Config, class Metric>
Roadmap<Config, Metric> merge_roadmap_shards(const std::vector<Roadmap<Config, Metric>>& parts) {
  if (parts.empty()) throw std::invalid_argument("merge_roadmap_shards: no parts");
  const Roadmap<Config, Metric>& first = parts.front();
  const std::size_t n = first.num_milestones(), count = parts.size();
  auto fail = [](std::size_t k, const std::string& what) {
    return std::invalid_argument("merge_roadmap_shards: part " + std::to_string(k) + " " + what);
  };
  // owner[i % count]: the part holding the out-edges of source i's shard.
  std::vector<std::size_t> owner(count, count);
  for (std::size_t k = 0; k < count; ++k) {
    const auto& part = parts[k];
    if (part.num_milestones() != n)
      throw fail(k, "has " + std::to_string(part.num_milestones()) + " milestones, part 0 has " +
                        std::to_string(n));
    for (std::size_t v = 0; v < n; ++v)
      for (int a = 0; a < Config::RowsAtCompileTime; ++a)
        if (std::bit_cast<std::uint64_t>(part.milestone(v)[a]) !=
            std::bit_cast<std::uint64_t>(first.milestone(v)[a]))
          throw fail(k, "differs from part 0 at milestone " + std::to_string(v));
    if (!(part.fingerprint() == first.fingerprint()))
      throw fail(k, "has another fingerprint than part 0: a part of another build");
    if (part.stats().rejected_milestones != first.stats().rejected_milestones)
      throw fail(k, "rejected another number of grid milestones than part 0");
    std::size_t shard = count;  // the shard of the first source with edges
    for (std::size_t v = 0; v < n; ++v) {
      if (boost::out_degree(v, part.graph()) == 0) continue;
      if (shard == count) shard = v % count;
      if (v % count != shard)
        throw fail(k, "has out-edges of sources " + std::to_string(shard) + " and " +
                          std::to_string(v) + ", which belong to different shards of " +
                          std::to_string(count));
    }
    if (shard == count) continue;  // no edges: its sources found none
    if (owner[shard] != count)
      throw fail(k, "holds shard " + std::to_string(shard) + " as part " +
                        std::to_string(owner[shard]) + " does");
    owner[shard] = k;
  }

  Roadmap<Config, Metric> whole(first.metric());
  for (std::size_t v = 0; v < n; ++v) whole.add_milestone(first.milestone(v));
  std::vector<RoadmapEdge> edges;
  std::size_t total = 0;
  for (const auto& part : parts) total += part.num_edges();
  edges.reserve(total);
  for (std::size_t v = 0; v < n; ++v) {
    if (owner[v % count] == count) continue;
    const auto& g = parts[owner[v % count]].graph();
    for (auto [e, end] = boost::out_edges(v, g); e != end; ++e)
      edges.push_back({v, boost::target(*e, g), g[*e].duration});
  }
  whole.add_edges(edges);
  RoadmapStats& st = whole.stats();
  st.milestones = n;
  st.rejected_milestones = first.stats().rejected_milestones;
  st.edges = whole.num_edges();
  for (const auto& part : parts) {
    st.rollouts += part.stats().rollouts;
    st.dynamics_steps += part.stats().dynamics_steps;
    st.controller_calls += part.stats().controller_calls;
    st.seconds = std::max(st.seconds, part.stats().seconds);
  }
  whole.fingerprint() = first.fingerprint();
  return whole;
}

}  // namespace rogue
