// hydestoc-policy: inspect a policy file, or make an untrained one.
//   hydestoc-policy show FILE
//   hydestoc-policy init --seed S [--hidden 64,64] [--activations relu,relu]
//                        [--action-repeat 1] --out FILE
// An untrained policy (seeded initial actor, identity standardisation) is
// what a training starts from, and a stand-in that exercises the DDPG
// pipeline end to end before any training.

#include <fmt/format.h>

#include "components/ddpg/policy.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Shows a DDPG policy file, or writes an untrained one.", "hydestoc-policy");
  app.require_subcommand(1);
  std::string show_file;
  CLI::App* show = app.add_subcommand("show", "print what a policy file holds");
  show->add_option("file", show_file, "policy file")->required();
  CLI::App* init = app.add_subcommand("init", "write an untrained policy");
  std::uint64_t seed = 1;
  std::vector<int> hidden{64, 64};
  std::vector<std::string> activations{"relu", "relu"};
  std::filesystem::path out;
  int action_repeat = 1;
  init->add_option("--seed", seed, "seed of the initial weights")->required();
  init->add_option("--hidden", hidden, "hidden layer sizes")->delimiter(',')->capture_default_str();
  init->add_option("--activations", activations, "hidden activations")
      ->delimiter(',')
      ->capture_default_str();
  init->add_option("--action-repeat", action_repeat,
                   "control steps each action is held for when flown")
      ->capture_default_str();
  std::string below_minimum = "off";
  init->add_option("--below-minimum", below_minimum,
                   "fe <= 0 when flown: off (the engine off) or pulses of the minimum throttle")
      ->capture_default_str();
  init->add_option("--out", out, "policy file to write")->required();
  return run_tool(app, argc, argv, [&] {
    if (*show) {
      const Policy p = load_policy(show_file);
      std::string layers = std::to_string(p.actor.input_size());
      for (const auto& l : p.actor.layers()) {
        layers += fmt::format(" -> {} {}", l.w.rows(), activation_name(l.activation));
      }
      fmt::print(
          "{}: actor {}; a new action every {} control step(s), the first held {}; below the "
          "engine's minimum: {}; rsf {}; seed {}; trained by: {}\n",
          show_file, layers, p.action_repeat, p.schedule().first_hold_steps(),
          below_minimum_name(p.engine_pulses), p.rsf, p.seed, p.trained_by);
      return 0;
    }
    if (hidden.size() != activations.size()) {
      throw InputError(
          fmt::format("--hidden/--activations: expected as many activations as "
                      "hidden layers, got {} and {}",
                      activations.size(), hidden.size()));
    }
    std::vector<int> sizes{kPolicyStateSize};
    std::vector<Activation> acts;
    for (std::size_t i = 0; i < hidden.size(); ++i) {
      if (hidden[i] < 1)
        throw InputError("--hidden: expected sizes of at least 1");
      sizes.push_back(hidden[i]);
      acts.push_back(parse_activation(activations[i], "--activations"));
    }
    sizes.push_back(kPolicyActionSize);
    acts.push_back(Activation::kTanh);
    check_action_repeat(action_repeat, "--action-repeat");
    Rng rng(stream_seed(seed, "actor-init"));
    Policy p;
    p.action_repeat = action_repeat;
    p.engine_pulses = parse_below_minimum(below_minimum, "--below-minimum");
    p.actor = Mlp<float>(sizes, acts, rng, 3e-3);
    p.state_std.fill(1.0f);
    p.rsf = "none (untrained)";
    p.seed = seed;
    p.trained_by = fmt::format("hydestoc-policy init --seed {} (untrained)", seed);
    save_policy(p, out);
    return 0;
  });
}
