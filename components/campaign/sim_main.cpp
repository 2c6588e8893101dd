// hydestoc-sim: one open-loop episode, the study's model validation.
//   hydestoc-sim --scenario calm --open-loop fe=F,fs=S,psi=P --out DIR
// holds the commands from the start until the episode ends, prints the final
// state and the touchdown velocity, and writes DIR/trajectory.csv.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "components/campaign/campaign.h"
#include "components/campaign/trajectory_csv.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

hydestoc::ActuatorCommand parse_open_loop(const std::string& text) {
  hydestoc::ActuatorCommand c;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto eq = part.find('=');
    const std::string key = part.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : part.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) {
      throw hydestoc::InputError(
          fmt::format("--open-loop: {}: expected a number, got '{}'", key, value));
    }
    if (key == "fe") {
      c.fe = v;
    } else if (key == "fs") {
      c.fs = v;
    } else if (key == "psi") {
      c.psi_rad = v * kDeg;
    } else {
      throw hydestoc::InputError(
          fmt::format("--open-loop: expected fe=F,fs=S,psi=P (psi in degrees), got '{}'", part));
    }
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Runs one open-loop episode: constant commands from the start to the end.",
               "hydestoc-sim");
  hydestoc::CampaignOptions options;
  options.scenario = "calm";
  std::string open_loop = "fe=0,fs=0,psi=0";
  std::uint64_t episode = 0;
  app.add_option("--scenario", options.scenario, "scenario set")->capture_default_str();
  app.add_option("--seed", options.seed, "base seed")->capture_default_str();
  app.add_option("--episode", episode, "episode index")->capture_default_str();
  app.add_option("--open-loop", open_loop, "constant commands: fe=F,fs=S,psi=P (degrees)")
      ->capture_default_str();
  app.add_option("--vehicle", options.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", options.scenarios_file,
                 "scenarios file (default: the shipped one)");
  app.add_option("--out", options.out, "folder to write trajectory.csv into")->required();
  app.add_flag("--replace", options.replace, "replace the folder if it exists");
  return hydestoc::run_tool(app, argc, argv, [&] {
    hydestoc::RigSetup setup = hydestoc::make_rig_setup(options);
    setup.open_loop = parse_open_loop(open_loop);
    hydestoc::StagedDir out(options.out, options.replace);
    hydestoc::LocalRig rig(setup);
    hydestoc::TrajectoryCsv trajectory;
    const hydestoc::EpisodeRecord rec = rig.run_episode(
        options.seed, episode, [&](const hydestoc::StepRecord& r) { trajectory.add(r); });
    trajectory.add_final(rec.final_state);
    hydestoc::write_file_atomically(out.path() / "trajectory.csv", trajectory.text());
    out.commit();

    const hydestoc::VehicleState& s = rec.final_state;
    const hydestoc::EpisodeResult& r = rec.result;
    fmt::print("open loop {} on {}: {} after {} steps ({:.3f} s): {}\n", open_loop,
               options.scenario, hydestoc::outcome_name(r.outcome), r.steps, s.t_s, r.reason);
    fmt::print(
        "final state: x {:.4f} m, y {:.4f} m, vx {:.4f} m/s, vy {:.4f} m/s, "
        "tilt {:.3f} deg, rate {:.3f} deg/s, propellant {:.4f} kg\n",
        s.x_m, s.y_m, s.vx_mps, s.vy_mps, s.theta_rad / kDeg, s.omega_radps / kDeg,
        s.propellant_kg);
    if (r.touched_down) {
      fmt::print("touchdown: vx {:.4f} m/s, vy {:.4f} m/s, tilt {:.3f} deg\n", r.td_vx_mps,
                 r.td_vy_mps, r.td_tilt_rad / kDeg);
    } else {
      fmt::print("touchdown: none\n");
    }
    return 0;
  });
}
