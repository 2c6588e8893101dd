// A campaign file reads as the command line does, through the one table of
// campaign options: today's keys and the old spellings give the same
// options, a flag given too wins, and an option under both spellings or a
// value out of range is refused naming the file and the key.

#include "components/clock/campaign_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

class CampaignFileTest : public ::testing::Test {
 protected:
  /// The options of hydestoc-clock's command line `args` and campaign file `text`.
  CampaignOptions read(const std::string& text, std::vector<std::string> args = {}) {
    // ctest runs each test in a process of its own, side by side.
    const std::filesystem::path file =
        testing::TempDir() + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
        ".yaml";
    std::ofstream(file) << text;
    CLI::App app;
    CampaignOptions o;
    add_campaign_options(app, o);
    args.insert(args.begin(), {"--out", "unused"});
    std::reverse(args.begin(), args.end());  // CLI11 takes them last first
    app.parse(args);
    apply_campaign_file(file, app, o);
    return o;
  }
};

TEST_F(CampaignFileTest, OldKeysReadAsTodays) {
  const CampaignOptions today =
      read("rule: hydestoc\nh_switch_m: 5\nswitch_at: {40: \"rule=pid+h_switch_m=3\"}\n");
  const CampaignOptions old =
      read("controller: hydestoc\nh_switch: 5\nswitch_at: {40: \"mode=pid+h_switch=3\"}\n");
  EXPECT_EQ(today.rule, "hydestoc");
  EXPECT_EQ(old.rule, today.rule);
  EXPECT_EQ(old.h_switch_m, 5.0);
  EXPECT_EQ(make_rig_setup(old, all_source_names()).schedule.front().change.h_switch_m,
            make_rig_setup(today, all_source_names()).schedule.front().change.h_switch_m);
}

TEST_F(CampaignFileTest, AFlagGivenTooWinsUnderEitherSpelling) {
  EXPECT_EQ(read("controller: hydestoc\n", {"--rule", "pid"}).rule, "pid");
  EXPECT_EQ(read("rule: hydestoc\n", {"--controller", "mpc"}).rule, "mpc");
}

TEST_F(CampaignFileTest, RefusalsNameTheFileAndTheKey) {
  const auto refusal = [&](const std::string& text) {
    try {
      read(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(refusal("rule: pid\ncontroller: pid\n").find("rule and controller are one option"),
            std::string::npos);
  EXPECT_NE(refusal("episodes: 0\n").find("episodes: expected an integer in [1, 10000000]"),
            std::string::npos);
  EXPECT_NE(refusal("controller: lqr\n").find("controller: unknown guidance source 'lqr'"),
            std::string::npos);
  EXPECT_NE(refusal("rule: lqr\n").find("rule: unknown guidance source 'lqr'"), std::string::npos);
}

}  // namespace
}  // namespace hydestoc
