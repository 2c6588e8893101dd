// The staged output folder: a run killed before its commit leaves a staging
// folder that the next run of the same output removes; a live owner's is
// left alone. A live owner is told by the lock it holds, not by the pid in
// the folder's name (pids are reused).

#include "sim/base/staged_dir.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

/// A child process that owns a StagedDir of `out` until it is killed.
class StagingChild {
 public:
  StagingChild(const std::filesystem::path& out, StagedDir::Staging staging) {
    int ready[2];
    EXPECT_EQ(::pipe(ready), 0);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(ready[0]);
      StagedDir staged(out, false, staging);
      const char byte = 1;
      if (::write(ready[1], &byte, 1) != 1)
        ::_exit(1);
      ::pause();  // until killed: no destructor, no commit
      ::_exit(0);
    }
    ::close(ready[1]);
    char byte = 0;
    EXPECT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
  }
  ~StagingChild() { kill(); }
  pid_t pid() const { return pid_; }
  void kill() {
    if (pid_ <= 0)
      return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

TEST(StagedDir, TheNextRunRemovesWhatAKilledRunLeftAndSparesALiveOne) {
  const std::filesystem::path dir = testing::temp_dir("staged");
  const std::filesystem::path out = dir / "run";
  StagingChild live(out, StagedDir::Staging::kFresh);
  const std::filesystem::path live_staging = dir / fmt::format("run.tmp-{}", live.pid());
  StagingChild killed(out, StagedDir::Staging::kFresh);
  const std::filesystem::path killed_staging = dir / fmt::format("run.tmp-{}", killed.pid());
  killed.kill();
  // A folder named after a live process that holds no lock (its pid reused
  // by an unrelated process) and another output's.
  const std::filesystem::path reused = dir / fmt::format("run.old-{}", ::getppid());
  const std::filesystem::path other = dir / "runs.tmp-1";
  for (const auto& d : {reused, other})
    std::filesystem::create_directories(d);
  ASSERT_TRUE(std::filesystem::exists(killed_staging));
  ASSERT_TRUE(std::filesystem::exists(live_staging));  // the killed child's start spared it

  StagedDir staged(out, false);
  write_file_atomically(staged.path() / "a.txt", "a");
  staged.commit();
  EXPECT_TRUE(std::filesystem::exists(out / "a.txt"));
  EXPECT_FALSE(std::filesystem::exists(killed_staging));
  EXPECT_FALSE(std::filesystem::exists(reused));
  EXPECT_TRUE(std::filesystem::exists(live_staging));  // its owner may still be writing
  EXPECT_TRUE(std::filesystem::exists(other));
  live.kill();
  std::filesystem::remove_all(dir);
}

TEST(StagedDir, AResumableFolderALiveOwnerHoldsIsRefusedAndFreedWhenItDies) {
  const std::filesystem::path dir = testing::temp_dir("staged-partial");
  const std::filesystem::path out = dir / "train";
  StagingChild owner(out, StagedDir::Staging::kResumable);
  EXPECT_THROW(StagedDir(out, false, StagedDir::Staging::kResumable), InputError);
  owner.kill();
  StagedDir resumed(out, false, StagedDir::Staging::kResumable);
  EXPECT_TRUE(resumed.resumed());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
