// hydestoc-record: records every topic of a running rig into a bag (ROS 2
// Humble's rosbag2 sqlite3 layout, bag.h), until SIGINT or SIGTERM; then it
// takes what is still arriving (until 0.3 s pass without a sample, at most
// 5 s) and writes the bag, which appears complete or not at all.
//   hydestoc-record --rig 3 --out BAG [--ready-file FILE]
// Start it before the campaign: the transient-local topics (membership, the
// clock's and the stepped ones) keep for a late reader only their last
// sample per key (per writer under ROS names: Cyclone keeps
// durability_service's depth, 1), the volatile ones (step reports,
// results, the operator's) none. With --wait-members N it is
// ready (--ready-file) only once it has matched the announcement and step
// report writers of N members, so it hears a campaign started then whole.

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/record/rig_recorder.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;  // NOLINT: a tool's main

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Takes until `quiet` passes without a sample, or `most` in all.
std::uint64_t drain(record::RigRecorder& recorder, milliseconds quiet, milliseconds most) {
  std::uint64_t taken = 0;
  const auto end = Clock::now() + most;
  auto last = Clock::now();
  while (Clock::now() < end && Clock::now() - last < quiet) {
    std::this_thread::sleep_for(milliseconds(20));
    if (const std::size_t n = recorder.take_all(); n > 0) {
      taken += n;
      last = Clock::now();
    }
  }
  return taken;
}

// Waits until the announcement and step-report readers have each matched
// `members` writers (taking what arrives meanwhile); false after 30 s.
bool wait_for_members(bus::NodeRuntime& node, record::RigRecorder& recorder,
                      std::uint32_t members) {
  const auto end = Clock::now() + std::chrono::seconds(30);
  for (;;) {
    const std::uint32_t heard = recorder.members_matched();
    if (heard >= members)
      return true;
    if (Clock::now() >= end || node.stop().requested()) {
      spdlog::error("rig {}: the writers of {} of {} members matched within 30 s", node.rig(),
                    heard, members);
      return false;
    }
    std::this_thread::sleep_for(milliseconds(50));
    recorder.take_all();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Records every topic of a running rig into a bag (rosbag2's sqlite3 layout).",
               "hydestoc-record");
  std::uint32_t rig = 0;
  std::string out, ready_file;
  std::uint32_t wait_members = 0;
  app.add_option("--rig", rig, "rig id, 0..230")->check(CLI::Range(0, 230))->required();
  app.add_option("--out", out, "the bag's folder (must not exist)")->required();
  app.add_option("--ready-file", ready_file, "written once recording (a script waits for it)");
  app.add_option("--wait-members", wait_members,
                 "be ready only once the writers of this many members are matched (30 s at most)");
  return run_tool(app, argc, argv, [&] {
    std::filesystem::path final_dir = std::filesystem::path(out).lexically_normal();
    if (final_dir.filename().empty())  // "bag/"
      final_dir = final_dir.parent_path();
    const std::string name = final_dir.filename().string();
    if (name.empty() || name == "." || name == "..")
      throw InputError(fmt::format("--out: '{}' names no folder", out));
    StagedDir staged(final_dir, false);
    record::BagWriter bag(staged.path(), name, record::rig_bag_topics());
    bus::NodeRuntime node(rig);
    record::RigRecorder recorder(node.participant(), bag);
    recorder.attach(node.waitset());
    if (!wait_for_members(node, recorder, wait_members))
      return 1;
    if (!ready_file.empty())
      write_file_atomically(ready_file, "recording\n");
    spdlog::info("rig {}: recording into {}", rig, out);
    auto report = Clock::now();
    const auto started = report;
    while (!node.stop().requested()) {
      node.waitset().wait(milliseconds(500));
      recorder.take_all();
      if (Clock::now() - report > std::chrono::seconds(5)) {
        report = Clock::now();
        const double s = std::chrono::duration<double>(report - started).count();
        spdlog::info("rig {}: {} messages in {:.0f} s ({:.0f}/s)", rig, bag.message_count(), s,
                     static_cast<double>(bag.message_count()) / s);
      }
    }
    drain(recorder, milliseconds(300), milliseconds(5000));
    bag.finish();
    staged.commit();
    spdlog::info("rig {}: {} messages recorded into {}", rig, bag.message_count(), out);
    return 0;
  });
}
