#include "components/bus/execution_batch.h"

#include <algorithm>
#include <limits>

#include "components/bus/convert.h"

namespace hydestoc::bus {

ExecutionBatch::ExecutionBatch(const Participant& participant, const std::string& member,
                               const std::string& role, const std::string& source)
    : writer_(participant) {
  batch_.rig = participant.rig();
  copy_text(batch_.member, member);
  copy_text(batch_.role, role);
  copy_text(batch_.source, source);
}

void ExecutionBatch::add(std::uint32_t campaign, std::uint32_t episode, std::int64_t step,
                         Clock::duration took) {
  last_add_ = Clock::now();
  const bool follows = batch_.campaign == campaign && batch_.episode == episode &&
                       step == batch_.first_step + static_cast<std::int64_t>(batch_.count);
  if (batch_.count == hydestoc_msg_kMaxExecTimes || (batch_.count > 0 && !follows))
    send_all();
  if (batch_.count == 0) {
    batch_.campaign = campaign;
    batch_.episode = episode;
    batch_.first_step = step;
  }
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(took).count();
  batch_.exec_ns[batch_.count++] = static_cast<std::uint32_t>(
      std::clamp<std::int64_t>(ns, 0, std::numeric_limits<std::uint32_t>::max()));
}

void ExecutionBatch::send_full() {
  if (batch_.count == hydestoc_msg_kMaxExecTimes)
    send_all();
}

void ExecutionBatch::send_all() {
  if (batch_.count == 0)
    return;
  writer_.write(batch_);
  batch_.count = 0;
}

void ExecutionBatch::send_if_idle() {
  if (batch_.count > 0 && Clock::now() - last_add_ >= kIdle)
    send_all();
}

}  // namespace hydestoc::bus
