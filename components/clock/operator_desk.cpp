#include "components/clock/operator_desk.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "components/bus/convert.h"
#include "sim/base/input_error.h"

namespace hydestoc {

using bus::copy_text;

OperatorDesk::OperatorDesk(bus::NodeRuntime& node)
    : node_(node), control_reader_(node.participant()), ack_writer_(node.participant()) {
  node_.waitset().attach(control_reader_.condition());
}

void OperatorDesk::answer(const std::function<std::string(const ArbiterChange&)>& refusal,
                          ChangeSchedule& schedule, std::uint32_t episode, std::int64_t next_step) {
  for (const auto& c : control_reader_.take_all()) {
    if (!c.valid || c.sample.rig != node_.rig())
      continue;
    const hydestoc_msg_Control& req = c.sample;
    if (const auto it = answered_.find(req.request); it != answered_.end()) {
      ack_writer_.write(it->second);  // a resend: the same answer, scheduled once
      continue;
    }
    hydestoc_msg_ControlAck ack{};
    ack.rig = node_.rig();
    ack.request = req.request;
    ArbiterChange change;
    std::string message;
    try {
      change = bus::from_msg(req.change);
      message = refusal(change);
    } catch (const InputError& e) {
      message = fmt::format("refused: {}", e.what());
    }
    if (message.empty()) {
      ack.accepted = true;
      if (req.every_episode && req.at_step >= 0) {
        schedule.add_every_episode(req.at_step, change);
        message = fmt::format("scheduled at step {} of every episode", req.at_step);
      } else if (req.from_episode >= 0) {
        schedule.add_from(static_cast<std::uint32_t>(req.from_episode), 0, change);
        message = fmt::format("scheduled from episode {} on", req.from_episode);
      } else {
        const std::int64_t at = std::max<std::int64_t>(req.at_step, next_step);
        schedule.add_from(episode, at, change);
        message = fmt::format("applies at episode {} step {}, and from then on", episode, at);
      }
    }
    copy_text(ack.message, message);
    answered_[req.request] = ack;
    ack_writer_.write(ack);
    spdlog::info("operator request {}: {}", req.request, message);
  }
}

}  // namespace hydestoc
