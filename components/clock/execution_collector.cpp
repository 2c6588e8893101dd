#include "components/clock/execution_collector.h"

#include <spdlog/spdlog.h>

#include "components/bus/roles.h"

namespace hydestoc {
namespace {

/// "guidance:pid" for a guidance source, the role for the others; "" for
/// no role a member has.
std::string label_of(const std::string& role, const std::string& source) {
  if (role == bus::kGuidanceRole)
    return source.empty() ? "" : fmt::format("{}:{}", role, source);
  for (const char* r : {bus::kDynamicsRole, bus::kSensorRole, bus::kWindRole, bus::kArbiterRole}) {
    if (role == r)
      return role;
  }
  return "";
}

}  // namespace

ExecutionCollector::ExecutionCollector(bus::NodeRuntime& node)
    : node_(node), reader_(node.participant()) {}

std::vector<std::string> ExecutionCollector::roster_labels(const Membership& members) {
  std::vector<std::string> labels;
  for (const char* role :
       {bus::kDynamicsRole, bus::kSensorRole, bus::kWindRole, bus::kArbiterRole}) {
    if (members.member_of(role))
      labels.push_back(role);
  }
  for (const auto& [source, member] : members.sources())
    labels.push_back(label_of(bus::kGuidanceRole, source));
  labels.push_back(kClockExecutionLabel);
  return labels;
}

void ExecutionCollector::take(std::uint32_t campaign, Membership& members,
                              ExecutionAccount& account) {
  for (const auto& t : reader_.take_all()) {
    const hydestoc_msg_ExecutionTimes& b = t.sample;
    if (!t.valid || b.rig != node_.rig() || b.campaign != campaign ||
        !members.admitted_once(b.member) ||
        members.impersonates(reader_.writer_participant(t.writer), b.member, "execution times"))
      continue;
    const std::string label = label_of(b.role, b.source);
    if (label.empty() || b.count > hydestoc_msg_kMaxExecTimes || b.first_step < 0) {
      spdlog::warn("refused execution times from {}: role '{}', {} steps from step {}", b.member,
                   b.role, b.count, b.first_step);
      continue;
    }
    for (std::uint32_t i = 0; i < b.count; ++i)
      account.add(label, b.episode, b.first_step + i, static_cast<double>(b.exec_ns[i]) / 1000.0);
  }
}

}  // namespace hydestoc
