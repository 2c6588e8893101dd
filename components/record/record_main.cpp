// hydestoc-record: records every topic of a running rig into a bag (ROS 2
// Humble's rosbag2 sqlite3 layout, bag.h), until SIGINT or SIGTERM; then it
// takes what is still arriving (until 0.3 s pass without a sample, at most
// 5 s) and writes the bag, which appears complete or not at all.
//   hydestoc-record --rig 3 --out BAG [--ready-file FILE]
// Start it before the campaign: the stepped topics keep their last 16
// samples per key for a late reader, the others none.

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "components/bus/node_runtime.h"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Records every topic of a running rig into a bag (rosbag2's sqlite3 layout).",
               "hydestoc-record");
  std::uint32_t rig = 0;
  std::string out, ready_file;
  app.add_option("--rig", rig, "rig id, 0..230")->check(CLI::Range(0, 230))->required();
  app.add_option("--out", out, "the bag's folder (must not exist)")->required();
  app.add_option("--ready-file", ready_file,
                 "written once the readers are up (a script waits for it)");
  return run_tool(app, argc, argv, [&] {
    StagedDir staged(out, false);
    const std::string name = std::filesystem::path(out).lexically_normal().filename().string();
    if (name.empty() || name == "." || name == "..")
      throw InputError(fmt::format("--out: '{}' names no folder", out));
    record::BagWriter bag(staged.path(), name, record::rig_bag_topics());
    bus::NodeRuntime node(rig);
    record::RigRecorder recorder(node.participant(), bag);
    recorder.attach(node.waitset());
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
