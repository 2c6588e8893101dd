// The local rig and its campaigns: the reference PID lands, runs repeat to
// the byte, any episode replays alone, a scheduled change takes effect, and
// a refused campaign leaves no folder behind.

#include "components/campaign/campaign.h"

#include "components/campaign/paired_comparison.h"
#include "sim/base/csv_table.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/ddpg/policy.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

CampaignOptions small_campaign(const std::filesystem::path& out, std::uint64_t episodes) {
  CampaignOptions o;
  o.scenario = "reference";
  o.episodes = episodes;
  o.seed = 11;
  o.out = out;
  return o;
}

TEST(LocalRig, ReferencePidLandsAtLeast23Of25FixedReferenceEpisodes) {
  CampaignOptions o;
  o.out = "unused";
  LocalRig rig(make_rig_setup(o));
  int landed = 0;
  for (std::uint64_t i = 0; i < 25; ++i) {
    if (rig.run_episode(1, i).result.outcome == Outcome::kLanded)
      ++landed;
  }
  EXPECT_GE(landed, 23);
}

struct Flown {
  int landed = 0;
  double miss = 0.0;   ///< mean over the episodes
  double td_vy = 0.0;  ///< mean |td_vy| over the episodes
};

/// Episodes 0..n-1 of `seed` flown with `o`.
Flown fly_episodes(CampaignOptions o, std::uint64_t seed, int n) {
  o.out = "unused";
  LocalRig rig(make_rig_setup(o));
  Flown f;
  for (int i = 0; i < n; ++i) {
    const EpisodeResult r = rig.run_episode(seed, std::uint64_t(i)).result;
    f.landed += r.outcome == Outcome::kLanded ? 1 : 0;
    f.miss += r.miss_m / n;
    f.td_vy += std::abs(r.td_vy_mps) / n;
  }
  return f;
}

TEST(LocalRig, ShippedPolicyLandsAndFittedGainsLandCloserThanTheReference) {
  // The shipped files against the model they were made on: DDPG alone and
  // the fitted PID each land all of 25 fixed reference episodes, and the
  // fitted gains miss by less than the reference gains on the same seeds.
  const auto flown = [](const CampaignOptions& o) { return fly_episodes(o, 1, 25); };
  CampaignOptions ddpg;
  ddpg.rule = "ddpg";
  ddpg.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / "ddpg-reference.json";
  EXPECT_EQ(flown(ddpg).landed, 25);
  CampaignOptions fitted;
  fitted.gains_file = shipped_config_dir() / "pid_gains_fitted.yaml";
  const Flown fitted_flown = flown(fitted);
  EXPECT_EQ(fitted_flown.landed, 25);
  EXPECT_LT(fitted_flown.miss, flown(CampaignOptions{}).miss);
}

TEST(LocalRig, ShippedGaPoliciesActEveryFourStepsAndOneLandsSofterThanTheReferencePolicy) {
  // config/policies/ddpg-ga15.md: at MC-1000 (seed 13101) its |td_vy| is
  // 0.875 m/s, 0.191 m/s less than ddpg-reference's on the same episodes;
  // on these 200 the difference is 0.173 [0.133, 0.214] m/s, some eight
  // standard errors: wide enough for another build's last bits.
  const auto flown = [](const std::string& policy) {
    CampaignOptions o;
    o.rule = "ddpg";
    o.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / policy;
    return fly_episodes(o, 3, 200);
  };
  for (const char* file : {"ddpg-ga15.json", "ddpg-ga15-wind50.json"})
    EXPECT_EQ(load_policy(shipped_config_dir() / "policies" / file).action_repeat, 4) << file;
  const Flown ga = flown("ddpg-ga15.json");
  EXPECT_EQ(ga.landed, 200);
  EXPECT_LT(ga.td_vy, flown("ddpg-reference.json").td_vy);
}

TEST(LocalRig, ShippedPulsesPolicyTouchesDownBelowHalfAMetrePerSecondAndSofterThanTheGaPolicy) {
  // config/policies/ddpg-pulses.md: trained with the engine's pulses below
  // its minimum and the side modulation, flown so. At MC-1000 (seed 14001)
  // |td_vy| 0.375 m/s against ddpg-ga15's 0.875; on these 200 episodes 0.383
  // against 0.895 (the touchdown speed, paired: -0.512 [-0.559, -0.464]
  // m/s): both bars are wide for another build's last bits.
  const Policy pulses = load_policy(shipped_config_dir() / "policies" / "ddpg-pulses.json");
  EXPECT_TRUE(pulses.engine_pulses);
  EXPECT_EQ(pulses.action_repeat, 4);
  CampaignOptions o;
  o.rule = "ddpg";
  o.side_modulation = "sigma-delta";
  o.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / "ddpg-pulses.json";
  const Flown soft = fly_episodes(o, 3, 200);
  EXPECT_EQ(soft.landed, 200);
  EXPECT_LT(soft.td_vy, 0.5);
  CampaignOptions ga;
  ga.rule = "ddpg";
  ga.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / "ddpg-ga15.json";
  EXPECT_LT(soft.td_vy, fly_episodes(ga, 3, 200).td_vy - 0.3);
}

TEST(LocalRig, ShippedPrecisePolicyMissesByLessThanThePulsesPolicy) {
  // config/policies/ddpg-precise.md: at MC-1000 (seed 14101) 0.082 m
  // against ddpg-pulses' 0.157; on these 200 episodes (199 landed) the
  // mean over all of them is 0.094 against 0.173 m, and over the landings
  // paired -0.083 [-0.103, -0.063] m: a 0.04 m bar is wide for another
  // build's last bits.
  const auto flown = [](const std::string& policy) {
    CampaignOptions o;
    o.rule = "ddpg";
    o.side_modulation = "sigma-delta";
    o.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / policy;
    return fly_episodes(o, 3, 200);
  };
  const Flown precise = flown("ddpg-precise.json");
  EXPECT_GE(precise.landed, 198);
  EXPECT_LT(precise.miss, flown("ddpg-pulses.json").miss - 0.04);
}

TEST(LocalRig, ShippedHardStartsPolicyBrakesFromTheFirstStateThatMovesAndLandsAHardStart) {
  // config/policies/ddpg-hard-starts.md: episode 325 of seed 14501 starts
  // 14.5 m/s down and meets four downward gusts. Flown as trained (its first
  // action held one step) the policy lands it at 0.24 m/s; the same actor
  // holding its first action, taken at rest, for 4 steps touches down at
  // 5.09 m/s and crashes (the legs take 5). That crash is too near the
  // legs' limit to assert on any build; a 3 m/s difference is not.
  const auto policy_file = shipped_config_dir() / "policies" / "ddpg-hard-starts.json";
  Policy late = load_policy(policy_file);
  EXPECT_EQ(late.first_hold, 1);
  EXPECT_EQ(late.action_repeat, 4);
  late.first_hold = 0;
  const auto dir = testing::temp_dir("hard-starts");
  save_policy(late, dir / "late.json");
  const auto flown = [](const std::filesystem::path& policy) {
    CampaignOptions o;
    o.rule = "ddpg";
    o.side_modulation = "sigma-delta";
    o.settings_files[kDdpgSource] = policy;
    o.out = "unused";
    LocalRig rig(make_rig_setup(o));
    return rig.run_episode(14501, 325).result;
  };
  const EpisodeResult as_trained = flown(policy_file);
  const EpisodeResult held_late = flown(dir / "late.json");
  EXPECT_EQ(as_trained.outcome, Outcome::kLanded);
  EXPECT_LT(std::abs(as_trained.td_vy_mps), 1.0);
  EXPECT_GT(std::abs(held_late.td_vy_mps), std::abs(as_trained.td_vy_mps) + 3.0);
  std::filesystem::remove_all(dir);
}

TEST(LocalRig, TunedHydestocLandsAndMissesLessThanEitherOfItsPartsAlone) {
  // The shipped best configuration (docs/results/hydestoc-tuned.md): DDPG
  // above 8 m, the HYDESTOC gains below, a blended handover and modulated
  // side thrusters. On 40 fixed reference episodes it lands them all and
  // misses less than DDPG or its PID flying alone with the same switches;
  // at MC-1000 (seed 9101) the misses are 0.080 against 0.110 and
  // 0.129 m, margins wide enough for another build's last bits.
  const auto flown = [](CampaignOptions o) {
    o.gains_file = shipped_config_dir() / "pid_gains_hydestoc.yaml";
    o.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / "ddpg-reference.json";
    o.blend_steps = 60;
    o.side_modulation = "sigma-delta";
    return fly_episodes(o, 5, 40);
  };
  CampaignOptions hydestoc, pid, ddpg;
  hydestoc.rule = "hydestoc";
  ddpg.rule = "ddpg";
  const Flown hybrid = flown(hydestoc);
  EXPECT_EQ(hybrid.landed, 40);
  EXPECT_LT(hybrid.miss, flown(pid).miss);
  EXPECT_LT(hybrid.miss, flown(ddpg).miss);
}

TEST(Campaign, TwoRunsOfTheSameCampaignWriteByteIdenticalEpisodes) {
  const std::filesystem::path dir = testing::temp_dir("repeat");
  run_local_campaign(small_campaign(dir / "a", 6));
  run_local_campaign(small_campaign(dir / "b", 6));
  const std::string a = read(dir / "a" / "episodes.csv");
  EXPECT_EQ(lines(a).size(), 7u);
  EXPECT_EQ(a, read(dir / "b" / "episodes.csv"));
  EXPECT_EQ(read(dir / "a" / "summary.json"), read(dir / "b" / "summary.json"));
  std::filesystem::remove_all(dir);
}

TEST(Campaign, EachRowSaysWhatFlewItAndTheChangesWithTheirSteps) {
  const std::filesystem::path dir = testing::temp_dir("flown");
  CampaignOptions o = small_campaign(dir / "c", 2);
  o.switch_at = {"0:tvc=off", "0:h_switch_m=3", "100:rule=pid+tvc=on", "100:h_switch_m=5"};
  run_local_campaign(o);
  const CsvTable csv = read_csv_table(dir / "c" / "episodes.csv");
  for (const auto& row : csv.rows) {
    // Step 0's changes are the configuration that flew; later ones are
    // listed, merged per step as the DDS clock sends them.
    EXPECT_EQ(row[csv.at("rule")], "pid");
    EXPECT_EQ(row[csv.at("tvc")], "off");
    EXPECT_EQ(row[csv.at("h_switch_m")], "3");
    EXPECT_EQ(row[csv.at("changes")], "100:rule=pid+h_switch_m=5+tvc=on");
  }
  // What is listed reads back as the change it was.
  const ArbiterChange back = parse_change("rule=pid+h_switch_m=5+tvc=on", "test");
  EXPECT_EQ(change_text(back), "rule=pid+h_switch_m=5+tvc=on");
  std::filesystem::remove_all(dir);
}

TEST(Campaign, AnyNumberOfJobsWritesTheSameBytes) {
  const std::filesystem::path dir = testing::temp_dir("jobs");
  CampaignOptions one = small_campaign(dir / "one", 7);
  one.trajectories = {2, 5};
  run_local_campaign(one);
  CampaignOptions three = one;
  three.jobs = 3;
  three.out = dir / "three";
  run_local_campaign(three);
  for (const char* file : {"episodes.csv", "summary.json", "summary.txt", "campaign.json",
                           "trajectories/episode_000002.csv", "trajectories/episode_000005.csv"})
    EXPECT_EQ(read(dir / "one" / file), read(dir / "three" / file)) << file;
  EXPECT_EQ(lines(read(dir / "three" / "episodes.csv")).size(), 8u);
  std::filesystem::remove_all(dir);
}

TEST(Campaign, AnyEpisodeReplaysAloneToTheSameRowAndTrajectory) {
  const std::filesystem::path dir = testing::temp_dir("replay");
  CampaignOptions all = small_campaign(dir / "all", 5);
  all.trajectories = {3};
  run_local_campaign(all);
  CampaignOptions one = small_campaign(dir / "one", 1);
  one.first_episode = 3;
  one.trajectories = {3};
  run_local_campaign(one);
  EXPECT_EQ(lines(read(dir / "all" / "episodes.csv"))[4],
            lines(read(dir / "one" / "episodes.csv"))[1]);
  const std::string trajectory = read(dir / "all" / "trajectories" / "episode_000003.csv");
  EXPECT_GT(lines(trajectory).size(), 100u);
  EXPECT_EQ(trajectory, read(dir / "one" / "trajectories" / "episode_000003.csv"));
  std::filesystem::remove_all(dir);
}

TEST(Campaign, ScheduledTvcChangeTakesEffectAtItsStep) {
  const std::filesystem::path dir = testing::temp_dir("switch");
  CampaignOptions o = small_campaign(dir / "switch", 1);
  o.trajectories = {0};
  o.switch_at = {"100:tvc=off"};
  run_local_campaign(o);
  const std::vector<std::string> rows =
      lines(read(dir / "switch" / "trajectories" / "episode_000000.csv"));
  auto psi = [&](std::size_t step) {
    const std::string& row = rows[step + 1];
    const auto end = row.rfind(',');
    const auto start = row.rfind(',', end - 1);
    return std::stod(row.substr(start + 1, end - start - 1));
  };
  EXPECT_NE(psi(99), 0.0);  // on until the change, off from it
  for (std::size_t k = 100; k < 150; ++k)
    EXPECT_EQ(psi(k), 0.0) << "step " << k;
  std::filesystem::remove_all(dir);
}

TEST(Campaign, RecordsTheSettingsFileOfEachSourceItFlies) {
  const std::filesystem::path dir = testing::temp_dir("source-settings");
  CampaignOptions o = small_campaign(dir / "ddpg", 1);
  o.rule = "ddpg";
  const std::filesystem::path policy = shipped_config_dir() / "policies" / "ddpg-reference.json";
  o.settings_files[kDdpgSource] = policy;
  run_local_campaign(o);
  const auto ddpg = nlohmann::json::parse(read(dir / "ddpg" / "campaign.json"))["source_settings"];
  ASSERT_EQ(ddpg.size(), 1u);  // the MPC is not flown, and no file was given for it
  EXPECT_EQ(ddpg["ddpg"]["file"], policy.string());
  EXPECT_EQ(ddpg["ddpg"]["digest"], fmt::format("{:016x}", fnv1a64(read(policy))));

  o = small_campaign(dir / "mpc", 1);
  o.rule = "pid";
  o.switch_at = {"30:rule=mpc"};
  run_local_campaign(o);
  const auto mpc = nlohmann::json::parse(read(dir / "mpc" / "campaign.json"))["source_settings"];
  ASSERT_EQ(mpc.size(), 1u);
  EXPECT_EQ(mpc["mpc"]["file"], "mpc.yaml");
  EXPECT_TRUE(mpc["mpc"]["shipped"].get<bool>());
  EXPECT_EQ(mpc["mpc"]["digest"],
            fmt::format("{:016x}", fnv1a64(read(shipped_config_dir() / "mpc.yaml"))));
  std::filesystem::remove_all(dir);
}

TEST(GuidanceSourceRegistry, AgreesWithTheLaunchScriptsSourceLines) {
  // launch/sets.conf's "source NAME [FLAG [required]]" lines are what the
  // shell scripts know of the registry: the same sources, flags and needs.
  std::ifstream conf(shipped_config_dir().parent_path() / "launch" / "sets.conf");
  ASSERT_TRUE(conf) << "no launch/sets.conf beside the shipped config";
  std::vector<std::string> listed;
  for (std::string line; std::getline(conf, line);) {
    std::stringstream words(line);
    std::string first, name, flag, need;
    words >> first >> name >> flag >> need;
    if (first == "source")
      listed.push_back(name + " " + flag + " " + need);
  }
  std::vector<std::string> registry{std::string(kPidSource) + "  "};
  for (const SourceKind& kind : guidance_source_kinds())
    registry.push_back(kind.name + " " + kind.settings_flag + " " +
                       (kind.shipped_file.empty() ? "required" : ""));
  EXPECT_EQ(listed, registry);
}

TEST(Campaign, RefusedInputLeavesNoFolderAndAnExistingOneIsKept) {
  const std::filesystem::path dir = testing::temp_dir("refused");
  CampaignOptions bad = small_campaign(dir / "run", 2);
  bad.scenario = "nowhere";
  EXPECT_THROW(run_local_campaign(bad), InputError);
  bad.scenario = "reference";
  bad.rule = "lqr";
  EXPECT_THROW(run_local_campaign(bad), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));

  run_local_campaign(small_campaign(dir / "run", 2));
  const std::string good = read(dir / "run" / "episodes.csv");
  EXPECT_THROW(run_local_campaign(small_campaign(dir / "run", 3)), InputError);  // exists
  EXPECT_EQ(read(dir / "run" / "episodes.csv"), good);
  std::filesystem::remove_all(dir);
}

TEST(EpisodeResult, FailuresAreClassifiedByPhase) {
  EpisodeResult r;
  r.outcome = Outcome::kLanded;
  EXPECT_EQ(failure_phase(r), FailurePhase::kNone);
  r.outcome = Outcome::kOutOfBounds;
  EXPECT_EQ(failure_phase(r), FailurePhase::kInFlight);
  r.outcome = Outcome::kCrashed;
  r.touched_down = true;
  r.td_time_s = 7.0;
  r.time_s = 7.05;  // the legs' speed limit, at the contact
  EXPECT_EQ(failure_phase(r), FailurePhase::kAtTouchdown);
  r.time_s = 12.0;  // a tip-over seconds later
  EXPECT_EQ(failure_phase(r), FailurePhase::kAfterTouchdown);
  r.outcome = Outcome::kLandedOffPad;
  EXPECT_EQ(failure_phase(r), FailurePhase::kAtTouchdown);
}

TEST(Campaign, EpisodesCarryTheTouchdownTimeAndSummaryCountsFailurePhases) {
  const std::filesystem::path dir = testing::temp_dir("phases");
  CampaignOptions o = small_campaign(dir / "c", 3);
  o.gains_file = shipped_config_dir() /
                 "pid_gains_fitted.yaml";  // 1000 of 1000 land (docs/results/pid-fitted.md)
  run_local_campaign(o);
  const CsvTable csv = read_csv_table(dir / "c" / "episodes.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  for (const auto& row : csv.rows) {
    // landed: a touchdown time before the time of rest, no failure phase
    ASSERT_EQ(row[csv.at("outcome")], "landed");
    EXPECT_EQ(row[csv.at("failure_phase")], "-");
    const double td = csv.number(row[csv.at("td_time_s")]);
    EXPECT_GT(td, 1.0);
    EXPECT_LT(td, csv.number(row[csv.at("time_s")]));
  }
  const std::string summary = read(dir / "c" / "summary.json");
  EXPECT_NE(summary.find("\"failure_phases\""), std::string::npos);
  EXPECT_NE(summary.find("\"after_touchdown\": 0"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Campaign, PairedComparisonDifferencesTheSameEpisodesAndRefusesOthers) {
  const std::filesystem::path dir = testing::temp_dir("paired");
  CampaignOptions reference = small_campaign(dir / "reference", 6);
  const CampaignOutcome r = run_local_campaign(reference);
  CampaignOptions fitted = reference;
  fitted.gains_file = shipped_config_dir() / "pid_gains_fitted.yaml";
  fitted.out = dir / "fitted";
  const CampaignOutcome f = run_local_campaign(fitted);

  const std::vector<PairedDifference> self =
      paired_difference(dir / "reference", dir / "reference");
  ASSERT_EQ(self.size(), 2u);
  for (const PairedDifference& d : self) {
    EXPECT_EQ(d.mean, 0.0);
    EXPECT_EQ(d.better, 0.0);  // never strictly better than itself
  }
  const PairedDifference miss = paired_difference(dir / "reference", dir / "fitted")[0];
  EXPECT_EQ(miss.metric, "miss_m");
  EXPECT_EQ(miss.pairs, 6u);
  // Both landed all six: the paired mean is the difference of the means.
  EXPECT_NEAR(miss.mean, f.summary.miss_m.mean - r.summary.miss_m.mean, 1e-12);

  CampaignOptions other = reference;
  other.seed = 12;
  other.out = dir / "other";
  run_local_campaign(other);
  EXPECT_THROW(paired_difference(dir / "reference", dir / "other"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
