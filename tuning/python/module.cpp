// The Python module hydestoc._hydestoc: the local rig a step at a time, its
// episodes and campaigns as numpy arrays, the DDPG policy, and the trainer's
// environment. The Python package (hydestoc/) builds its Gymnasium-style
// environment on these. Everything runs the same C++ as the tools, so a
// Python episode has the tools' bits (same build).

#include <fmt/ranges.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "components/campaign/campaign.h"
#include "components/ddpg/policy.h"
#include "components/ddpg/reward_shaping.h"
#include "components/rig/local_rig.h"
#include "sim/base/config_dir.h"
#include "sim/base/input_error.h"
#include "tuning/python/python_setup.h"
#include "tuning/training/landing_env.h"

namespace py = pybind11;

namespace hydestoc {
namespace {

template <typename T>
py::array_t<T> to_array(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict result_dict(const EpisodeResult& r) {
  py::dict d;
  d["outcome"] = std::string(outcome_name(r.outcome));
  d["reason"] = r.reason;
  d["failure_phase"] = std::string(failure_phase_name(failure_phase(r)));
  d["steps"] = r.steps;
  d["time_s"] = r.time_s;
  d["miss_m"] = r.miss_m;
  d["touched_down"] = r.touched_down;
  d["td_time_s"] = r.td_time_s;
  d["td_vx_mps"] = r.td_vx_mps;
  d["td_vy_mps"] = r.td_vy_mps;
  d["td_tilt_rad"] = r.td_tilt_rad;
  d["max_tilt_rad"] = r.max_tilt_rad;
  d["fuel_kg"] = r.fuel_kg;
  d["fitness"] = r.fitness;
  return d;
}

py::dict record_dict(const EpisodeRecord& record) {
  py::dict d = result_dict(record.result);
  d["seed"] = record.scenario.seed;
  d["fallbacks"] = record.fallbacks;
  d["changes"] = record.changes;
  return d;
}

/// A command from a 3-sequence (fe, fs, psi_rad).
ActuatorCommand command_from(const py::handle& value, const std::string& source) {
  const auto v = value.cast<std::vector<double>>();
  if (v.size() != 3) {
    throw InputError(
        fmt::format("Rig.step: the command of '{}': expected (fe, fs, psi_rad), got {} numbers",
                    source, v.size()));
  }
  return ActuatorCommand{v[0], v[1], v[2]};
}

/// Per-step columns of an episode (the trajectory CSV's quantities).
struct Trajectory {
  std::vector<double> t_s, x_m, y_m, vx_mps, vy_mps, theta_rad, omega_radps, propellant_kg;
  std::vector<double> fe, fs, fs_commanded, psi_rad, wind_fx_n, wind_fy_n;
  std::vector<std::string> source;

  void add(const StepRecord& r) {
    add_state(r.state);
    fe.push_back(r.command.fe);
    fs.push_back(r.command.fs);
    fs_commanded.push_back(r.fs_commanded);
    psi_rad.push_back(r.command.psi_rad);
    wind_fx_n.push_back(r.wind.fx_n);
    wind_fy_n.push_back(r.wind.fy_n);
    source.push_back(r.source);
  }
  void add_state(const VehicleState& s) {
    t_s.push_back(s.t_s);
    x_m.push_back(s.x_m);
    y_m.push_back(s.y_m);
    vx_mps.push_back(s.vx_mps);
    vy_mps.push_back(s.vy_mps);
    theta_rad.push_back(s.theta_rad);
    omega_radps.push_back(s.omega_radps);
    propellant_kg.push_back(s.propellant_kg);
  }
  /// The states have one row more than the commands: the final state.
  py::dict arrays() const {
    py::dict d;
    d["t_s"] = to_array(t_s);
    d["x_m"] = to_array(x_m);
    d["y_m"] = to_array(y_m);
    d["vx_mps"] = to_array(vx_mps);
    d["vy_mps"] = to_array(vy_mps);
    d["theta_rad"] = to_array(theta_rad);
    d["omega_radps"] = to_array(omega_radps);
    d["propellant_kg"] = to_array(propellant_kg);
    d["fe"] = to_array(fe);
    d["fs"] = to_array(fs);
    d["fs_commanded"] = to_array(fs_commanded);
    d["psi_rad"] = to_array(psi_rad);
    d["wind_fx_n"] = to_array(wind_fx_n);
    d["wind_fy_n"] = to_array(wind_fy_n);
    d["source"] = source;
    return d;
  }
};

py::dict run_episode(std::uint64_t seed, std::uint64_t episode, const py::kwargs& kwargs) {
  LocalRig rig(rig_setup_from(options_from(kwargs, "hydestoc.run_episode")));
  if (needed_sources(rig.setup()).count(kDdpgSource) && !rig.setup().sources.count(kDdpgSource))
    throw InputError("hydestoc.run_episode: a rule with ddpg needs policy=FILE");
  Trajectory trajectory;
  const EpisodeRecord record =
      rig.run_episode(seed, episode, [&trajectory](const StepRecord& r) { trajectory.add(r); });
  trajectory.add_state(record.final_state);
  py::dict d = trajectory.arrays();
  d["result"] = record_dict(record);
  return d;
}

py::dict run_campaign(const py::kwargs& kwargs) {
  py::dict rest;
  std::filesystem::path out;
  bool replace = false;
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    if (name == "out")
      out = py::str(value).cast<std::string>();
    else if (name == "replace")
      replace = value.cast<bool>();
    else
      rest[key] = value;
  }
  if (out.empty())
    throw InputError("hydestoc.run_campaign: expected out=FOLDER (the run folder to write)");
  CampaignOptions o = options_from(rest, "hydestoc.run_campaign");
  o.out = out;
  o.replace = replace;
  o.command = "hydestoc.run_campaign(**" + py::repr(rest).cast<std::string>() + ")";
  CampaignOutcome outcome;
  {
    py::gil_scoped_release free;  // its workers are threads of their own
    outcome = run_local_campaign(o);
  }
  std::vector<std::uint64_t> episode, seed;
  std::vector<std::string> result, phase;
  std::vector<double> miss, td_vx, td_vy, td_tilt, fuel, time, fitness, td_time;
  for (const EpisodeRow& row : outcome.rows) {
    episode.push_back(row.episode);
    seed.push_back(row.seed);
    result.emplace_back(outcome_name(row.result.outcome));
    phase.emplace_back(failure_phase_name(failure_phase(row.result)));
    miss.push_back(row.result.miss_m);
    td_vx.push_back(row.result.td_vx_mps);
    td_vy.push_back(row.result.td_vy_mps);
    td_tilt.push_back(row.result.td_tilt_rad);
    td_time.push_back(row.result.td_time_s);
    fuel.push_back(row.result.fuel_kg);
    time.push_back(row.result.time_s);
    fitness.push_back(row.result.fitness);
  }
  py::dict d;
  d["episode"] = to_array(episode);
  d["seed"] = to_array(seed);
  d["outcome"] = result;
  d["failure_phase"] = phase;
  d["miss_m"] = to_array(miss);
  d["td_time_s"] = to_array(td_time);
  d["td_vx_mps"] = to_array(td_vx);
  d["td_vy_mps"] = to_array(td_vy);
  d["td_tilt_rad"] = to_array(td_tilt);
  d["fuel_kg"] = to_array(fuel);
  d["time_s"] = to_array(time);
  d["fitness"] = to_array(fitness);
  return d;
}

/// x, y, their rates, the tilt and its rate: the attributes a Measurement
/// and a VehicleState share (of the same names), in that order.
template <typename T>
py::class_<T>& def_pose_and_rates(py::class_<T>& c) {
  return c.def_readonly("x_m", &T::x_m)
      .def_readonly("y_m", &T::y_m)
      .def_readonly("vx_mps", &T::vx_mps)
      .def_readonly("vy_mps", &T::vy_mps)
      .def_readonly("theta_rad", &T::theta_rad)
      .def_readonly("omega_radps", &T::omega_radps);
}

/// A reward-shaping individual by name (the shipped rsf/NAME.yaml) or path.
RewardShaping reward_shaping_named(const std::string& rsf) {
  const std::filesystem::path file(rsf);
  if (file.extension() == ".yaml" || file.has_parent_path())
    return load_reward_shaping(file);
  return load_reward_shaping(shipped_config_dir() / "rsf" / (rsf + ".yaml"));
}

}  // namespace
}  // namespace hydestoc

PYBIND11_MODULE(_hydestoc, m) {
  using namespace hydestoc;
  m.doc() = "hydestoc's local rig, policies and training environment (C++)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  spdlog::set_level(spdlog::level::warn);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        const spdlog::level::level_enum l = spdlog::level::from_str(level);
        if (l == spdlog::level::off && level != "off")
          throw InputError(fmt::format("set_log_level: unknown level '{}'", level));
        spdlog::set_level(l);
      },
      py::arg("level"));
  m.def("config_dir", &shipped_config_dir, "the folder of the shipped configuration files");

  py::class_<Measurement> measurement(m, "Measurement", "what the sensor reports of a state");
  measurement.def_readonly("step", &Measurement::step);
  def_pose_and_rates(measurement)
      .def_readonly("foot_contact", &Measurement::foot_contact)
      .def_readonly("propellant_kg", &Measurement::propellant_kg);

  py::class_<VehicleState> state(m, "VehicleState", "the true state");
  state.def_readonly("step", &VehicleState::step).def_readonly("t_s", &VehicleState::t_s);
  def_pose_and_rates(state)
      .def_readonly("propellant_kg", &VehicleState::propellant_kg)
      .def_readonly("nozzle_rad", &VehicleState::nozzle_rad)
      .def_readonly("foot_contact", &VehicleState::foot_contact)
      .def_readonly("foot_height_m", &VehicleState::foot_height_m);

  py::class_<Policy>(m, "Policy", "a trained DDPG policy (config/FORMATS.md)")
      .def_static(
          "load", [](const std::filesystem::path& file) { return load_policy(file); },
          py::arg("file"))
      .def_static("features", &Policy::features, py::arg("measurement"),
                  "the 8 features the actor sees, before standardising (float32)")
      .def("act", &Policy::act, py::arg("features"), "the actor's tanh-range actions (float32)")
      .def("command", &Policy::command, py::arg("measurement"),
           "the actor's command (fe, fs, psi_rad) for a measurement; the DDPG source takes "
           "a new one every action_repeat steps and holds it in between")
      .def_readonly("action_repeat", &Policy::action_repeat)
      .def_readonly("first_hold", &Policy::first_hold,
                    "steps the first action is held; 0: action_repeat")
      .def_readonly("engine_pulses", &Policy::engine_pulses,
                    "fe <= 0 flies as pulses of the engine's minimum throttle, not as off")
      .def_readonly("rsf", &Policy::rsf)
      .def_readonly("seed", &Policy::seed)
      .def_readonly("trained_by", &Policy::trained_by)
      .def_readonly("build", &Policy::build);

  py::class_<ActuatorCommand>(m, "ActuatorCommand")
      .def_readonly("fe", &ActuatorCommand::fe)
      .def_readonly("fs", &ActuatorCommand::fs)
      .def_readonly("psi_rad", &ActuatorCommand::psi_rad)
      .def("__iter__", [](const ActuatorCommand& c) {
        return py::iter(py::make_tuple(c.fe, c.fs, c.psi_rad));
      });

  py::class_<LocalRig>(m, "Rig",
                       "the local rig a step at a time; keyword arguments as hydestoc-mc's "
                       "flags (rule, scenario, wind, gains, policy, ...). A rule with "
                       "ddpg and no policy leaves the ddpg source to the caller.")
      .def(py::init([](const py::kwargs& kwargs) {
        return LocalRig(rig_setup_from(options_from(kwargs, "hydestoc.Rig")));
      }))
      .def("begin_episode", &LocalRig::begin_episode, py::arg("seed"), py::arg("episode"),
           py::return_value_policy::copy, "begins an episode; returns its first measurement")
      .def(
          "step",
          [](LocalRig& rig, const py::kwargs& commands) {
            if (rig.done())
              throw InputError("Rig.step: the episode has ended (begin_episode first)");
            GuidanceCommands external;
            for (const auto& [key, value] : commands) {
              const std::string name = key.cast<std::string>();
              const std::vector<std::string> known = guidance_source_names();
              if (std::find(known.begin(), known.end(), name) == known.end()) {
                throw InputError(fmt::format("Rig.step: '{}' is no guidance source (expected {})",
                                             name, fmt::join(known, ", ")));
              }
              external[name] = command_from(value, name);
            }
            return rig.step(external);
          },
          py::return_value_policy::copy,
          "one control step; keyword arguments: the caller's sources' commands, e.g. "
          "ddpg=(fe, fs, psi_rad); returns the next measurement")
      .def_property_readonly("done", &LocalRig::done)
      .def_property_readonly("state", &LocalRig::state, py::return_value_policy::copy)
      .def("record", [](const LocalRig& rig) { return record_dict(rig.record()); });

  py::class_<LandingEnv>(m, "TrainingEnv",
                         "the trainer's environment: tanh-range actions, the reward-shaping "
                         "function's rewards")
      .def(py::init(
               [](const std::string& rsf, bool tvc, bool engine_pulses, const py::kwargs& kwargs) {
                 CampaignOptions o = options_from(kwargs, "hydestoc.TrainingEnv");
                 return LandingEnv(make_rig_setup(o, all_source_names()), reward_shaping_named(rsf),
                                   tvc, engine_pulses);
               }),
           py::arg("rsf") = "reference", py::arg("tvc") = true, py::arg("engine_pulses") = false)
      .def("reset", &LandingEnv::reset, py::arg("seed"), py::arg("episode"))
      .def(
          "step",
          [](LandingEnv& env, const Eigen::VectorXf& action) {
            if (action.size() != kPolicyActionSize) {
              throw InputError(fmt::format("TrainingEnv.step: expected {} actions, got {}",
                                           kPolicyActionSize, action.size()));
            }
            const EnvStep s = env.step(action);
            return py::make_tuple(s.features, s.reward, s.terminal, s.done);
          },
          py::arg("action"), "returns (features, reward, terminal, done)")
      .def("score", [](const LandingEnv& env) {
        const TrainingEnvironment::Score s = env.score();
        py::dict d;
        d["fitness"] = s.fitness;
        d["success"] = s.success;
        d["outcome"] = std::string(s.outcome);
        return d;
      });

  m.def("run_episode", &run_episode, py::arg("seed"), py::arg("episode"),
        "one episode on the local rig: its per-step arrays (the states one row longer) and "
        "'result'; keyword arguments as hydestoc-mc's flags");
  m.def("run_campaign", &run_campaign,
        "hydestoc-mc in process: writes the run folder out=... and returns the episodes' columns "
        "as arrays; keyword arguments as its flags (episodes, seed, jobs, ...)");
}
