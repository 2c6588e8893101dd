#include "components/ddpg/adam.h"

#include <cmath>

namespace hydestoc {

template <typename Scalar>
Adam<Scalar>::Adam(const Mlp<Scalar>& network, const AdamSettings& settings)
    : s_(settings), m_(network.layers()), v_(network.layers()) {
  for (auto* moments : {&m_, &v_}) {
    for (auto& layer : *moments) {
      layer.w.setZero();
      layer.b.setZero();
    }
  }
}

template <typename Scalar>
void Adam<Scalar>::step(Mlp<Scalar>& network) {
  ++t_;
  const Scalar b1 = static_cast<Scalar>(s_.beta1), b2 = static_cast<Scalar>(s_.beta2);
  const Scalar c1 = static_cast<Scalar>(1.0 - std::pow(s_.beta1, static_cast<double>(t_)));
  const Scalar c2 = static_cast<Scalar>(1.0 - std::pow(s_.beta2, static_cast<double>(t_)));
  const Scalar lr = static_cast<Scalar>(s_.learning_rate);
  const Scalar eps = static_cast<Scalar>(s_.epsilon);
  auto update = [&](auto& p, auto& g, auto& m, auto& v) {
    m.array() = b1 * m.array() + (Scalar(1) - b1) * g.array();
    v.array() = b2 * v.array() + (Scalar(1) - b2) * g.array().square();
    p.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  };
  auto& layers = network.layers();
  auto& grads = network.gradients();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    update(layers[l].w, grads[l].w, m_[l].w, v_[l].w);
    update(layers[l].b, grads[l].b, m_[l].b, v_[l].b);
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace hydestoc
