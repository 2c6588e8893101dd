#pragma once

// A paced clock's intake of its members' execution times (ExecutionTimes
// batches, bus/execution_batch.h) into its account (StepTiming::execution(),
// docs/real-time.md). The batches are taken between episodes, never at a
// step's barrier; their reader wakes the clock only while it waits for the
// last ones at the campaign's end.

#include <cstdint>
#include <string>
#include <vector>

#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/campaign/execution_account.h"
#include "components/clock/membership.h"

namespace hydestoc {

/// The label of the clock's own work in the account.
inline constexpr const char* kClockExecutionLabel = "clock";

class ExecutionCollector {
 public:
  explicit ExecutionCollector(bus::NodeRuntime& node);

  /// The account's labels of the roster's members now, and the clock's.
  static std::vector<std::string> roster_labels(const Membership& members);
  /// Takes `campaign`'s batches into `account`: only those under the name
  /// of a member admitted once, from the participant that announced it
  /// (Membership::impersonates counts the others), of a role and at most
  /// kMaxExecTimes steps.
  void take(std::uint32_t campaign, Membership& members, ExecutionAccount& account);
  dds_entity_t condition() const { return reader_.condition(); }

 private:
  bus::NodeRuntime& node_;
  bus::Reader<hydestoc_msg_ExecutionTimes> reader_;
};

}  // namespace hydestoc
