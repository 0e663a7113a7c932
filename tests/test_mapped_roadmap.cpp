// Mapped roadmap files (format version 5): the mapped roadmap equals the loaded one on every
// milestone, out-edge, in-edge and cost, and finds the same nearest milestones; every truncation
// and every altered byte is refused; values out of bounds, in-edges that are not the out-edges
// reversed and a wrong nearest-milestone index are refused by name even when the checksums were
// recomputed over them.
#include <doctest/doctest.h>

#include "temp_dir.hpp"

#include "narrow_fixture.hpp"

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "rogue/base/random.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/roadmap_io.hpp"

using namespace rogue;
using rogue::test::TempDir;

namespace {

using Config = Eigen::Vector3d;
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}
std::string read(const fs::path& p) {
  return detail::read_whole_file(p, "roadmap");
}

Roadmap<Config> small_roadmap(std::size_t n) {
  Roadmap<Config> r(se2_metric(1.0, 0.5));
  Rng rng(9);
  for (std::size_t v = 0; v < n; ++v)
    r.add_milestone(Config(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.angle()));
  std::vector<RoadmapEdge> edges;
  for (std::size_t v = 0; v < n && n > 1; ++v)
    for (int k = 0, d = static_cast<int>(rng.uniform_int(0, 5)); k < d; ++k) {  // odd m too
      auto t = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(n) - 2));
      if (t >= v) ++t;
      edges.push_back({v, t, k == 0 ? 0.0 : rng.uniform(0.1, 10.0)});
    }
  r.add_edges(edges);
  r.stats() = RoadmapStats{.milestones = n, .rejected_milestones = 3, .edges = edges.size()};
  r.fingerprint().set("scenario", "test");
  r.fingerprint().set("metric", *detail::describe_metric(se2_metric(1.0, 0.5)));
  return r;
}

/// Every milestone, edge target and duration bit for bit, in order; statistics and fingerprint.
template <class A, class B>
void check_same_rows(const A& a, const B& b) {
  REQUIRE(a.num_milestones() == b.num_milestones());
  REQUIRE(a.num_edges() == b.num_edges());
  for (std::size_t v = 0; v < a.num_milestones(); ++v) {
    for (int k = 0; k < 3; ++k)
      CHECK(std::bit_cast<std::uint64_t>(double(a.milestone(v)[k])) ==
            std::bit_cast<std::uint64_t>(double(b.milestone(v)[k])));
    REQUIRE(a.out_degree(v) == b.out_degree(v));
    for (std::size_t j = 0; j < a.out_degree(v); ++j) {
      CHECK(a.out_edge(v, j).target == b.out_edge(v, j).target);
      CHECK(std::bit_cast<std::uint64_t>(a.out_edge(v, j).duration) ==
            std::bit_cast<std::uint64_t>(b.out_edge(v, j).duration));
    }
  }
  CHECK(a.stats().milestones == b.stats().milestones);
  CHECK(a.stats().edges == b.stats().edges);
  CHECK(a.stats().rejected_milestones == b.stats().rejected_milestones);
  CHECK(a.fingerprint() == b.fingerprint());
}

/// Every in-edge of every milestone, in order, bit for bit (what the wavefront relaxes).
template <class A, class B>
void check_same_in_edges(const A& a, const B& b) {
  REQUIRE(a.num_milestones() == b.num_milestones());
  for (std::size_t v = 0; v < a.num_milestones(); ++v) {
    REQUIRE(a.in_degree(v) == b.in_degree(v));
    for (std::size_t j = 0; j < a.in_degree(v); ++j) {
      CHECK(a.in_edge(v, j).source == b.in_edge(v, j).source);
      CHECK(std::bit_cast<std::uint64_t>(a.in_edge(v, j).duration) ==
            std::bit_cast<std::uint64_t>(b.in_edge(v, j).duration));
    }
  }
}

/// The nearest milestone (id and distance, bit for bit) of random queries, some at the
/// milestones themselves, some with headings beyond +-pi, some far outside the roadmap.
template <class A, class B>
void check_same_nearest(const A& a, const B& b) {
  Rng rng(17);
  for (int k = 0; k < 600; ++k) {
    Config q(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-9, 9));
    if (k % 3 == 0) q = a.milestone(static_cast<std::size_t>(k) % a.num_milestones());
    if (k % 5 == 0) q += Config(1e-12, 0, 2 * M_PI);
    const auto x = a.nearest_milestone(q), y = b.nearest_milestone(q);
    REQUIRE(x);
    REQUIRE(y);
    CAPTURE(k);
    CHECK(x->id == y->id);
    CHECK(std::bit_cast<std::uint64_t>(x->distance) == std::bit_cast<std::uint64_t>(y->distance));
  }
}

/// The image with its two checksums recomputed: what a writer with a bug would produce.
std::string resealed(std::string image) {
  char* b = image.data();
  const auto at_q = detail::load_le<std::uint64_t>(b + 40);
  detail::WordHash h;
  for (std::size_t at = at_q; at < image.size() - 8; at += 8)
    h.add(detail::load_le<std::uint64_t>(b + at));
  detail::store_le<std::uint64_t>(b + 72, h.value());
  detail::store_le<std::uint64_t>(b + image.size() - 8,
                                  detail::checksum_of(std::string_view(image).substr(0, at_q)));
  return image;
}

std::string refusal(const std::string& image) {
  try {
    (void)MappedRoadmap<Config>::over(image, "x.roadmap", {}, se2_metric(1.0, 0.5));
  } catch (const RoadmapFileError& e) {
    return e.problem();
  }
  return "";
}

}  // namespace

TEST_CASE("A mapped roadmap equals the loaded one on every milestone, edge and cost") {
  TempDir dir("rogue_test_mapped_roadmap_");
  const auto& narrow = *fixture::narrow_roadmap();
  {
    const Roadmap<Config>* r = &narrow;
    save_roadmap(dir / "v3.roadmap", *r);
    save_mapped_roadmap(dir / "v5.roadmap", *r);
    const auto loaded = load_roadmap<Config>(dir / "v3.roadmap", r->fingerprint(), r->metric());
    const auto mapped = map_roadmap<Config>(dir / "v5.roadmap", r->fingerprint(), r->metric());
    CHECK(mapped.file_size() == fs::file_size(dir / "v5.roadmap"));
    CHECK(roadmap_file_version(dir / "v5.roadmap") == 5);
    CHECK(roadmap_file_version(dir / "v3.roadmap") == 3);
    CHECK(roadmap_file_version(dir / "none.roadmap") == 0);
    check_same_in_edges(mapped, loaded);
    check_same_nearest(mapped, loaded);
    check_same_rows(mapped, loaded);
    check_same_rows(mapped, *r);
    // The arrays are aligned where they lie, and the planner's roadmap made from them is the same.
    CHECK(reinterpret_cast<std::uintptr_t>(mapped.targets()) % 64 == 0);
    CHECK(reinterpret_cast<std::uintptr_t>(mapped.durations()) % 64 == 0);
    CHECK(reinterpret_cast<std::uintptr_t>(mapped.in_sources()) % 64 == 0);
    CHECK(reinterpret_cast<std::uintptr_t>(&mapped.milestone(1)) % 64 == 3 * sizeof(double) % 64);
    CHECK(same_graph(roadmap_from_rows(mapped, r->metric()), loaded));
    // Saving what was mapped gives the same bytes, and so does saving again.
    save_mapped_roadmap(dir / "again.roadmap", mapped);
    CHECK(read(dir / "again.roadmap") == read(dir / "v5.roadmap"));
    // Rows read back (load_roadmap_rows) and made mapped in memory give the same bytes too.
    const auto rows = load_roadmap_rows<Config>(dir / "v3.roadmap", {}, r->metric());
    const auto in_memory = mapped_from_rows(rows, r->metric());
    check_same_rows(in_memory, mapped);
    save_mapped_roadmap(dir / "from_rows.roadmap", in_memory);
    CHECK(read(dir / "from_rows.roadmap") == read(dir / "v5.roadmap"));
  }
  for (const std::size_t n : {1u, 2u, 24u, 25u, 40u, 700u}) {
    CAPTURE(n);
    const auto small = small_roadmap(n);
    save_mapped_roadmap(dir / "small.roadmap", small);
    const auto mapped = map_roadmap<Config>(dir / "small.roadmap", {}, small.metric());
    check_same_rows(mapped, small);
    check_same_in_edges(mapped, small);
    check_same_nearest(mapped, small);
  }
}

TEST_CASE("A mapped roadmap file is refused when truncated, altered anywhere, or not for us") {
  TempDir dir("rogue_test_mapped_roadmap_");
  const auto r = small_roadmap(30);
  save_mapped_roadmap(dir / "ok.roadmap", r);
  const std::string image = read(dir / "ok.roadmap");
  REQUIRE(refusal(image).empty());
  // Every truncation: the header's size says so.
  for (std::size_t cut = 0; cut < image.size(); ++cut) {
    CAPTURE(cut);
    const std::string problem = refusal(image.substr(0, cut));
    CHECK(!problem.empty());
    if (cut >= 8) CHECK(problem.find("truncated: file ends after") == 0);
  }
  // Every byte altered: refused, as damaged wherever the damage is covered by a checksum.
  const auto at_q = static_cast<std::size_t>(detail::load_le<std::uint64_t>(image.data() + 40));
  for (std::size_t at = 0; at < image.size(); ++at) {
    CAPTURE(at);
    std::string bad = image;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    const std::string problem = refusal(bad);
    REQUIRE(!problem.empty());
    const bool in_arrays = at >= at_q && at < image.size() - 8;
    const bool in_header =
        (at >= 24 && at < at_q && !(at >= 40 && at < 48)) || at >= image.size() - 8;
    if (in_arrays) CHECK(problem.find("arrays checksum mismatch") != std::string::npos);
    if (in_header) CHECK(problem.find("header checksum mismatch") != std::string::npos);
  }
  // Not what was asked for.
  Fingerprint other;
  other.set("scenario", "another");
  CHECK_THROWS_WITH_AS(map_roadmap<Config>(dir / "ok.roadmap", other, r.metric()),
                       doctest::Contains("fingerprint mismatch: built for scenario=test"),
                       RoadmapFileError);
  CHECK_THROWS_WITH_AS(map_roadmap<Config>(dir / "ok.roadmap", {}, se2_metric(1.0, 0.25)),
                       doctest::Contains("fingerprint mismatch"), RoadmapFileError);
  CHECK_THROWS_WITH_AS(map_roadmap<Eigen::Vector2d>(dir / "ok.roadmap", {}),
                       doctest::Contains("dimension mismatch"), RoadmapFileError);
  CHECK_THROWS_WITH_AS(map_roadmap<Config>(dir / "none.roadmap", {}),
                       doctest::Contains("no such file"), RoadmapFileError);
  // Each version read by its own reader, and the other named.
  save_roadmap(dir / "v3.roadmap", r);
  CHECK_THROWS_WITH_AS(map_roadmap<Config>(dir / "v3.roadmap", {}, r.metric()),
                       doctest::Contains("format version 3, expected 5"), RoadmapFileError);
  // The first mapped layout (version 4, without in-edges and index) is refused by name.
  std::string v4 = image;
  detail::store_le<std::uint32_t>(v4.data() + 8, 4);
  CHECK(refusal(v4).find("format version 4: the first mapped layout") == 0);
  write(dir / "v4.roadmap", v4);
  CHECK_THROWS_WITH_AS(load_roadmap<Config>(dir / "v4.roadmap", {}, r.metric()),
                       doctest::Contains("format version 4: the first mapped layout"),
                       RoadmapFileError);
  CHECK_THROWS_WITH_AS(load_roadmap_rows<Config>(dir / "v4.roadmap", {}, r.metric()),
                       doctest::Contains("format version 4: the first mapped layout"),
                       RoadmapFileError);
  // load_roadmap and load_roadmap_rows read either version, with either's checks.
  check_same_rows(load_roadmap_rows<Config>(dir / "ok.roadmap", {}, r.metric()), r);
  CHECK_THROWS_WITH_AS(load_roadmap_rows<Config>(dir / "ok.roadmap", other, r.metric()),
                       doctest::Contains("fingerprint mismatch"), RoadmapFileError);
  CHECK(same_graph(load_roadmap<Config>(dir / "ok.roadmap", {}, r.metric()), r));
  CHECK(same_graph(decode_roadmap<Config>(image, "x", {}, r.metric()), r));
  write(dir / "cut.roadmap", image.substr(0, image.size() - 1));
  CHECK_THROWS_WITH_AS(load_roadmap<Config>(dir / "cut.roadmap", {}, r.metric()),
                       doctest::Contains("truncated: file ends after"), RoadmapFileError);
  CHECK_THROWS_WITH_AS(load_roadmap<Config>(dir / "ok.roadmap", other, r.metric()),
                       doctest::Contains("fingerprint mismatch"), RoadmapFileError);
}

TEST_CASE("A mapped roadmap's values are checked even under recomputed checksums") {
  const auto r = small_roadmap(30);
  const std::string image = detail::encode_mapped_rows<3>(r, r.metric());
  const char* b = image.data();
  auto at = [&](std::size_t field) {
    return static_cast<std::size_t>(detail::load_le<std::uint64_t>(b + field));
  };
  REQUIRE(refusal(resealed(image)).empty());
  // An image read through typed pointers must be aligned: a misaligned one is the caller's error.
  const std::string shifted = " " + image;
  CHECK_THROWS_AS(
      MappedRoadmap<Config>::over(std::string_view(shifted).substr(1), "x", {}, r.metric()),
      std::invalid_argument);
  REQUIRE(r.num_edges() > 2);
  auto with = [&](std::size_t where, auto value) {
    std::string bad = image;
    detail::store_le(bad.data() + where, value);
    return refusal(resealed(bad));
  };
  CHECK(with(at(56), std::uint32_t{30}).find("refers to a missing milestone: the file has 30") !=
        std::string::npos);
  const std::size_t first_source = [&] {
    std::size_t v = 0;
    while (r.out_degree(v) == 0) ++v;
    return v;
  }();
  CHECK(with(at(56), static_cast<std::uint32_t>(first_source)).find("is a self-loop") !=
        std::string::npos);
  CHECK(with(at(64) + 8, std::bit_cast<std::uint64_t>(-1.0)).find("has duration -1") !=
        std::string::npos);
  CHECK(with(at(64), std::bit_cast<std::uint64_t>(std::nan(""))).find("expected finite") !=
        std::string::npos);
  CHECK(with(at(40), std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity()))
            .find("milestone 0") != std::string::npos);
  CHECK(with(at(40) + 8, std::bit_cast<std::uint64_t>(2e6)).find("lies beyond +-1e6") !=
        std::string::npos);
  CHECK(with(at(48) + 8, std::uint64_t{1} << 40).find("row start 1") != std::string::npos);
  CHECK(with(at(48), std::uint64_t{1}).find("row start 0") != std::string::npos);
  // An offset that breaks the layout, with the header checksum recomputed.
  CHECK(with(56, std::uint64_t{at(56) + 1}).find("do not fit") != std::string::npos);
  CHECK(with(64, std::uint64_t{at(64) + 64}).find("do not fit") != std::string::npos);
  CHECK(with(120, std::uint64_t{at(120) + 64}).find("do not fit") != std::string::npos);
  // The in-edges: bounds, rows, and the out-edges reversed.
  CHECK(with(at(88), std::uint32_t{30}).find("in-edge refers to a missing milestone") !=
        std::string::npos);
  CHECK(with(at(80) + 8, std::uint64_t{1} << 40).find("in-row start 1") != std::string::npos);
  CHECK(with(at(96), std::bit_cast<std::uint64_t>(123.0)).find("not the out-edges reversed") !=
        std::string::npos);
  CHECK(with(at(96), std::bit_cast<std::uint64_t>(-2.0)).find("has duration -2") !=
        std::string::npos);
  // The nearest-milestone index: its levels, ids, points and boxes.
  CHECK(with(104, std::uint64_t{7}).find("index has 7 levels, expected 1") != std::string::npos);
  const auto id0 = detail::load_le<std::uint32_t>(b + at(112));
  CHECK(with(at(112) + 4, id0)
            .find("entry 1 names milestone " + std::to_string(id0) + " a second time") !=
        std::string::npos);
  CHECK(with(at(112), std::uint32_t{99}).find("does not exist") != std::string::npos);
  CHECK(with(at(120), std::bit_cast<std::uint64_t>(1e5)).find("entry 0 is not milestone") !=
        std::string::npos);
  CHECK(with(at(128), std::bit_cast<std::uint64_t>(1e9)).find("box 0 does not hold its child") !=
        std::string::npos);
  CHECK(with(at(128) + 48, std::bit_cast<std::uint64_t>(1e9)).find("does not hold its entry") !=
        std::string::npos);
}
