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
/// earlier <final> is left as it was. Move-only.
class StagedDir {
 public:
  StagedDir(std::filesystem::path final_dir, bool replace);
  ~StagedDir();
  StagedDir(StagedDir&&) noexcept;
  StagedDir& operator=(StagedDir&&) = delete;
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Where to write now (the staging folder).
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool replace_ = false;
  bool done_ = false;
};

/// Writes `content` to `file` through a temporary sibling and a rename, so a
/// reader never sees half a file.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

}  // namespace hydestoc
