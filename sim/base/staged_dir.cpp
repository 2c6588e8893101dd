#include "sim/base/staged_dir.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <sstream>

#include "sim/base/input_error.h"

namespace hydestoc {

namespace fs = std::filesystem;

namespace {

/// Removes what an owner killed before commit() (SIGKILL) left beside
/// `final_dir`: "<final>.tmp-<pid>" and "<final>.old-<pid>" of processes
/// that are gone. A live process's (a run writing the same folder now, or
/// an unrelated process that got the pid) is left alone.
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
      if (!other.starts_with(prefix) || other.size() == prefix.size())
        continue;
      const std::string digits = other.substr(prefix.size());
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        continue;
      const pid_t pid = static_cast<pid_t>(std::stol(digits));
      if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH)
        fs::remove_all(entry.path(), error);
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
}

StagedDir::StagedDir(StagedDir&& other) noexcept
    : final_(std::move(other.final_)),
      staging_(std::move(other.staging_)),
      replace_(other.replace_),
      keep_(other.keep_),
      resumed_(other.resumed_),
      done_(other.done_) {
  other.done_ = true;
}

StagedDir::~StagedDir() {
  if (done_ || keep_)
    return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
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
