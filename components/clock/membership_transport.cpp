#include "components/clock/membership_transport.h"

namespace hydestoc {
namespace {

template <typename T>
std::vector<Heard<T>> heard(bus::Reader<T>& reader) {
  std::vector<Heard<T>> out;
  for (const auto& t : reader.take_all()) {
    if (t.valid)
      out.push_back({t.sample, reader.writer_participant(t.writer)});
  }
  return out;
}

}  // namespace

DdsMembershipTransport::DdsMembershipTransport(bus::NodeRuntime& node)
    : node_(node),
      roster_writer_(node.participant()),
      hello_reader_(node.participant()),
      done_reader_(node.participant()) {
  node_.waitset().attach(hello_reader_.condition());
  node_.waitset().attach(done_reader_.condition());
}

std::vector<Heard<hydestoc_msg_Hello>> DdsMembershipTransport::take_hellos() {
  return heard(hello_reader_);
}

std::vector<Heard<hydestoc_msg_StepDone>> DdsMembershipTransport::take_done() {
  return heard(done_reader_);
}

}  // namespace hydestoc
