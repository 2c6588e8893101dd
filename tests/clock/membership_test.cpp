// The clock's people, in one process: admission at step and episode
// boundaries, the Tick's limit of guidance sources, refusals (another
// configuration, a second member of a role, an impostor) and whom the
// watchdog blames, through a transport of vectors instead of DDS.

#include "components/clock/membership.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "components/bus/convert.h"
#include "components/guidance/guidance_rule.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

constexpr std::uint32_t kRig = 7;
constexpr std::uint32_t kCampaign = 11;
constexpr std::uint64_t kDigest = 0xfeed;

class FakeTransport : public MembershipTransport {
 public:
  std::uint32_t rig() const override { return kRig; }
  std::vector<Heard<hydestoc_msg_Hello>> take_hellos() override { return std::move(hellos); }
  std::vector<Heard<hydestoc_msg_StepDone>> take_done() override { return std::move(done); }
  void publish(const hydestoc_msg_Roster& roster) override { rosters.push_back(roster); }

  /// `member` announces itself from participant `from` (its own, by default).
  void hello(const std::string& member, const std::string& role, const std::string& source = "",
             std::uint64_t digest = kDigest, std::optional<std::uint8_t> from = std::nullopt,
             const std::string& host = "host-a") {
    hydestoc_msg_Hello h{};
    bus::copy_text(h.host, host);
    h.rig = kRig;
    bus::copy_text(h.member, member);
    bus::copy_text(h.role, role);
    bus::copy_text(h.source, source);
    h.config_digest = digest;
    hellos.push_back({h, participant(from ? *from : id_of(member))});
  }
  /// `member` reports step `step` of `episode` done.
  void report(const std::string& member, std::uint32_t episode, std::int64_t step,
              std::optional<std::uint8_t> from = std::nullopt) {
    hydestoc_msg_StepDone d{};
    d.rig = kRig;
    d.campaign = kCampaign;
    d.episode = episode;
    d.step = step;
    bus::copy_text(d.member, member);
    done.push_back({d, participant(from ? *from : id_of(member))});
  }
  static bus::ParticipantKey participant(std::uint8_t id) {
    bus::ParticipantKey key{};
    key[0] = id;
    return key;
  }

  std::vector<Heard<hydestoc_msg_Hello>> hellos;
  std::vector<Heard<hydestoc_msg_StepDone>> done;
  std::vector<hydestoc_msg_Roster> rosters;

 private:
  std::uint8_t id_of(const std::string& member) {
    return ids_.emplace(member, static_cast<std::uint8_t>(ids_.size() + 1)).first->second;
  }
  std::map<std::string, std::uint8_t> ids_;
};

class MembershipTest : public ::testing::Test {
 protected:
  /// The four roles and the PID announced; admitted at the campaign's start.
  void announce_the_set() {
    transport.hello("dynamics-1", "dynamics");
    transport.hello("sensor-1", "sensor");
    transport.hello("wind-1", "wind");
    transport.hello("arbiter-1", "arbiter");
    transport.hello("pid-1", "guidance", kPidSource);
  }
  void take_and_admit(bool episode_boundary, std::uint32_t episode = 0) {
    members.take(kCampaign);
    members.admit(episode_boundary, episode);
  }
  std::vector<std::string> sources() const {
    std::vector<std::string> out;
    for (const auto& [source, member] : members.sources())
      out.push_back(source);
    return out;
  }

  FakeTransport transport;
  Membership members{transport, kDigest, /*wind_needed=*/true, {"pid", "ddpg"}};
};

TEST_F(MembershipTest, AdmitsTheSetAtTheStartAndNamesWhatIsMissing) {
  announce_the_set();
  take_and_admit(true);
  EXPECT_EQ(members.missing(true), std::vector<std::string>{"guidance source 'ddpg'"});
  transport.hello("ddpg-1", "guidance", "ddpg");
  take_and_admit(true);
  EXPECT_TRUE(members.missing(true).empty());
  EXPECT_EQ(members.member_of("arbiter"), "arbiter-1");
  EXPECT_EQ(sources(), (std::vector<std::string>{"ddpg", "pid"}));
}

TEST_F(MembershipTest, AMemberOnAnotherHostIsRefusedByNameWhereOneHostIsRequired) {
  announce_the_set();
  take_and_admit(true);  // any host, until one is required
  members.require_host("host-a", "--overrun hold");
  transport.hello("ddpg-1", "guidance", "ddpg", kDigest, std::nullopt, "host-a");
  take_and_admit(true);
  EXPECT_EQ(sources(), (std::vector<std::string>{"ddpg", "pid"}));
  transport.hello("ddpg-2", "guidance", "ddpg", kDigest, std::nullopt, "host-b");
  try {
    members.take(kCampaign);
    FAIL() << "a member on another host was taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--overrun hold: ddpg-2 runs on another host (boot id 'host-b', the clock's "
                 "'host-a')");
  }
  // Once the campaign runs, such a member is refused, and the campaign goes on.
  members.host_refusal_stops(false);
  transport.hello("ddpg-3", "guidance", "ddpg", kDigest, std::nullopt, "host-b");
  EXPECT_NO_THROW(take_and_admit(false));
  EXPECT_EQ(members.sources().at("ddpg"), "ddpg-1");
}

TEST_F(MembershipTest, TheRosterListsEachMemberWithTheParticipantThatAnnouncedIt) {
  announce_the_set();
  take_and_admit(true);
  members.publish_roster(kCampaign, 0);
  ASSERT_EQ(transport.rosters.size(), 1u);
  const hydestoc_msg_Roster& r = transport.rosters.back();
  ASSERT_EQ(r.count, 5u);
  for (std::uint32_t i = 0; i < r.count; ++i) {
    EXPECT_FALSE(std::string(r.roles[i]).empty()) << r.members[i];
    EXPECT_EQ(std::string(r.participants[i]).size(), 32u) << r.members[i];
  }
}

TEST_F(MembershipTest, AFifthSourceIsRefusedAndASlotIsKeptForTheOneTheCampaignNeeds) {
  announce_the_set();
  for (const char* extra : {"extra1", "extra2", "extra3"})
    transport.hello(std::string(extra) + "-1", "guidance", extra);
  take_and_admit(true);
  // pid and two extras: the fourth slot is kept for ddpg, the rule's.
  EXPECT_EQ(members.sources().size(), 3u);
  EXPECT_EQ(members.sources().count("pid"), 1u);
  EXPECT_FALSE(members.admission_pending(0)) << "a refused source is no pending admission";
  // Mid-episode a source is admitted once it has reset for the episode.
  transport.hello("ddpg-1", "guidance", "ddpg");
  take_and_admit(false);
  EXPECT_EQ(members.sources().count("ddpg"), 0u);
  transport.report("ddpg-1", 0, -1);
  take_and_admit(false);
  EXPECT_EQ(members.sources().size(), std::size_t{hydestoc_msg_kMaxSources});
  EXPECT_EQ(members.sources().count("ddpg"), 1u);
  // A source already served may change hands at the limit.
  transport.hello("ddpg-2", "guidance", "ddpg");
  transport.report("ddpg-2", 0, -1);  // reset for this episode: it can step
  take_and_admit(false);
  EXPECT_EQ(members.sources().at("ddpg"), "ddpg-2");
}

TEST_F(MembershipTest, RefusesAnotherConfigurationAndWaitsASecondMemberOfARole) {
  announce_the_set();
  transport.hello("ddpg-1", "guidance", "ddpg", /*digest=*/0xbad);
  transport.hello("sensor-2", "sensor");
  take_and_admit(true);
  EXPECT_EQ(members.sources().count("ddpg"), 0u);
  EXPECT_EQ(members.member_of("sensor"), "sensor-1");
}

TEST_F(MembershipTest, ANameIsItsFirstAnnouncersAndForeignReportsAreCounted) {
  announce_the_set();
  take_and_admit(true);
  transport.hello("arbiter-1", "arbiter", "", kDigest, /*from=*/99);  // an impostor
  transport.report("dynamics-1", 0, 5, /*from=*/99);
  transport.report("dynamics-1", 0, 3);
  members.take(kCampaign);
  EXPECT_EQ(members.foreign(), 1);
  EXPECT_TRUE(members.done_by("dynamics-1", 0, 3));
  EXPECT_FALSE(members.done_by("dynamics-1", 0, 4));
}

TEST_F(MembershipTest, TheWatchdogDropsALateSourceAndNamesALateRequiredMember) {
  transport.hello("ddpg-1", "guidance", "ddpg");
  announce_the_set();
  take_and_admit(true);
  for (const char* m : {"dynamics-1", "sensor-1", "wind-1", "arbiter-1", "pid-1"})
    transport.report(m, 0, 10);
  members.take(kCampaign);
  EXPECT_EQ(members.not_done(0, 10), std::vector<std::string>{"ddpg-1"});
  bool wind_lost = false;
  EXPECT_EQ(members.drop_late(0, 10, std::chrono::milliseconds(100), wind_lost), "");
  EXPECT_EQ(members.sources().count("ddpg"), 0u);
  EXPECT_FALSE(wind_lost);
  // The sensor late: a required member, blamed by name.
  for (const char* m : {"dynamics-1", "wind-1", "arbiter-1", "pid-1"})
    transport.report(m, 0, 11);
  members.take(kCampaign);
  const std::string fault = members.drop_late(0, 11, std::chrono::milliseconds(100), wind_lost);
  EXPECT_NE(fault.find("sensor-1"), std::string::npos) << fault;
}

}  // namespace
}  // namespace hydestoc
