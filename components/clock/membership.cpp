#include "components/clock/membership.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "components/bus/convert.h"
#include "components/bus/roles.h"
#include "components/guidance/guidance_rule.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

constexpr const char* kDynamics = bus::kDynamicsRole;
constexpr const char* kSensor = bus::kSensorRole;
constexpr const char* kArbiter = bus::kArbiterRole;
constexpr const char* kWind = bus::kWindRole;
constexpr const char* kGuidance = bus::kGuidanceRole;

}  // namespace

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

Membership::Membership(MembershipTransport& transport, std::uint64_t config_digest,
                       bool wind_needed, std::set<std::string> needed_sources)
    : transport_(transport),
      config_digest_(config_digest),
      wind_needed_(wind_needed),
      needed_sources_(std::move(needed_sources)) {}

void Membership::take_hellos() {
  for (const Heard<hydestoc_msg_Hello>& h : transport_.take_hellos()) {
    if (h.sample.rig != transport_.rig())
      continue;
    const std::string name = h.sample.member;
    const std::string role = h.sample.role;
    const std::optional<bus::ParticipantKey>& from = h.from;
    // A name is its first announcer's for good (a process's name is its
    // own): another participant announcing it, saying goodbye for it or
    // taking it up once it was dropped is an impostor.
    const auto bound = bound_.find(name);
    if (bound != bound_.end() && from != bound->second) {
      if (impostors_.insert(name).second) {
        spdlog::warn(
            "{} was announced again by another participant ({}): refused (it belongs to "
            "{})",
            name, from ? bus::participant_text(*from) : "unknown",
            bus::participant_text(bound->second));
      }
      continue;
    }
    if (h.sample.leaving) {
      known_.erase(name);
    } else if (retired_.count(name) || refused_.count(name)) {
      continue;
    } else if (!host_.empty() && h.sample.host != host_) {
      const std::string why =
          fmt::format("{}: {} runs on another host (boot id '{}', the clock's '{}')", host_why_,
                      name, h.sample.host, host_);
      if (host_refusal_stops_)
        throw InputError(why);
      spdlog::error("{}: not admitted", why);
      refused_.insert(name);
    } else if (h.sample.config_digest != config_digest_) {
      spdlog::error(
          "{} loaded other vehicle, scenarios or gains files than this clock: not admitted "
          "(give every member and the clock the same files)",
          name);
      refused_.insert(name);
    } else if (role != kDynamics && role != kSensor && role != kArbiter && role != kWind &&
               role != kGuidance) {
      spdlog::warn("{}: unknown role '{}': not admitted", name, role);
      refused_.insert(name);
    } else if (!from) {
      spdlog::warn("{}: its announcement's writer has gone already: not admitted", name);
    } else {
      known_[name] = Member{role, h.sample.source};
      bound_.emplace(name, *from);
    }
  }
}

void Membership::take(std::uint32_t campaign) {
  take_hellos();
  for (const Heard<hydestoc_msg_StepDone>& d : transport_.take_done()) {
    if (d.sample.rig != transport_.rig() || d.sample.campaign != campaign)
      continue;
    if (impersonates(d.from, d.sample.member, "a step done"))
      continue;
    done_[d.sample.member] = Done{d.sample.episode, d.sample.step, d.sample.episode_over};
  }
}

bool Membership::impersonates(const std::optional<bus::ParticipantKey>& from,
                              const std::string& member, const std::string& what) {
  const auto bound = bound_.find(member);
  if (bound == bound_.end() || from == bound->second)
    return false;
  if (foreign_++ == 0) {
    spdlog::warn(
        "refused {} under the name {} from a participant that did not announce it "
        "(counted; the total is in the log at the end)",
        what, member);
  }
  return true;
}

std::vector<std::string> Membership::roster() const {
  std::vector<std::string> out;
  for (const auto& [role, member] : roles_)
    out.push_back(member);
  for (const auto& [source, member] : sources_)
    out.push_back(member);
  return out;
}

void Membership::publish_roster(std::uint32_t campaign, std::uint64_t started_us) {
  hydestoc_msg_Roster r{};
  r.rig = transport_.rig();
  r.campaign = campaign;
  r.clock_started_us = started_us;
  r.version = ++roster_version_;
  const std::vector<std::string> members = roster();
  // The roles are four and the sources at most kMaxSources (admit()).
  static_assert(4 + hydestoc_msg_kMaxSources <= hydestoc_msg_kMaxRosterMembers);
  if (members.size() > hydestoc_msg_kMaxRosterMembers)
    throw std::logic_error("the roster holds more members than a Roster carries");
  r.count = static_cast<std::uint32_t>(members.size());
  for (std::uint32_t i = 0; i < r.count; ++i) {
    bus::copy_text(r.members[i], members[i]);
    const auto m = known_.find(members[i]);
    if (m == known_.end())
      continue;  // lost since: nobody may speak for it
    bus::copy_text(r.roles[i], m->second.role);
    bus::copy_text(r.participants[i], bus::participant_text(bound_.at(members[i])));
  }
  transport_.publish(r);
  spdlog::info("roster v{}: {}", r.version, joined(members));
}

std::optional<std::string> Membership::member_of(const std::string& role) const {
  const auto it = roles_.find(role);
  return it == roles_.end() ? std::nullopt : std::optional(it->second);
}

bool Membership::announced(const std::string& role) const {
  return std::any_of(known_.begin(), known_.end(),
                     [&](const auto& entry) { return entry.second.role == role; });
}

bool Membership::episode_over(std::uint32_t episode, std::int64_t step) const {
  const auto dynamics = roles_.find(kDynamics);
  if (dynamics == roles_.end())
    return false;
  const auto done = done_.find(dynamics->second);
  return done != done_.end() && done->second.episode == episode && done->second.episode_over &&
         done->second.step <= step;
}

std::vector<std::string> Membership::missing(bool at_startup) const {
  std::vector<std::string> missing;
  for (const char* role : {kDynamics, kSensor, kArbiter}) {
    if (!roles_.count(role))
      missing.push_back(role);
  }
  // Wind is optional: needed to start, but a lost wind member is not waited for.
  if (at_startup && wind_needed_ && !roles_.count(kWind))
    missing.push_back(kWind);
  // pid is every rule's last fallback; the others are needed to start.
  if (!sources_.count(kPidSource))
    missing.push_back("guidance source 'pid'");
  if (at_startup) {
    for (const std::string& source : needed_sources_) {
      if (source != kPidSource && !sources_.count(source))
        missing.push_back(fmt::format("guidance source '{}'", source));
    }
  }
  return missing;
}

Membership::Admission Membership::admission(const std::string& name, const Member& m,
                                            const std::vector<std::string>& on,
                                            bool episode_boundary, std::uint32_t episode) const {
  if (std::find(on.begin(), on.end(), name) != on.end())
    return Admission::kNone;
  if (m.role == kGuidance) {
    // Mid-episode, only a member that has reset for this episode can step.
    const auto d = done_.find(name);
    const bool ready = episode_boundary ||
                       (d != done_.end() && d->second.episode == episode && d->second.step >= -1);
    if (!ready)
      return Admission::kNone;
    return fits_the_tick(m.source) ? Admission::kSource : Admission::kOverLimit;
  }
  if (roles_.count(m.role))
    return Admission::kSecond;
  if ((episode_boundary || m.role == kWind) && (m.role != kWind || wind_needed_))
    return Admission::kRole;
  return Admission::kNone;
}

bool Membership::fits_the_tick(const std::string& source) const {
  if (sources_.count(source))
    return true;  // a hand-over
  // Slots are kept for the sources the campaign needs (pid always) that no
  // member serves yet, so that an extra source never crowds one out.
  std::size_t kept = 0;
  std::set<std::string> needed = needed_sources_;
  needed.insert(kPidSource);
  for (const std::string& n : needed)
    kept += n != source && !sources_.count(n);
  const std::size_t free = hydestoc_msg_kMaxSources - sources_.size();
  return needed.count(source) ? free >= 1 : free > kept;
}

bool Membership::admission_pending(std::uint32_t episode) const {
  const std::vector<std::string> on = roster();
  return std::any_of(known_.begin(), known_.end(), [&](const auto& entry) {
    const Admission a = admission(entry.first, entry.second, on, false, episode);
    return a == Admission::kSource || a == Admission::kRole;
  });
}

bool Membership::admit(bool episode_boundary, std::uint32_t episode) {
  bool changed = false;
  for (const auto& [name, m] : known_) {
    switch (admission(name, m, roster(), episode_boundary, episode)) {
      case Admission::kNone:
        break;
      case Admission::kSource: {
        const auto old = sources_.find(m.source);
        if (old != sources_.end()) {
          spdlog::info("guidance source '{}' handed over from {} to {}", m.source, old->second,
                       name);
          retired_.insert(old->second);
        } else {
          spdlog::info("guidance source '{}' served by {}", m.source, name);
        }
        sources_[m.source] = name;
        changed = true;
        break;
      }
      case Admission::kSecond:
        if (second_members_.insert(name).second) {
          spdlog::warn("{}: a second {} on rig {}, not admitted while {} serves it (one per role)",
                       name, m.role, transport_.rig(), roles_.at(m.role));
        }
        break;
      case Admission::kOverLimit:
        if (over_limit_.insert(name).second) {
          std::vector<std::string> served;
          for (const auto& [source, member] : sources_)
            served.push_back(source);
          spdlog::error(
              "{}: guidance source '{}' not admitted: a Tick carries at most {} guidance sources "
              "(served: {}; the rest kept for those the campaign needs)",
              name, m.source, hydestoc_msg_kMaxSources, joined(served));
        }
        break;
      case Admission::kRole:
        if (dropped_.erase(name))
          spdlog::info("{} readmitted as {} (it was lost, and came back)", name, m.role);
        roles_[m.role] = name;
        changed = true;
        break;
    }
  }
  for (const std::string& name : retired_)
    known_.erase(name);
  return changed;
}

bool Membership::done_by(const std::string& member, std::uint32_t episode,
                         std::int64_t step) const {
  const auto d = done_.find(member);
  // A later step done says this one is: one StepDone stands for a Tick's
  // steps, and a step's chain can start before its barrier is seen here.
  return d != done_.end() && d->second.episode == episode && d->second.step >= step;
}

std::vector<std::string> Membership::not_done(std::uint32_t episode, std::int64_t step) const {
  std::vector<std::string> out;
  for (const std::string& m : roster()) {
    if (!done_by(m, episode, step))
      out.push_back(m);
  }
  return out;
}

std::string Membership::drop_late(std::uint32_t episode, std::int64_t step,
                                  std::chrono::milliseconds waited, bool& wind_lost) {
  const std::vector<std::string> late = not_done(episode, step);
  spdlog::warn("step {} of episode {}: no StepDone from {} within {} ms", step, episode,
               joined(late), waited.count());
  auto late_in = [&](const std::string& member) {
    return std::find(late.begin(), late.end(), member) != late.end();
  };
  auto role_late = [&](const char* role) {
    const auto it = roles_.find(role);
    return it != roles_.end() && late_in(it->second);
  };
  // A lost dynamics, sensor or arbiter may come back (it was frozen, not
  // dead): announced again, it is readmitted at an episode start. A lost
  // wind stays lost, as the campaign's rows say.
  auto lose_role = [&](const char* role) {
    const std::string& member = roles_.at(role);
    if (std::string_view(role) == kWind)
      retired_.insert(member);
    else
      dropped_.insert(member);
    known_.erase(member);
    roles_.erase(role);
  };
  std::string blamed;
  if (role_late(kSensor)) {
    blamed = fmt::format("sensor ({})", roles_.at(kSensor));
    lose_role(kSensor);
  }
  bool dropped = false;
  if (role_late(kWind)) {
    spdlog::warn("dropped optional member {} (wind): the rest of the campaign has no wind",
                 roles_.at(kWind));
    lose_role(kWind);
    wind_lost = true;
    dropped = true;
  }
  if (blamed.empty() && !dropped) {
    for (auto it = sources_.begin(); it != sources_.end();) {
      if (!late_in(it->second)) {
        ++it;
        continue;
      }
      spdlog::warn("dropped guidance source '{}' ({}): the arbiter falls back", it->first,
                   it->second);
      retired_.insert(it->second);
      known_.erase(it->second);
      it = sources_.erase(it);
      dropped = true;
    }
    if (sources_.empty())
      blamed = "the last guidance source";
  }
  if (blamed.empty() && !dropped) {
    for (const char* role : {kArbiter, kDynamics}) {
      if (role_late(role)) {
        blamed = fmt::format("{} ({})", role, roles_.at(role));
        lose_role(role);
        break;
      }
    }
  }
  return blamed.empty() ? "" : "lost " + blamed;
}

}  // namespace hydestoc
