#pragma once

#include <filesystem>
#include <string>

namespace hydestoc {

/// An output folder that appears complete or not at all.
///
/// Everything is written under "<final>.tmp-<pid>" and renamed to <final> by
/// commit(). An existing <final> is refused unless `replace` is set, in which
/// case it is swapped out only at commit. If the owner is destroyed without
/// commit() (an error, an exception), the staging folder is removed and any
/// earlier <final> is left as it was. The owner holds its staging folder
/// locked (flock) until commit() or its end, so a staging folder left by an
/// owner that was killed (SIGKILL: no destructor ran) is told by its free
/// lock, and the next owner of the same <final> removes it. Move-only.
///
/// A resumable one is staged under "<final>.partial" instead, which is kept
/// when its owner ends without commit() (so work can go on from it) and
/// reopened, contents and all, by the next owner (see resumed()); one that a
/// live owner holds is refused (InputError).
class StagedDir {
 public:
  enum class Staging { kFresh, kResumable };

  StagedDir(std::filesystem::path final_dir, bool replace, Staging staging = Staging::kFresh);
  ~StagedDir();
  StagedDir(StagedDir&&) noexcept;
  StagedDir& operator=(StagedDir&&) = delete;
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Where to write now (the staging folder).
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Whether a resumable staging folder was there already.
  bool resumed() const { return resumed_; }
  void commit();

 private:
  void unlock();

  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool replace_ = false;
  bool keep_ = false;
  bool resumed_ = false;
  bool done_ = false;
  int lock_fd_ = -1;  ///< holds the staging folder's flock
};

/// Writes `content` to `file` through a temporary sibling and a rename, so a
/// reader never sees half a file.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// The bytes of `file`; a file that cannot be read is refused (InputError
/// naming it).
std::string read_file(const std::filesystem::path& file);

}  // namespace hydestoc
