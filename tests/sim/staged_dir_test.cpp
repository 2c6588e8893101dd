// The staged output folder: a run killed before its commit leaves a staging
// folder that the next run of the same output removes; a live process's is
// left alone.

#include "sim/base/staged_dir.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/test_support.h"

namespace hydestoc {
namespace {

/// The pid of a process that has ended.
pid_t ended_pid() {
  const pid_t child = ::fork();
  if (child == 0)
    ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(StagedDir, TheNextRunRemovesWhatAKilledRunLeftAndSparesALiveOne) {
  const std::filesystem::path dir = testing::temp_dir("staged");
  const std::filesystem::path out = dir / "run";
  const std::filesystem::path dead = dir / fmt::format("run.tmp-{}", ended_pid());
  const std::filesystem::path dead_old = dir / fmt::format("run.old-{}", ended_pid());
  const std::filesystem::path live = dir / fmt::format("run.tmp-{}", ::getppid());
  const std::filesystem::path other = dir / fmt::format("runs.tmp-{}", ended_pid());
  for (const auto& d : {dead, dead_old, live, other})
    std::filesystem::create_directories(d);
  StagedDir staged(out, false);
  write_file_atomically(staged.path() / "a.txt", "a");
  staged.commit();
  EXPECT_TRUE(std::filesystem::exists(out / "a.txt"));
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_FALSE(std::filesystem::exists(dead_old));
  EXPECT_TRUE(std::filesystem::exists(live));   // its process may still be writing
  EXPECT_TRUE(std::filesystem::exists(other));  // another output's
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
