// Roadmap files: round trip, and every way a file is refused, with the message naming the file
// and the problem.
#include <doctest/doctest.h>

#include "temp_dir.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/roadmap/roadmap_io.hpp"

using namespace rogue;
using rogue::test::TempDir;

namespace {

using Config = Eigen::Vector3d;
namespace fs = std::filesystem;

Fingerprint narrow_fingerprint() {
  Fingerprint f;
  f.set("scenario", "narrow");
  f.set("world", "0x0123456789abcdef");
  f.set("system", "treaded");
  f.set("eps", 0.5);
  f.set("T_max", 10.0);
  f.set("metric", *detail::describe_metric(se2_metric(1.0, 0.5)));
  return f;
}

Roadmap<Config> sample_roadmap(std::size_t n = 50) {
  Roadmap<Config> r(se2_metric(1.0, 0.5));
  Rng rng(5);
  for (std::size_t v = 0; v < n; ++v)
    r.add_milestone(Config(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.angle()));
  for (std::size_t v = 0; v < n; ++v)
    for (int k = 0; k < 6; ++k) {
      auto t = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(n) - 2));
      if (t >= v) ++t;  // no self-loop: the loader refuses them
      r.add_edge(v, t, k == 0 ? 0.0 : rng.uniform(0.1, 10.0));
    }
  r.stats() = RoadmapStats{.milestones = n,
                           .rejected_milestones = 7,
                           .edges = r.num_edges(),
                           .rollouts = 12345,
                           .dynamics_steps = 678901,
                           .controller_calls = 2345,
                           .seconds = 1.25};
  r.fingerprint() = narrow_fingerprint();
  r.fingerprint().set("extra", "only in the file");
  return r;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}
/// Rewrites the checksum after a deliberate edit, so that the check under test is not the
/// checksum's.
void reseal(std::string& image) {
  const std::uint64_t c = detail::checksum_of(std::string_view(image).substr(0, image.size() - 8));
  for (std::size_t i = 0; i < 8; ++i)
    image[image.size() - 8 + i] = static_cast<char>((c >> (8 * i)) & 0xFF);
}
void put_u64(std::string& image, std::size_t at, std::uint64_t v) {
  for (std::size_t i = 0; i < 8; ++i) image[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}
void put_u32(std::string& image, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) image[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}
/// The image of `r` in the layout of versions 1 and 2: edges as (u64 source, u64 target,
/// f64 duration) triples; version 1 also stored the build time after the six counters.
std::string encode_triples(const Roadmap<Config>& r, std::uint32_t version) {
  detail::ByteWriter w;
  w.header(RoadmapFormat::magic, version, 3);
  w.fingerprint(r.fingerprint());
  const RoadmapStats& st = r.stats();
  for (const std::uint64_t v : {st.milestones, st.rejected_milestones, st.edges, st.rollouts,
                                st.dynamics_steps, st.controller_calls})
    w.u64(v);
  if (version == 1) w.f64(st.seconds);
  w.u64(r.num_milestones());
  for (std::size_t v = 0; v < r.num_milestones(); ++v)
    for (int a = 0; a < 3; ++a) w.f64(r.milestone(v)[a]);
  w.u64(r.num_edges());
  for (std::size_t v = 0; v < r.num_milestones(); ++v)
    for (auto [e, end] = boost::out_edges(v, r.graph()); e != end; ++e) {
      w.u64(v);
      w.u64(boost::target(*e, r.graph()));
      w.f64(r.duration(*e));
    }
  return w.seal();
}
/// Where the milestone block starts in an image (after header, fingerprint and statistics).
std::size_t milestones_offset(const std::string& image) {
  detail::ByteReader r(image, RoadmapFormat::header_size);
  const std::uint64_t entries = r.u64();
  for (std::uint64_t i = 0; i < entries; ++i) {
    r.text("key");
    r.text("value");
  }
  return r.position() + 6 * 8;  // six counters
}

/// The message load_roadmap refuses `path` with ("" when it loads).
std::string refusal(const fs::path& path, const Fingerprint& expected = {}) {
  try {
    (void)load_roadmap<Config>(path, expected, se2_metric(1.0, 0.5));
  } catch (const RoadmapFileError& e) {
    CHECK(e.path() == path);
    CHECK(std::string(e.what()) == path.string() + ": " + e.problem());
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("Roadmap file: save then load gives the same roadmap, statistics and fingerprint") {
  TempDir dir("rogue_test_roadmap_io_");
  const auto r = sample_roadmap();
  const fs::path p = dir / "narrow.roadmap";
  save_roadmap(p, r);
  const auto back = load_roadmap<Config>(p, narrow_fingerprint(), se2_metric(1.0, 0.5));
  CHECK(same_graph(r, back));
  RoadmapStats stored = r.stats();
  stored.seconds = 0;  // the build time is not kept in the file: same roadmap, same bytes
  CHECK(back.stats() == stored);
  CHECK(back.fingerprint() == r.fingerprint());
  CHECK(back.metric().weights() == r.metric().weights());
  const Config q(1.0, 2.0, 3.0);
  CHECK(back.nearest_milestone(q)->id == r.nearest_milestone(q)->id);
  // Saving again gives the same bytes, and leaves no temporary file behind.
  save_roadmap(dir / "again.roadmap", back);
  CHECK(read_bytes(p) == read_bytes(dir / "again.roadmap"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++files;
  CHECK(files == 2);
  // An empty expected fingerprint asks for nothing (the metric is still checked).
  CHECK(refusal(p).empty());
  // Overwriting an existing file replaces it.
  save_roadmap(p, sample_roadmap(10));
  CHECK(load_roadmap<Config>(p, {}, se2_metric(1.0, 0.5)).num_milestones() == 10);
}

TEST_CASE("Roadmap file: refused with a message that names the problem") {
  TempDir dir("rogue_test_roadmap_io_");
  const fs::path good = dir / "good.roadmap";
  save_roadmap(good, sample_roadmap());
  const std::string image = read_bytes(good);
  const fs::path p = dir / "bad.roadmap";

  SUBCASE("missing file") {
    CHECK(contains(refusal(dir / "nope.roadmap"), "nope.roadmap: no such file"));
  }
  SUBCASE("empty file") {
    write_bytes(p, "");
    CHECK(contains(refusal(p), "empty file (0 bytes): not a rogue roadmap file"));
  }
  SUBCASE("wrong magic") {
    std::string s = image;
    s[0] = 'X';
    write_bytes(p, s);
    CHECK(contains(refusal(p), "bad.roadmap: not a rogue roadmap file"));
    write_bytes(p, "name: narrow\nenvironment: {}\n");
    CHECK(contains(refusal(p), "not a rogue roadmap file"));
  }
  SUBCASE("unsupported version") {
    std::string s = image;
    s[8] = 7;
    write_bytes(p, s);
    CHECK(contains(refusal(p),
                   "unsupported format version 7 (this build reads versions 1 to 3 and 5)"));
  }
  SUBCASE("dimension mismatch") {
    try {
      (void)load_roadmap<Eigen::Vector2d>(good, {});
      FAIL("expected a refusal");
    } catch (const RoadmapFileError& e) {
      CHECK(contains(e.what(), "dimension mismatch: the file has 3-D milestones, asked for 2-D"));
    }
  }
  SUBCASE("truncated") {
    write_bytes(p, image.substr(0, image.size() - 100));
    CHECK(contains(refusal(p), "truncated: file ends after " + std::to_string(image.size() - 100) +
                                   " bytes, expected " + std::to_string(image.size())));
    write_bytes(p, image.substr(0, 12));
    CHECK(contains(refusal(p), "truncated: file ends after 12 bytes, expected at least 24"));
  }
  SUBCASE("trailing data") {
    write_bytes(p, image + "x");
    CHECK(contains(refusal(p), "corrupt: file has " + std::to_string(image.size() + 1) + " bytes"));
  }
  SUBCASE("a flipped byte anywhere in the body") {
    for (const std::size_t at :
         {std::size_t{30}, image.size() / 2, image.size() - 20, image.size() - 1}) {
      CAPTURE(at);
      std::string s = image;
      s[at] = static_cast<char>(s[at] ^ 0x10);
      write_bytes(p, s);
      CHECK(contains(refusal(p), "corrupt: checksum mismatch"));
    }
  }
  SUBCASE("fingerprint mismatch names each differing key with both values") {
    Fingerprint asked = narrow_fingerprint();
    asked.set("eps", 0.3);
    asked.set("scenario", "indoor");
    asked.set("controller", "pose_reaching");
    const std::string m = refusal(good, asked);
    CHECK(contains(m, "fingerprint mismatch: "));
    CHECK(contains(m, "built for scenario=narrow, asked for scenario=indoor"));
    CHECK(contains(m, "built for eps=0.5, asked for eps=0.3"));
    CHECK(contains(m, "built without controller, asked for controller=pose_reaching"));
    CHECK_FALSE(contains(m, "T_max"));
  }
  SUBCASE("another lookup metric than the roadmap was built with") {
    try {
      (void)load_roadmap<Config>(good, {});  // default: Euclidean, no wrapped heading
      FAIL("expected a refusal");
    } catch (const RoadmapFileError& e) {
      CHECK(contains(e.what(),
                     "built for metric=weights (1, 1, 0.5) wrapped (0, 0, 1), asked for "
                     "metric=weights (1, 1, 1) wrapped (0, 0, 0)"));
    }
  }
  SUBCASE("an empty roadmap") {
    Roadmap<Config> empty(se2_metric(1.0, 0.5));
    CHECK_THROWS_AS(save_roadmap(p, empty), std::invalid_argument);
    CHECK_FALSE(fs::exists(p));
    write_bytes(p, detail::encode_roadmap(empty));
    CHECK(contains(refusal(p), "bad.roadmap: empty roadmap (0 milestones)"));
  }
  SUBCASE("NaN in a milestone") {
    std::string s = image;
    put_u64(s, milestones_offset(s) + 8 + 3 * 8 * 4 + 8,  // milestone 4, y
            std::bit_cast<std::uint64_t>(std::nan("")));
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "milestone 4 is not finite"));
  }
  SUBCASE("an edge to a missing milestone") {
    std::string s = image;
    const std::size_t edges = milestones_offset(s) + 8 + 50 * 3 * 8;  // the edge count
    put_u32(s, edges + 8 + 50 * 4 + 2 * 4, 50);                       // edge 2's target
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p),
                   "edge 2 (0 -> 50) refers to a missing milestone: the file has 50 "
                   "milestones"));
  }
  SUBCASE("a negative duration") {
    std::string s = image;
    const std::size_t edges = milestones_offset(s) + 8 + 50 * 3 * 8;
    put_u64(s, edges + 8 + 50 * 4 + 300 * 4 + 3 * 8,  // edge 3's duration
            std::bit_cast<std::uint64_t>(-1.0));
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "edge 3 (0 -> "));
    CHECK(contains(refusal(p), "has duration -1, expected finite and >= 0"));
  }
  SUBCASE("a self-loop edge") {
    std::string s = image;
    const std::size_t edges = milestones_offset(s) + 8 + 50 * 3 * 8;
    put_u32(s, edges + 8 + 50 * 4 + 2 * 4, 0);  // edge 2: 0 -> 0
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "edge 2 (0 -> 0) is a self-loop: expected two milestones"));
  }
  SUBCASE("out-degrees that do not add up to the edge count") {
    std::string s = image;
    const std::size_t edges = milestones_offset(s) + 8 + 50 * 3 * 8;
    put_u32(s, edges + 8 + 4, 5);  // milestone 1: 5 out-edges instead of 6
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "corrupt: the out-degrees add up to 299, expected 300 edges"));
    put_u32(s, edges + 8 + 4, 4000000000u);
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "corrupt: the out-degrees add up to more than the 300 edges"));
  }
  SUBCASE("a milestone far outside any world") {
    std::string s = image;
    put_u64(s, milestones_offset(s) + 8 + 3 * 8 * 4, std::bit_cast<std::uint64_t>(1e300));
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "milestone 4 (1e+300, "));
    CHECK(contains(refusal(p), "lies beyond +-1e6"));
  }
  SUBCASE("counts that contradict the size") {
    std::string s = image;
    put_u64(s, milestones_offset(s), 1u << 30);
    reseal(s);
    write_bytes(p, s);
    CHECK(contains(refusal(p), "corrupt: milestone count 1073741824 does not fit in the file"));
  }
}

TEST_CASE("Roadmap file: a large file is checksummed beside its decoding, with the same verdicts") {
  // Images of 8 MB and more are checksummed on a second thread while they are decoded: an intact
  // one loads equal, and a damaged one is refused as damaged even where the damage also breaks
  // its structure (out-degrees that no longer add up), as when the checksum came first.
  Roadmap<Config> r(se2_metric(1.0, 0.5));
  for (int i = 0; i < 1000; ++i) r.add_milestone(Config(i % 40, i / 40, 0));
  std::vector<RoadmapEdge> edges;
  for (std::size_t u = 0; u < 1000; ++u)
    for (std::size_t k = 1; k <= 720; ++k)
      edges.push_back({u, (u + k) % 1000, 0.1 * static_cast<double>(k)});
  r.add_edges(edges);
  TempDir dir("rogue_test_roadmap_io_");
  const fs::path good = dir / "large.roadmap";
  save_roadmap(good, r);
  const std::string image = read_bytes(good);
  REQUIRE(image.size() >= (std::size_t{8} << 20));
  const auto back = load_roadmap<Config>(good, {}, se2_metric(1.0, 0.5));
  CHECK(same_graph(back, r));
  const std::size_t degrees = milestones_offset(image) + 8 + 1000 * 3 * 8 + 8;
  std::string s = image;
  put_u32(s, degrees + 4 * 500, 5000);  // the out-degrees now add up to more than the edges
  const fs::path p = dir / "damaged.roadmap";
  write_bytes(p, s);
  CHECK(contains(refusal(p), "corrupt: checksum mismatch"));
  reseal(s);  // the same damage behind a right checksum: the structure's own message
  write_bytes(p, s);
  CHECK(contains(refusal(p), "corrupt: the out-degrees add up to more than"));
}

TEST_CASE("Roadmap file: a failed save leaves the old file in place") {
  TempDir dir("rogue_test_roadmap_io_");
  const fs::path p = dir / "r.roadmap";
  save_roadmap(p, sample_roadmap(10));
  const std::string before = read_bytes(p);
  CHECK_THROWS_AS(save_roadmap(dir / "no_such_dir" / "r.roadmap", sample_roadmap(5)),
                  RoadmapFileError);
  CHECK(read_bytes(p) == before);
}

TEST_CASE("Roadmap file: the same roadmap gives the same bytes, whatever its build took") {
  // Two builds of one roadmap differed in 8 bytes (the stored build time) and the checksum.
  auto a = sample_roadmap(), b = sample_roadmap();
  a.stats().seconds = 1.25;
  b.stats().seconds = 7.5;
  CHECK(detail::encode_roadmap(a) == detail::encode_roadmap(b));
}

TEST_CASE("Roadmap file: version 1 and 2 files (edges as triples) still load") {
  TempDir dir("rogue_test_roadmap_io_");
  const auto r = sample_roadmap();
  for (const std::uint32_t version : {1u, 2u}) {
    CAPTURE(version);
    const fs::path p = dir / "old.roadmap";
    write_bytes(p, encode_triples(r, version));
    const auto back = load_roadmap<Config>(p, narrow_fingerprint(), se2_metric(1.0, 0.5));
    CHECK(same_graph(r, back));
    CHECK(back.stats().rollouts == r.stats().rollouts);
    CHECK(back.stats().seconds == 0);
    // Saved again, it is a version 3 file of half the edge bytes, with the same graph.
    save_roadmap(dir / "new.roadmap", back);
    const std::string v3 = read_bytes(dir / "new.roadmap");
    CHECK(v3[8] == 3);
    CHECK(v3.size() == encode_triples(r, 2).size() - r.num_edges() * 12 + r.num_milestones() * 4);
    CHECK(same_graph(r, load_roadmap<Config>(dir / "new.roadmap", {}, se2_metric(1.0, 0.5))));
  }
}

TEST_CASE(
    "Roadmap file as rows: load_roadmap_rows reads a file in place, saves back the same bytes") {
  // The path `rogue roadmap update` takes (no graph): the rows must outlive a move, keep the
  // file's bytes alive themselves, and write the file they came from.
  TempDir dir("rogue_test_roadmap_io_");
  const auto r = sample_roadmap();
  save_roadmap(dir / "a.roadmap", r);
  const std::string bytes = read_bytes(dir / "a.roadmap");
  auto loaded =
      load_roadmap_rows<Config>(dir / "a.roadmap", narrow_fingerprint(), se2_metric(1.0, 0.5));
  const RoadmapRows<Config> rows = std::move(loaded);
  fs::remove(dir / "a.roadmap");
  REQUIRE(rows.num_milestones() == r.num_milestones());
  REQUIRE(rows.num_edges() == r.num_edges());
  CHECK(rows.fingerprint() == r.fingerprint());
  CHECK(detail::encode_rows<3>(rows) == bytes);
  save_roadmap(dir / "b.roadmap", rows);
  CHECK(read_bytes(dir / "b.roadmap") == bytes);
  CHECK(same_graph(roadmap_from_rows<WeightedMetric<3>>(rows, se2_metric(1.0, 0.5)), r));
  // Every check of load_roadmap, e.g. the metric the caller will look milestones up with.
  CHECK_THROWS_WITH_AS(load_roadmap_rows<Config>(dir / "b.roadmap", {}, se2_metric(1.0, 0.25)),
                       doctest::Contains("fingerprint mismatch: built for metric="),
                       RoadmapFileError);
  CHECK_THROWS_WITH_AS(load_roadmap_rows<Config>(dir / "missing.roadmap", {}),
                       doctest::Contains("missing.roadmap"), RoadmapFileError);
}

TEST_CASE("Roadmap file as rows: version 1 and 2 rows own their edges") {
  const auto r = sample_roadmap();
  for (const std::uint32_t version : {1u, 2u}) {
    CAPTURE(version);
    std::string image = encode_triples(r, version);
    const auto rows = decode_roadmap_rows<Config>(image, "old.roadmap", {}, std::nullopt);
    image.assign(image.size(), '\0');  // the rows must not read the image any more
    REQUIRE(rows.num_edges() == r.num_edges());
    auto want = r;
    want.stats().seconds = 0;
    CHECK(detail::encode_rows<3>(rows) == detail::encode_roadmap(want));
  }
}
