#pragma once
/// \file
/// A small multi-layer perceptron in Eigen: the network behind learned controllers.
///
/// Layers are dense, y = W x + b, with one activation for every hidden layer and none on the
/// output. All parameters live in one flat vector (per layer: W column-major, then b), so an
/// optimiser, a target network's soft update or a weights file treats them as one array, and a
/// copy of an Mlp is a deep copy with no pointers to fix.
///
/// Two ways to evaluate:
/// - `evaluate(x, y)`: one input, no heap allocation (the activations live on the stack, hence
///   max_width), const and thread-safe: what a controller calls in a rollout;
/// - `forward(X, cache)` / `backward(cache, dY, grad, dX)`: a batch, one column per sample, with
///   the gradients of the parameters and of the input: what training calls.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rogue/base/random.hpp"

namespace rogue {

enum class Activation { relu, tanh };

inline std::string_view to_string(Activation a) {
  return a == Activation::relu ? "relu" : "tanh";
}

template <class Scalar = float>
class Mlp {
 public:
  /// The widest layer evaluate() supports without allocating.
  static constexpr int max_width = 1024;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using StackVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, max_width, 1>;
  using WeightMap = Eigen::Map<const Matrix>;
  using BiasMap = Eigen::Map<const Vector>;

  /// The activations of every layer for one batch, kept by forward() for backward().
  struct Cache {
    std::vector<Matrix> activations;  ///< [0] = input, [l + 1] = output of layer l
  };

  Mlp() = default;

  /// `sizes` = {inputs, hidden..., outputs}; parameters zero (see initialise).
  Mlp(std::vector<int> sizes, Activation hidden) : sizes_(std::move(sizes)), hidden_(hidden) {
    if (sizes_.size() < 2)
      throw std::invalid_argument("Mlp: needs at least an input and an output size");
    Eigen::Index n = 0;
    for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
      if (sizes_[l] < 1 || sizes_[l + 1] < 1)
        throw std::invalid_argument("Mlp: layer sizes must be >= 1");
      n += static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);
    }
    for (int s : sizes_)
      if (s > max_width)
        throw std::invalid_argument("Mlp: layer of " + std::to_string(s) +
                                    " units exceeds max_width " + std::to_string(max_width));
    params_ = Vector::Zero(n);
  }

  /// PyTorch's default initialisation for dense layers: W and b uniform in +-1/sqrt(fan_in).
  void initialise(Rng& rng) {
    for (int l = 0; l < num_layers(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
      Scalar* p = params_.data() + offset(l);
      const Eigen::Index count = static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);
      for (Eigen::Index i = 0; i < count; ++i)
        p[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
    }
  }

  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  const std::vector<int>& sizes() const { return sizes_; }
  Activation hidden_activation() const { return hidden_; }
  Eigen::Index num_parameters() const { return params_.size(); }
  const Vector& parameters() const { return params_; }
  Vector& parameters() { return params_; }

  WeightMap weight(int l) const {
    return WeightMap(params_.data() + offset(l), sizes_[l + 1], sizes_[l]);
  }
  BiasMap bias(int l) const {
    return BiasMap(
        params_.data() + offset(l) + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l],
        sizes_[l + 1]);
  }

  /// y = f(x) for one input; no heap allocation.
  template <class In, class Out>
  void evaluate(const Eigen::MatrixBase<In>& x, Eigen::MatrixBase<Out>& y) const {
    StackVector a = x.template cast<Scalar>();
    StackVector z;
    for (int l = 0; l < num_layers(); ++l) {
      z.noalias() = weight(l) * a;
      z += bias(l);
      if (l + 1 < num_layers()) activate(z);
      a.swap(z);
    }
    y = a.template cast<typename Out::Scalar>();
  }

  /// Y = f(X) for a batch (one column per sample), keeping what backward() needs.
  const Matrix& forward(const Matrix& x, Cache& cache) const {
    cache.activations.resize(static_cast<std::size_t>(num_layers()) + 1);
    cache.activations[0] = x;
    for (int l = 0; l < num_layers(); ++l) {
      Matrix& out = cache.activations[static_cast<std::size_t>(l) + 1];
      out.noalias() = weight(l) * cache.activations[static_cast<std::size_t>(l)];
      out.colwise() += bias(l);
      if (l + 1 < num_layers()) activate(out);
    }
    return cache.activations.back();
  }

  /// Given dL/dY for the batch of the last forward(), adds dL/dparameters to `grad` (when not
  /// null; same layout as parameters()) and writes dL/dX to `dx` (when not null).
  void backward(const Cache& cache, const Matrix& dy, Vector* grad, Matrix* dx) const {
    Matrix delta = dy;
    for (int l = num_layers() - 1; l >= 0; --l) {
      const Matrix& in = cache.activations[static_cast<std::size_t>(l)];
      if (grad) {
        Eigen::Map<Matrix> gw(grad->data() + offset(l), sizes_[l + 1], sizes_[l]);
        Eigen::Map<Vector> gb(
            grad->data() + offset(l) + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l],
            sizes_[l + 1]);
        gw.noalias() += delta * in.transpose();
        gb += delta.rowwise().sum();
      }
      if (l == 0 && !dx) break;
      Matrix prev = weight(l).transpose() * delta;
      if (l > 0) {
        if (hidden_ == Activation::relu)
          prev.array() *= (in.array() > Scalar(0)).template cast<Scalar>();
        else
          prev.array() *= Scalar(1) - in.array().square();
        delta.swap(prev);
      } else {
        *dx = std::move(prev);
      }
    }
  }

 private:
  Eigen::Index offset(int l) const {
    Eigen::Index o = 0;
    for (int k = 0; k < l; ++k) o += static_cast<Eigen::Index>(sizes_[k + 1]) * (sizes_[k] + 1);
    return o;
  }
  template <class M>
  void activate(M& z) const {
    if (hidden_ == Activation::relu)
      z = z.cwiseMax(Scalar(0));
    else
      z = z.array().tanh().matrix();
  }

  std::vector<int> sizes_;
  Activation hidden_ = Activation::relu;
  Vector params_;
};

/// Adam (Kingma & Ba) over one flat parameter vector.
template <class Scalar = float>
class Adam {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  struct Params {
    double learning_rate = 3e-4;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
  };

  Adam() = default;
  Adam(Eigen::Index n, Params p) : p_(p), m_(Vector::Zero(n)), v_(Vector::Zero(n)) {}

  /// One descent step on `x` along the gradient `g` (of the loss to minimise).
  void step(Vector& x, const Vector& g) {
    ++t_;
    const Scalar b1 = static_cast<Scalar>(p_.beta1), b2 = static_cast<Scalar>(p_.beta2);
    m_ = b1 * m_ + (Scalar(1) - b1) * g;
    v_ = b2 * v_ + (Scalar(1) - b2) * g.cwiseAbs2();
    const double c1 = 1.0 - std::pow(p_.beta1, static_cast<double>(t_));
    const double c2 = 1.0 - std::pow(p_.beta2, static_cast<double>(t_));
    const Scalar lr = static_cast<Scalar>(p_.learning_rate * std::sqrt(c2) / c1);
    x.array() -= lr * m_.array() / (v_.array().sqrt() + static_cast<Scalar>(p_.epsilon));
  }

  std::uint64_t steps() const { return t_; }
  const Vector& first_moment() const { return m_; }
  const Vector& second_moment() const { return v_; }
  /// Restores a saved state (checkpoints).
  void restore(std::uint64_t t, Vector m, Vector v) {
    t_ = t;
    m_ = std::move(m);
    v_ = std::move(v);
  }

 private:
  Params p_;
  Vector m_, v_;
  std::uint64_t t_ = 0;
};

}  // namespace rogue
