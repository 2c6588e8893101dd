#include "components/wind/wind.h"

#include <cmath>
#include <numbers>

namespace hydestoc {

Wind::Force2 Wind::draw_greedy(const WindComponentSpec& part) {
  if (part.direction == WindComponentSpec::Direction::kRandom) {
    const double angle = 2.0 * std::numbers::pi * rng_.uniform();
    const double magnitude =
        part.force_n * rng_.uniform(part.magnitude_scale[0], part.magnitude_scale[1]);
    return {magnitude * std::cos(angle), magnitude * std::sin(angle)};
  }
  const double sign = rng_.bernoulli(0.5) ? 1.0 : -1.0;
  return {sign * part.force_n * rng_.uniform(part.magnitude_scale[0], part.magnitude_scale[1]),
          0.0};
}

void Wind::reset(const WindSpec& spec, std::uint64_t stream) {
  spec_ = spec;
  rng_ = Rng(stream);
  greedy_.assign(spec_.components.size(), Force2{});
  for (std::size_t i = 0; i < spec_.components.size(); ++i) {
    if (spec_.components[i].model == WindComponentSpec::Model::kEpsilonGreedy)
      greedy_[i] = draw_greedy(spec_.components[i]);
  }
}

WindForce Wind::force(const VehicleState& state) {
  const bool airborne = !state.foot_contact[0] && !state.foot_contact[1];
  WindForce total;
  for (std::size_t i = 0; i < spec_.components.size(); ++i) {
    const WindComponentSpec& part = spec_.components[i];
    const bool blows = airborne || part.on_ground;
    switch (part.model) {
      case WindComponentSpec::Model::kConstant:
        if (blows) {
          total.fx_n += part.fx_n;
          total.fy_n += part.fy_n;
        }
        break;
      case WindComponentSpec::Model::kEpsilonGreedy:
        if (state.step > 0 && rng_.bernoulli(part.epsilon))
          greedy_[i] = draw_greedy(part);
        if (blows) {
          total.fx_n += greedy_[i].fx_n;
          total.fy_n += greedy_[i].fy_n;
        }
        break;
      case WindComponentSpec::Model::kGusts:
        if (!airborne)
          break;
        if (rng_.bernoulli(part.probability))
          total.fx_n += rng_.uniform(-part.horizontal_n, part.horizontal_n);
        if (rng_.bernoulli(part.probability))
          total.fy_n -= rng_.uniform(0.0, part.downward_n);
        break;
    }
  }
  return total;
}

}  // namespace hydestoc
