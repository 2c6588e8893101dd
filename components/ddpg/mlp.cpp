#include "components/ddpg/mlp.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/base/eigen_blocking.h"
#include "sim/base/input_error.h"

namespace hydestoc {

Activation parse_activation(const std::string& name, const std::string& what) {
  for (Activation a :
       {Activation::kIdentity, Activation::kRelu, Activation::kSigmoid, Activation::kTanh}) {
    if (name == activation_name(a))
      return a;
  }
  throw InputError(
      fmt::format("{}: expected identity, relu, sigmoid or tanh, got '{}'", what, name));
}

const char* activation_name(Activation a) {
  switch (a) {
    case Activation::kIdentity:
      return "identity";
    case Activation::kRelu:
      return "relu";
    case Activation::kSigmoid:
      return "sigmoid";
    case Activation::kTanh:
      return "tanh";
  }
  return "unknown";
}

namespace {

template <typename M>
void activate(Activation a, M& z) {
  using S = typename M::Scalar;
  switch (a) {
    case Activation::kIdentity:
      break;
    case Activation::kRelu:
      z = z.cwiseMax(S(0));
      break;
    case Activation::kSigmoid:
      z = (S(1) + (-z.array()).exp()).inverse().matrix();
      break;
    case Activation::kTanh:
      z = z.array().tanh().matrix();
      break;
  }
}

/// delta .*= f'(z), written with the activation's output y = f(z).
template <typename M>
void times_derivative(Activation a, const M& y, M& delta) {
  using S = typename M::Scalar;
  switch (a) {
    case Activation::kIdentity:
      break;
    case Activation::kRelu:
      delta = (y.array() > S(0)).select(delta.array(), S(0)).matrix();
      break;
    case Activation::kSigmoid:
      delta = (delta.array() * y.array() * (S(1) - y.array())).matrix();
      break;
    case Activation::kTanh:
      delta = (delta.array() * (S(1) - y.array().square())).matrix();
      break;
  }
}

}  // namespace

template <typename Scalar>
Mlp<Scalar>::Mlp(const std::vector<int>& sizes, const std::vector<Activation>& activations,
                 Rng& rng, double final_init) {
  pin_eigen_blocking();
  const std::size_t n = sizes.size() - 1;
  for (std::size_t l = 0; l < n; ++l) {
    Layer layer;
    const double bound = l + 1 == n ? final_init : 1.0 / std::sqrt(static_cast<double>(sizes[l]));
    layer.w.resize(sizes[l + 1], sizes[l]);
    layer.b.resize(sizes[l + 1]);
    for (Eigen::Index i = 0; i < layer.w.size(); ++i) {
      layer.w.data()[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
    }
    for (Eigen::Index i = 0; i < layer.b.size(); ++i) {
      layer.b[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
    }
    layer.activation = activations[l];
    layers_.push_back(layer);
  }
  gradients_ = layers_;  // shaped like the parameters; set by backward()
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::forward(const Matrix& x) {
  outputs_.resize(layers_.size() + 1);
  outputs_[0] = x;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Matrix& out = outputs_[l + 1];
    out.resize(layers_[l].w.rows(), x.cols());
    out.noalias() = layers_[l].w * outputs_[l];
    out.colwise() += layers_[l].b;
    activate(layers_[l].activation, out);
  }
  return outputs_.back();
}

template <typename Scalar>
void Mlp<Scalar>::backward(const Matrix& dl_dy) {
  propagate(dl_dy, /*parameter_gradients=*/true, /*input_gradient=*/false);
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::input_gradient(const Matrix& dl_dy) {
  propagate(dl_dy, /*parameter_gradients=*/false, /*input_gradient=*/true);
  return input_grad_;
}

template <typename Scalar>
void Mlp<Scalar>::propagate(const Matrix& dl_dy, bool parameter_gradients, bool input_gradient) {
  deltas_.resize(layers_.size());
  for (std::size_t i = layers_.size(); i-- > 0;) {
    Matrix& delta = deltas_[i];
    if (i + 1 == layers_.size())
      delta = dl_dy;
    times_derivative(layers_[i].activation, outputs_[i + 1], delta);
    if (parameter_gradients) {
      gradients_[i].w.noalias() = delta * outputs_[i].transpose();
      gradients_[i].b = delta.rowwise().sum();
    }
    if (i == 0 && !input_gradient)
      break;
    Matrix& below = i > 0 ? deltas_[i - 1] : input_grad_;
    below.resize(layers_[i].w.cols(), delta.cols());
    below.noalias() = layers_[i].w.transpose() * delta;
  }
}

template <typename Scalar>
void soft_update(Mlp<Scalar>& target, const Mlp<Scalar>& source, double tau) {
  const Scalar t = static_cast<Scalar>(tau);
  for (std::size_t l = 0; l < target.layers().size(); ++l) {
    auto& to = target.layers()[l];
    const auto& from = source.layers()[l];
    to.w = t * from.w + (Scalar(1) - t) * to.w;
    to.b = t * from.b + (Scalar(1) - t) * to.b;
  }
}

template class Mlp<float>;
template class Mlp<double>;
template void soft_update(Mlp<float>&, const Mlp<float>&, double);
template void soft_update(Mlp<double>&, const Mlp<double>&, double);

}  // namespace hydestoc
