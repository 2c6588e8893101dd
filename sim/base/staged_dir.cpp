#include "sim/base/staged_dir.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <utility>

#include "sim/base/input_error.h"

namespace hydestoc {

namespace fs = std::filesystem;

namespace {

/// An exclusive lock on `folder` (flock on the folder itself, so it follows
/// the folder through a rename); -1 when another open file holds it or the
/// folder cannot be opened. The kernel drops it when its holder dies.
int try_lock_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// Removes what an owner killed before commit() (SIGKILL) left beside
/// `final_dir`: "<final>.tmp-<pid>" and "<final>.old-<pid>" that no live
/// owner holds locked. The lock, not the pid in the name, tells: a pid can
/// be reused by an unrelated process.
void remove_stale_staging(const fs::path& final_dir) {
  const fs::path parent = final_dir.has_parent_path() ? final_dir.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(parent, error))
    return;
  const std::string name = final_dir.filename().string();
  for (const auto& entry : fs::directory_iterator(parent, error)) {
    const std::string other = entry.path().filename().string();
    for (const char* kind : {".tmp-", ".old-"}) {
      const std::string prefix = name + kind;
      if (!other.starts_with(prefix) || other.size() == prefix.size() ||
          other.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
        continue;
      const int fd = try_lock_folder(entry.path());
      if (fd < 0)
        continue;
      fs::remove_all(entry.path(), error);
      ::close(fd);
    }
  }
}

}  // namespace

StagedDir::StagedDir(fs::path final_dir, bool replace, Staging staging)
    : final_(std::move(final_dir)), replace_(replace), keep_(staging == Staging::kResumable) {
  if (final_.empty())
    throw InputError("--out: expected a folder name, got an empty one");
  if (fs::exists(final_) && !replace_) {
    throw InputError(fmt::format(
        "{}: the output folder exists already; choose another or pass --replace", final_.string()));
  }
  if (fs::exists(final_) && !fs::is_directory(final_)) {
    throw InputError(fmt::format("{}: exists and is not a folder", final_.string()));
  }
  staging_ = final_;
  staging_ += keep_ ? std::string(".partial") : fmt::format(".tmp-{}", ::getpid());
  remove_stale_staging(final_);
  std::error_code error;
  resumed_ = keep_ && fs::is_directory(staging_);
  if (!keep_)
    fs::remove_all(staging_, error);
  fs::create_directories(staging_, error);
  if (error) {
    throw InputError(
        fmt::format("{}: cannot create the output folder: {}", staging_.string(), error.message()));
  }
  lock_fd_ = try_lock_folder(staging_);
  if (lock_fd_ < 0) {
    throw InputError(
        fmt::format("{}: another process is writing this folder now", staging_.string()));
  }
}

StagedDir::StagedDir(StagedDir&& other) noexcept
    : final_(std::move(other.final_)),
      staging_(std::move(other.staging_)),
      replace_(other.replace_),
      keep_(other.keep_),
      resumed_(other.resumed_),
      done_(other.done_),
      lock_fd_(std::exchange(other.lock_fd_, -1)) {
  other.done_ = true;
}

void StagedDir::unlock() {
  if (lock_fd_ >= 0)
    ::close(lock_fd_);
  lock_fd_ = -1;
}

StagedDir::~StagedDir() {
  if (!done_ && !keep_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
  unlock();
}

void StagedDir::commit() {
  fs::path old = final_;
  old += fmt::format(".old-{}", ::getpid());
  const bool had_old = fs::exists(final_);
  if (had_old)
    fs::rename(final_, old);
  fs::rename(staging_, final_);
  if (had_old)
    fs::remove_all(old);
  done_ = true;
  unlock();
}

void write_file_atomically(const fs::path& file, const std::string& content) {
  fs::path temp = file;
  temp += fmt::format(".tmp-{}", ::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out)
      throw std::runtime_error(fmt::format("{}: write failed", temp.string()));
  }
  fs::rename(temp, file);
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: cannot open the file", file.string()));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad())
    throw InputError(fmt::format("{}: read failed", file.string()));
  return bytes.str();
}

}  // namespace hydestoc
