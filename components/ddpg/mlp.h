#pragma once

// A multilayer perceptron on Eigen, written once for any layer stack:
//   a_0 = x,  z_l = W_l a_{l-1} + b_l,  a_l = f_l(z_l)
// with samples as columns (features x batch). backward() takes dL/da_L and
// sets dL/dW_l = delta_l a_{l-1}^T and dL/db_l = sum_cols delta_l, with
// delta_l = dL/da_l .* f_l'(z_l) and dL/da_{l-1} = W_l^T delta_l;
// input_gradient() only propagates, to dL/dx (what the DDPG actor update
// needs of the critic): each computes only what its caller uses.
// Buffers are sized once per batch size, so repeated passes at one batch
// size allocate nothing.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "sim/base/rng.h"

namespace hydestoc {

enum class Activation { kIdentity, kRelu, kSigmoid, kTanh };

/// "identity", "relu", "sigmoid", "tanh"; an unknown name is refused.
Activation parse_activation(const std::string& name, const std::string& what);
const char* activation_name(Activation a);

/// Copyable (a copy is an independent network, e.g. a target network).
template <typename Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  struct Layer {
    Matrix w;
    Vector b;
    Activation activation = Activation::kIdentity;
  };

  Mlp() = default;
  /// `sizes` = input, hidden..., output; one activation per layer. Weights
  /// uniform in +-1/sqrt(fan-in), the last layer in +-final_init (Lillicrap
  /// et al.), biases likewise; drawn from `rng`.
  Mlp(const std::vector<int>& sizes, const std::vector<Activation>& activations, Rng& rng,
      double final_init);

  /// Forward pass of a batch; keeps what backward() needs.
  const Matrix& forward(const Matrix& x);
  /// Sets the parameter gradients of the last forward() for dL/dy
  /// (replacing the last ones: nothing accumulates, so nothing is zeroed).
  void backward(const Matrix& dl_dy);
  /// dL/dx of the last forward() for dL/dy; the parameter gradients are
  /// left as they are.
  const Matrix& input_gradient(const Matrix& dl_dy);

  std::vector<Layer>& layers() { return layers_; }
  const std::vector<Layer>& layers() const { return layers_; }
  std::vector<Layer>& gradients() { return gradients_; }
  int input_size() const { return static_cast<int>(layers_.front().w.cols()); }
  int output_size() const { return static_cast<int>(layers_.back().w.rows()); }

 private:
  /// The backward pass from dL/dy, computing only what is asked for.
  void propagate(const Matrix& dl_dy, bool parameter_gradients, bool input_gradient);

  std::vector<Layer> layers_;
  std::vector<Layer> gradients_;
  std::vector<Matrix> outputs_;  ///< a_0 .. a_L of the last forward()
  std::vector<Matrix> deltas_;   ///< per layer, of the last backward pass
  Matrix input_grad_;
};

/// target <- tau * source + (1 - tau) * target, parameter by parameter.
template <typename Scalar>
void soft_update(Mlp<Scalar>& target, const Mlp<Scalar>& source, double tau);

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace hydestoc
