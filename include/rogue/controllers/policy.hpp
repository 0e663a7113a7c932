#pragma once
/// \file
/// A learned goal-reaching policy: the network, the observation normalisation and the action
/// scaling it was trained with, and what it was trained for; its weights file; and
/// PolicyController, which makes it a Controller.
///
/// The network is the actor of SAC (learning/sac.hpp): for m controls it outputs 2m numbers, the
/// mean and the log standard deviation of a Gaussian squashed by tanh. Deployed, the policy is
/// deterministic: action = tanh(mean), in [-1, 1]^m, scaled affinely onto the box
/// [action_low, action_high] in the system's control units and then, when the system has a
/// `clamp_control`, projected onto its admissible set (the treaded vehicle's wheel limits make a
/// diamond, not a box).
///
/// Weights file, version 1 (integers unsigned little-endian, reals IEEE-754 bit patterns, so a
/// saved policy loads bit for bit):
///
///     offset  size  field
///     0       8     magic "ROGUEMLP"
///     8       4     format version (1)
///     12      4     reserved (0)
///     16      8     file size in bytes, checksum included
///     24            fingerprint: u64 entry count, then per entry u64 key length, key bytes,
///                   u64 value length, value bytes (system, its parameters, observation, ...)
///                   u32 hidden activation (0 relu, 1 tanh); u64 layer-size count L, L x u64
///                   observation offset and scale: 2 x inputs f64
///                   action low and high: 2 x (outputs / 2) f64
///                   parameters: u64 count, then count x f32 (as u32 bit patterns)
///     size-8  8     checksum: 64-bit FNV-1a of every byte before it
///
/// load_policy refuses, with PolicyFileError "<path>: <problem>": a missing or unreadable file,
/// a wrong magic or version, a truncated or corrupt file (size, checksum), shapes that contradict
/// each other or the caller's (observation or action size), non-finite numbers, and a fingerprint
/// that differs from what the caller expects ("trained for system=car, asked for system=treaded").

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/fingerprint.hpp"
#include "rogue/concepts/goal_observation.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/controllers/mlp.hpp"

namespace rogue {

/// A weights file that cannot be written or is refused on loading. what() reads "<path>:
/// <problem>".
class PolicyFileError : public FileError {
 public:
  using FileError::FileError;
};

/// A squashed-Gaussian policy network with the scaling of its inputs and outputs.
struct Policy {
  using Vector = Eigen::VectorXd;
  /// An action on the stack (the network outputs at most max_width numbers, half of them means),
  /// so a query allocates nothing.
  using ActionVector =
      Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, Mlp<float>::max_width / 2, 1>;
  Mlp<float> net;     ///< inputs = observation size, outputs = 2 x action size
  Vector obs_offset;  ///< network input = (observation - obs_offset) .* obs_scale
  Vector obs_scale;
  Vector action_low;          ///< tanh output -1 maps here ...
  Vector action_high;         ///< ... and +1 here
  Fingerprint fingerprint{};  ///< what it was trained for

  int observation_size() const { return net.input_size(); }
  int action_size() const { return net.output_size() / 2; }

  /// Throws std::invalid_argument when the pieces do not fit together.
  void check() const {
    if (net.num_layers() < 1) throw std::invalid_argument("policy: no network");
    if (net.output_size() % 2 != 0)
      throw std::invalid_argument(
          "policy: the network must output 2 x (action size) numbers, has " +
          std::to_string(net.output_size()));
    if (obs_offset.size() != observation_size() || obs_scale.size() != observation_size())
      throw std::invalid_argument(
          "policy: observation scaling has " + std::to_string(obs_offset.size()) + "/" +
          std::to_string(obs_scale.size()) + " entries, the network takes " +
          std::to_string(observation_size()));
    if (action_low.size() != action_size() || action_high.size() != action_size())
      throw std::invalid_argument("policy: action scaling has " +
                                  std::to_string(action_low.size()) + "/" +
                                  std::to_string(action_high.size()) +
                                  " entries, the network gives " + std::to_string(action_size()));
    if (!obs_offset.allFinite() || !obs_scale.allFinite() || !action_low.allFinite() ||
        !action_high.allFinite() || !net.parameters().allFinite())
      throw std::invalid_argument("policy: non-finite scaling or weights");
    if ((action_high.array() < action_low.array()).any())
      throw std::invalid_argument("policy: action_high below action_low");
  }

  /// The normalised network input for a raw observation.
  template <class Obs>
  Eigen::Matrix<float, Eigen::Dynamic, 1, Eigen::ColMajor, Mlp<float>::max_width, 1> normalise(
      const Eigen::MatrixBase<Obs>& obs) const {
    return ((obs.template cast<double>() - obs_offset).cwiseProduct(obs_scale))
        .template cast<float>();
  }

  /// Maps squashed actions in [-1, 1] to the box [action_low, action_high].
  template <class A>
  ActionVector scale_action(const Eigen::MatrixBase<A>& a) const {
    return action_low + 0.5 * (a.template cast<double>().array() + 1.0)
                                  .matrix()
                                  .cwiseProduct(action_high - action_low);
  }

  /// The deterministic action for a raw observation, in control units (before any clamp).
  template <class Obs>
  ActionVector act(const Eigen::MatrixBase<Obs>& obs) const {
    const auto in = normalise(obs);
    Eigen::Matrix<float, Eigen::Dynamic, 1, Eigen::ColMajor, Mlp<float>::max_width, 1> out(
        net.output_size());
    net.evaluate(in, out);
    return scale_action(out.head(action_size()).array().tanh().matrix());
  }
};

namespace detail {
/// The system's projection onto its admissible controls when it has one (optional capability),
/// the control itself otherwise.
template <class S>
typename S::Control project_control(const S& s, const typename S::Control& u) {
  if constexpr (requires {
                  { s.clamp_control(u) } -> std::convertible_to<typename S::Control>;
                })
    return s.clamp_control(u);
  else
    return u;
}
}  // namespace detail

/// The FNV-1a hash ("0x...") of everything that determines a policy's actions and what it is for.
inline std::string policy_hash(const Policy& p) {
  Fnv1a h;
  h.add_string(p.fingerprint.describe());
  h.add_u64(p.net.hidden_activation() == Activation::relu ? 0 : 1);
  for (int s : p.net.sizes()) h.add_u64(static_cast<std::uint64_t>(s));
  h.add_vector(p.obs_offset)
      .add_vector(p.obs_scale)
      .add_vector(p.action_low)
      .add_vector(p.action_high);
  for (Eigen::Index i = 0; i < p.net.parameters().size(); ++i)
    h.add_u64(std::bit_cast<std::uint32_t>(p.net.parameters()[i]));
  return h.hex();
}

/// A policy's scaled action as the system's control, projected into the system's bounds.
template <System S, class A>
typename S::Control policy_control(const S& system, const Eigen::MatrixBase<A>& scaled_action) {
  typename S::Control u;
  if constexpr (S::Control::SizeAtCompileTime == Eigen::Dynamic) u.resize(scaled_action.size());
  for (Eigen::Index i = 0; i < scaled_action.size(); ++i) u[i] = scaled_action[i];
  return detail::project_control(system, u);
}

/// A Policy as a Controller: control(x, q) = project(scale(tanh(mean(normalise(observe(x, q)))))).
/// Holds its own copy of everything; const, no heap allocation per query; copies are independent.
template <System S, GoalObservation<S> O>
class PolicyController {
 public:
  PolicyController(S system, O observation, Policy policy)
      : system_(std::move(system)),
        observation_(std::move(observation)),
        policy_(std::move(policy)) {
    policy_.check();
    if (policy_.observation_size() != O::size)
      throw std::invalid_argument("PolicyController: the policy takes " +
                                  std::to_string(policy_.observation_size()) + " observations, " +
                                  std::string(observation_.name()) + " gives " +
                                  std::to_string(O::size));
    const int m = static_cast<int>(S::Control::SizeAtCompileTime);
    if (m != Eigen::Dynamic && policy_.action_size() != m)
      throw std::invalid_argument("PolicyController: the policy gives " +
                                  std::to_string(policy_.action_size()) + " controls, " +
                                  std::string(system_.name()) + " takes " + std::to_string(m));
  }

  typename S::Control control(const typename S::State& x, const typename S::Config& q) const {
    return policy_control(system_, policy_.act(observation_.observe(x, q)));
  }

  const Policy& policy() const { return policy_; }
  const O& observation() const { return observation_; }
  /// "policy(<hash>)": the FNV-1a hash of the fingerprint, the scaling and every weight, so a
  /// roadmap built with one policy is never reused with another.
  std::string describe() const { return "policy(" + policy_hash(policy_) + ")"; }

 private:
  S system_;
  O observation_;
  Policy policy_;
};

/// The policy file format's identification and layout constants.
struct PolicyFormat {
  static constexpr std::string_view magic{"ROGUEMLP", 8};
  static constexpr std::uint32_t version = 1;
  static constexpr std::size_t header_size = 24;
};

namespace detail {

inline std::string encode_policy(const Policy& p) {
  ByteWriter w;
  w.header(PolicyFormat::magic, PolicyFormat::version, 0);
  w.fingerprint(p.fingerprint);
  w.u32(p.net.hidden_activation() == Activation::relu ? 0u : 1u);
  w.u64(p.net.sizes().size());
  for (int s : p.net.sizes()) w.u64(static_cast<std::uint64_t>(s));
  for (const Eigen::VectorXd* v : {&p.obs_offset, &p.obs_scale, &p.action_low, &p.action_high})
    for (Eigen::Index i = 0; i < v->size(); ++i) w.f64((*v)[i]);
  const auto& params = p.net.parameters();
  w.u64(static_cast<std::uint64_t>(params.size()));
  for (Eigen::Index i = 0; i < params.size(); ++i) w.u32(std::bit_cast<std::uint32_t>(params[i]));
  return w.seal();
}

}  // namespace detail

/// Writes the policy atomically. Throws std::invalid_argument for an inconsistent policy and
/// PolicyFileError when the file cannot be written (the target is then left as it was).
inline void save_policy(const std::filesystem::path& path, const Policy& policy) {
  policy.check();
  try {
    detail::write_file_atomically(path, detail::encode_policy(policy));
  } catch (const std::runtime_error& e) {
    throw PolicyFileError(path, e.what());
  }
}

/// What a caller asks of a weights file: every key of `fingerprint` must match, and the sizes
/// when > 0.
struct PolicyExpectation {
  Fingerprint fingerprint{};
  int observation_size = 0;
  int action_size = 0;
};

/// Decodes a file image with every check of load_policy; `path` only names it in messages.
inline Policy decode_policy(std::string_view data, const std::filesystem::path& path,
                            const PolicyExpectation& expected) {
  auto fail = [&](const std::string& problem) { return PolicyFileError(path, problem); };
  const std::size_t size = data.size();
  if (size == 0) throw fail("empty file (0 bytes): not a rogue weights file");
  if (size < PolicyFormat::magic.size() ||
      data.substr(0, PolicyFormat::magic.size()) != PolicyFormat::magic)
    throw fail("not a rogue weights file (no \"ROGUEMLP\" magic at the start)");
  if (size < PolicyFormat::header_size)
    throw fail("truncated: file ends after " + std::to_string(size) + " bytes, expected at least " +
               std::to_string(PolicyFormat::header_size) + " (the header)");
  detail::ByteReader header(data, PolicyFormat::magic.size());
  const std::uint32_t version = header.u32();
  if (version != PolicyFormat::version)
    throw fail("unsupported format version " + std::to_string(version) +
               " (this build reads version " + std::to_string(PolicyFormat::version) + ")");
  std::string_view body;
  try {
    body = detail::verified_body(data, PolicyFormat::header_size);
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }
  Policy p;
  try {
    detail::ByteReader r(body, PolicyFormat::header_size);
    p.fingerprint = r.fingerprint();
    const std::uint32_t act = r.u32();
    if (act > 1)
      throw std::runtime_error("corrupt: unknown activation code " + std::to_string(act));
    const std::uint64_t layers = r.u64();
    r.need_items(layers, 8, "layer size");
    if (layers < 2)
      throw std::runtime_error("corrupt: " + std::to_string(layers) + " layer sizes, need >= 2");
    std::vector<int> sizes;
    for (std::uint64_t i = 0; i < layers; ++i) {
      const std::uint64_t s = r.u64();
      if (s < 1 || s > static_cast<std::uint64_t>(Mlp<float>::max_width))
        throw std::runtime_error("layer " + std::to_string(i) + " has " + std::to_string(s) +
                                 " units, expected 1 to " + std::to_string(Mlp<float>::max_width));
      sizes.push_back(static_cast<int>(s));
    }
    if (sizes.back() % 2 != 0)
      throw std::runtime_error("the network outputs " + std::to_string(sizes.back()) +
                               " numbers, expected an even count (mean and log-std per control)");
    // What the sizes declare must fit in the bytes present before anything is allocated: 2000
    // declared layers of 1024 units asked for 8 GB from a 33 KB file.
    std::uint64_t declared = 0;
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
      declared +=
          static_cast<std::uint64_t>(sizes[l + 1]) * (static_cast<std::uint64_t>(sizes[l]) + 1);
    r.need_items(declared, 4, "parameter");
    p.net = Mlp<float>(sizes, act == 0 ? Activation::relu : Activation::tanh);
    const int in = sizes.front(), m = sizes.back() / 2;
    if (expected.observation_size > 0 && in != expected.observation_size)
      throw std::runtime_error("shape mismatch: the network takes " + std::to_string(in) +
                               " observations, asked for " +
                               std::to_string(expected.observation_size));
    if (expected.action_size > 0 && m != expected.action_size)
      throw std::runtime_error("shape mismatch: the network gives " + std::to_string(m) +
                               " controls, asked for " + std::to_string(expected.action_size));
    auto read_vec = [&](Eigen::VectorXd& v, int n) {
      r.need_items(static_cast<std::uint64_t>(n), 8, "scaling entry");
      v.resize(n);
      for (int i = 0; i < n; ++i) v[i] = r.f64();
    };
    read_vec(p.obs_offset, in);
    read_vec(p.obs_scale, in);
    read_vec(p.action_low, m);
    read_vec(p.action_high, m);
    const std::uint64_t n = r.u64();
    if (n != static_cast<std::uint64_t>(p.net.num_parameters()))
      throw std::runtime_error("shape mismatch: " + std::to_string(n) +
                               " parameters stored, layer sizes need " +
                               std::to_string(p.net.num_parameters()));
    r.need_items(n, 4, "parameter");
    auto& params = p.net.parameters();
    for (std::uint64_t i = 0; i < n; ++i)
      params[static_cast<Eigen::Index>(i)] = std::bit_cast<float>(r.u32());
    if (r.position() != body.size())
      throw std::runtime_error("corrupt: " + std::to_string(body.size() - r.position()) +
                               " unread bytes before the checksum");
    p.check();
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  std::vector<std::string> diff = fingerprint_mismatches(p.fingerprint, expected.fingerprint);
  if (!diff.empty()) {
    std::string s = "fingerprint mismatch: ";
    for (std::size_t i = 0; i < diff.size(); ++i) {
      std::string d = diff[i];
      if (d.rfind("built ", 0) == 0) d = "trained " + d.substr(6);  // "trained for system=car, ..."
      s += (i ? "; " : "") + d;
    }
    throw fail(s);
  }
  return p;
}

/// Loads a weights file; see the file comment for what is refused.
inline Policy load_policy(const std::filesystem::path& path,
                          const PolicyExpectation& expected = {}) {
  std::string data;
  try {
    data = detail::read_whole_file(path, "weights");
  } catch (const std::runtime_error& e) {
    throw PolicyFileError(path, e.what());
  }
  return decode_policy(data, path, expected);
}

}  // namespace rogue
