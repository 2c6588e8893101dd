#include "components/ddpg/policy.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/normalised_state.h"

namespace hydestoc {
namespace {

using Json = nlohmann::ordered_json;

template <typename M>
Json values(const M& m) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < m.size(); ++i)
    out.push_back(m.data()[i]);
  return out;
}

Json body_of(const Policy& p) {
  Json layers = Json::array();
  for (const auto& layer : p.actor.layers()) {
    layers.push_back({{"inputs", layer.w.cols()},
                      {"outputs", layer.w.rows()},
                      {"activation", activation_name(layer.activation)},
                      {"weights_column_major", values(layer.w)},
                      {"biases", values(layer.b)}});
  }
  return Json{{"format", "hydestoc-policy"},
              {"version", Policy::kVersion},
              {"state", "dx, dy, vx, vy, theta, omega (normalised), leg_left, leg_right"},
              {"action", "fe, fs, psi_rad = tanh output * action_scale"},
              {"state_mean", p.state_mean},
              {"state_std", p.state_std},
              {"state_clip", p.state_clip},
              {"action_repeat", p.action_repeat},
              {"first_hold", p.first_hold},
              {"below_minimum", below_minimum_name(p.engine_pulses)},
              {"action_scale", p.action_scale},
              {"rsf", p.rsf},
              {"seed", p.seed},
              {"trained_by", p.trained_by},
              {"config_digest", fmt::format("{:016x}", p.config_digest)},
              {"build", p.build},
              {"actor", layers}};
}

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& why) {
  throw InputError(fmt::format("{}: not a usable policy: {}", file.string(), why));
}

template <std::size_t N>
std::array<float, N> float_array(const Json& j, const char* key,
                                 const std::filesystem::path& file) {
  const Json& a = j.at(key);
  if (!a.is_array() || a.size() != N)
    refuse(file, fmt::format("{} must hold {} numbers", key, N));
  std::array<float, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    out[i] = a.at(i).get<float>();
  return out;
}

}  // namespace

Policy::Features Policy::features(const Measurement& m) {
  const NormalisedState s = normalise(m);
  Features f;
  f << float(s.dx), float(s.dy), float(s.vx), float(s.vy), float(s.theta), float(s.omega),
      m.foot_contact[0] ? 1.0f : 0.0f, m.foot_contact[1] ? 1.0f : 0.0f;
  return f;
}

Policy::Features Policy::standardised(const Eigen::Ref<const Eigen::VectorXf>& f) const {
  Features z;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    z[i] = (f[i] - state_mean[i]) / state_std[i];
  if (state_clip > 0.0f)
    z = z.cwiseMax(-state_clip).cwiseMin(state_clip);
  return z;
}

Eigen::Ref<const Eigen::VectorXf> Policy::act(const Eigen::Ref<const Eigen::VectorXf>& f) {
  act_input = standardised(f);
  return actor.forward(act_input).col(0);
}

ActuatorCommand Policy::command(const Measurement& m) {
  const Eigen::Ref<const Eigen::VectorXf> a = act(features(m));
  return ActuatorCommand{a[0] * action_scale[0], a[1] * action_scale[1], a[2] * action_scale[2]};
}

std::string_view below_minimum_name(bool engine_pulses) {
  return engine_pulses ? "pulses" : "off";
}

bool parse_below_minimum(const std::string& name, const std::string& what) {
  if (name != "off" && name != "pulses")
    throw InputError(fmt::format("{}: expected off or pulses, got '{}'", what, name));
  return name == "pulses";
}

void check_action_repeat(std::int64_t repeat, const std::string& what) {
  if (repeat < 1 || repeat > Policy::kMaxActionRepeat) {
    throw InputError(
        fmt::format("{}: expected 1 to {}, got {}", what, Policy::kMaxActionRepeat, repeat));
  }
}

void check_first_hold(std::int64_t first_hold, int repeat, const std::string& what) {
  if (first_hold < 0 || first_hold > repeat) {
    throw InputError(
        fmt::format("{}: expected 0 (the action repeat) to {}, got {}", what, repeat, first_hold));
  }
}

void save_policy(const Policy& policy, const std::filesystem::path& file) {
  Json j = body_of(policy);
  const std::string body = j.dump();
  j["checksum_fnv1a64"] = fmt::format("{:016x}", fnv1a64(body));
  write_file_atomically(file, j.dump(1) + "\n");
}

Policy load_policy(const std::filesystem::path& file) {
  return parse_policy(read_file(file), file);
}

Policy parse_policy(const std::string& text, const std::filesystem::path& file) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    refuse(file, fmt::format("truncated or malformed ({})", e.what()));
  }
  try {
    if (j.value("format", "") != "hydestoc-policy")
      refuse(file, "not a hydestoc policy file");
    const int version = j.at("version").get<int>();
    if (version < 1 || version > Policy::kVersion) {
      refuse(file, fmt::format("version {} (this build reads 1 to {})", version, Policy::kVersion));
    }
    const std::string stored = j.at("checksum_fnv1a64").get<std::string>();
    j.erase("checksum_fnv1a64");
    if (stored != fmt::format("{:016x}", fnv1a64(j.dump()))) {
      refuse(file, "checksum mismatch: the file was changed or corrupted");
    }
    Policy p;
    p.state_mean = float_array<kPolicyStateSize>(j, "state_mean", file);
    p.state_std = float_array<kPolicyStateSize>(j, "state_std", file);
    p.action_scale = float_array<kPolicyActionSize>(j, "action_scale", file);
    if (version >= 2) {
      p.state_clip = j.at("state_clip").get<float>();
      if (!(p.state_clip >= 0.0f))
        refuse(file, "state_clip must be 0 (none) or positive");
      const std::string digest = j.at("config_digest").get<std::string>();
      const auto [end, error] =
          std::from_chars(digest.data(), digest.data() + digest.size(), p.config_digest, 16);
      if (error != std::errc() || end != digest.data() + digest.size() || digest.size() != 16)
        refuse(file, "config_digest must be 16 hexadecimal digits");
      p.build = j.at("build").get<std::string>();
    }
    if (version >= 3) {
      const Json& repeat = j.at("action_repeat");
      if (!repeat.is_number_integer())
        refuse(file, fmt::format("action_repeat must be a whole number, got {}", repeat.dump()));
      check_action_repeat(repeat.get<std::int64_t>(),
                          file.string() + ": not a usable policy: action_repeat");
      p.action_repeat = repeat.get<int>();
    }
    if (version >= 4) {
      const Json& below = j.at("below_minimum");
      if (!below.is_string())
        refuse(file, fmt::format("below_minimum must be off or pulses, got {}", below.dump()));
      p.engine_pulses = parse_below_minimum(below.get<std::string>(),
                                            file.string() + ": not a usable policy: below_minimum");
    }
    if (version >= 5) {
      const Json& first = j.at("first_hold");
      if (!first.is_number_integer())
        refuse(file, fmt::format("first_hold must be a whole number, got {}", first.dump()));
      check_first_hold(first.get<std::int64_t>(), p.action_repeat,
                       file.string() + ": not a usable policy: first_hold");
      p.first_hold = first.get<int>();
    }
    for (float s : p.state_std) {
      if (!(s > 0.0f))
        refuse(file, "state_std must be positive");
    }
    p.rsf = j.at("rsf").get<std::string>();
    p.seed = j.at("seed").get<std::uint64_t>();
    p.trained_by = j.at("trained_by").get<std::string>();
    std::vector<int> sizes;
    std::vector<Activation> activations;
    const Json& layers = j.at("actor");
    for (const Json& l : layers) {
      if (sizes.empty())
        sizes.push_back(l.at("inputs").get<int>());
      if (l.at("inputs").get<int>() != sizes.back())
        refuse(file, "actor layers do not chain");
      sizes.push_back(l.at("outputs").get<int>());
      activations.push_back(parse_activation(l.at("activation").get<std::string>(),
                                             file.string() + ": actor activation"));
    }
    if (sizes.size() < 2 || sizes.front() != kPolicyStateSize ||
        sizes.back() != kPolicyActionSize) {
      refuse(file, fmt::format("the actor must map {} state values to {} actions", kPolicyStateSize,
                               kPolicyActionSize));
    }
    Rng unused(0);
    p.actor = Mlp<float>(sizes, activations, unused, 1.0);
    for (std::size_t l = 0; l < layers.size(); ++l) {
      auto& layer = p.actor.layers()[l];
      const Json& w = layers[l].at("weights_column_major");
      const Json& b = layers[l].at("biases");
      if (w.size() != static_cast<std::size_t>(layer.w.size()) ||
          b.size() != static_cast<std::size_t>(layer.b.size())) {
        refuse(file, fmt::format("layer {} holds the wrong number of parameters", l));
      }
      for (Eigen::Index i = 0; i < layer.w.size(); ++i)
        layer.w.data()[i] = w[i].get<float>();
      for (Eigen::Index i = 0; i < layer.b.size(); ++i)
        layer.b.data()[i] = b[i].get<float>();
    }
    return p;
  } catch (const nlohmann::json::exception& e) {
    refuse(file, fmt::format("a field is missing or of the wrong type ({})", e.what()));
  }
}

}  // namespace hydestoc
