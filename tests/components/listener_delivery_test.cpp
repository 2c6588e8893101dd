// Samples handled in the receiving thread (listener_delivery.h): every
// sample reaches the handler, calls never overlap, the waitset then wakes
// only on stop, and a handler's exception reaches the waiting thread.

#include "components/bus/listener_delivery.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "components/bus/topic_traits.h"

namespace hydestoc::bus {
namespace {

constexpr std::uint32_t kRig = 230;  // no other test uses this domain

hydestoc_msg_StepDone done_at(std::int64_t step) {
  hydestoc_msg_StepDone done{};
  done.rig = kRig;
  done.step = step;
  return done;
}

// Waits (bounded) until `ready`.
template <typename F>
bool eventually(F ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!ready() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return ready();
}

// A receiving participant with its waitset, and a sending one: samples
// between them are delivered in the writing thread (the same process).
class ListenerDeliveryTest : public ::testing::Test {
 protected:
  Participant receiver{kRig};
  Participant sender{kRig};
  WaitSet waitset{receiver};
};

TEST_F(ListenerDeliveryTest, EverySampleFromTwoThreadsReachesOneCallAtATime) {
  // Two readers: Cyclone runs one reader's listener at a time, but two
  // readers' at once, from the two writing threads.
  Reader<hydestoc_msg_StepDone> first(receiver);
  Reader<hydestoc_msg_StepDone> second(receiver);
  waitset.attach(first.condition());
  waitset.attach(second.condition());
  // One writer per thread: Cyclone holds a writer while it delivers.
  Writer<hydestoc_msg_StepDone> writer(sender);
  Writer<hydestoc_msg_StepDone> other_writer(sender);

  std::atomic<int> in_call{0};
  std::atomic<bool> overlapped{false};
  std::atomic<std::int64_t> taken{0};
  ListenerDelivery delivery(waitset, [&] {
    overlapped = overlapped || in_call.fetch_add(1) != 0;
    for (Reader<hydestoc_msg_StepDone>* reader : {&first, &second}) {
      std::this_thread::yield();  // widens the window for an overlap, and a late sample
      for (const auto& t : reader->take_all())
        taken += t.valid ? 1 : 0;
    }
    in_call.fetch_sub(1);
  });
  constexpr int kEach = 2000;
  std::thread other([&] {
    for (int i = 0; i < kEach; ++i)
      other_writer.write(done_at(i));
  });
  for (int i = 0; i < kEach; ++i)
    writer.write(done_at(kEach + i));
  other.join();
  // Every sample of both readers, with no further one to wake a call.
  EXPECT_TRUE(eventually([&] { return taken == 2 * 2 * kEach; })) << taken << " taken";
  EXPECT_FALSE(overlapped);
  // The readers' conditions are off the waitset: only stop() wakes it.
  writer.write(done_at(-1));
  EXPECT_FALSE(waitset.wait(std::chrono::milliseconds(100)));
  waitset.stop();
  EXPECT_TRUE(waitset.wait(std::chrono::milliseconds(100)));
}

TEST_F(ListenerDeliveryTest, ASampleThatComesDuringACallIsTakenByThatCallGoingRoundAgain) {
  Reader<hydestoc_msg_StepDone> slow(receiver);
  Reader<hydestoc_msg_Hello> late(receiver);
  waitset.attach(slow.condition());
  waitset.attach(late.condition());
  Writer<hydestoc_msg_StepDone> done_writer(sender);
  Writer<hydestoc_msg_Hello> hello_writer(sender);

  std::atomic<bool> in_slow_call{false};
  std::atomic<int> hellos{0};
  ListenerDelivery delivery(waitset, [&] {
    hellos += static_cast<int>(late.take_all().size());
    if (!slow.take_all().empty()) {
      in_slow_call = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the Hello comes now
    }
  });
  std::thread writing([&] { done_writer.write(done_at(1)); });
  ASSERT_TRUE(eventually([&] { return in_slow_call.load(); }));
  hydestoc_msg_Hello hello{};
  hello.rig = kRig;
  hello_writer.write(hello);
  writing.join();
  // No later sample wakes a call: the one under way took it.
  EXPECT_EQ(hellos, 1);
}

TEST_F(ListenerDeliveryTest, TheHandlersExceptionStopsTheWaitsetAndIsRethrownThere) {
  Reader<hydestoc_msg_StepDone> reader(receiver);
  waitset.attach(reader.condition());
  Writer<hydestoc_msg_StepDone> writer(sender);
  ListenerDelivery delivery(waitset, [&] {
    if (!reader.take_all().empty())
      throw std::runtime_error("refused step 7");
  });
  EXPECT_NO_THROW(delivery.rethrow_failure());
  writer.write(done_at(7));
  EXPECT_TRUE(waitset.wait(std::chrono::seconds(10)));
  EXPECT_THROW(
      {
        try {
          delivery.rethrow_failure();
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "refused step 7");
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace hydestoc::bus
