#pragma once

// The input side of a member whose step needs one sample of one topic from
// one role (the sensor's and the wind's state, a guidance source's
// measurement): read, checked (convert.h's usable) and kept by step.

#include <functional>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/step_cache.h"

namespace hydestoc::bus {

/// Not copyable or movable: the handlers it makes refer to it.
template <typename In>
class OneInput {
 public:
  /// Reads In on `node`'s rig (its reader on the node's waitset), each
  /// step's sample taken from the member of `from_role`.
  OneInput(NodeRuntime& node, const char* from_role)
      : node_(node), reader_(node.participant()), from_role_(from_role) {
    node.waitset().attach(reader_.condition());
  }
  OneInput(const OneInput&) = delete;
  OneInput& operator=(const OneInput&) = delete;

  /// The member's handlers: `reset` at each episode start, `step` once the
  /// step's sample is there (waiting until it is).
  LockstepMember::Handlers handlers(
      std::function<void(const hydestoc_msg_EpisodeStart&)> reset,
      std::function<StepStatus(const hydestoc_msg_Tick&, const In&)> step) {
    LockstepMember::Handlers h;
    h.drain = [this](bool /*acting: cached either way*/) {
      samples_.take_from(reader_, node_.rig(), step_key<In>,
                         [](const auto& m) { return usable(m); });
    };
    h.reset = [this, reset](const hydestoc_msg_EpisodeStart& e) {
      samples_.start_episode(e.campaign, e.episode);
      reset(e);
    };
    h.step = [this, step](const hydestoc_msg_Tick& t, const RosterSenders& senders) {
      const In* in = samples_.find(step_key(t), senders.of_role(from_role_));
      return in ? step(t, *in) : StepStatus::kWaiting;
    };
    h.foreign = [this] { return samples_.foreign(); };
    return h;
  }

 private:
  NodeRuntime& node_;
  Reader<In> reader_;
  StepCache<In> samples_;
  const char* from_role_;
};

}  // namespace hydestoc::bus
