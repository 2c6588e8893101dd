#include "sim/base/gnuplot.h"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/base/staged_dir.h"

namespace hydestoc {

bool render_gnuplot(const std::filesystem::path& file, const std::string& script) {
  write_file_atomically(file, script);
  const std::string folder = file.parent_path().empty() ? "." : file.parent_path().string();
  const std::string name = file.filename().string();
  // gnuplot's own warnings go to the log, not to the tool's console.
  const std::filesystem::path messages = file.string() + ".messages";
  const pid_t child = ::fork();
  if (child == 0) {
    const int err = ::open(messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0)
      ::dup2(err, STDERR_FILENO);
    if (::chdir(folder.c_str()) == 0)
      ::execlp("gnuplot", "gnuplot", name.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  const auto said = [&messages] {
    std::error_code ec;
    std::string text = std::filesystem::exists(messages, ec) ? read_file(messages) : "";
    std::filesystem::remove(messages, ec);
    while (!text.empty() && text.back() == '\n')
      text.pop_back();
    return text;
  };
  if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status)) {
    spdlog::warn("{}: gnuplot could not be run {}", file.string(), said());
    return false;
  }
  const std::string text = said();
  if (WEXITSTATUS(status) == 127) {
    spdlog::warn("{}: no gnuplot to render it (launch/deps.sh installs gnuplot-nox)",
                 file.string());
    return false;
  }
  if (WEXITSTATUS(status) != 0) {
    spdlog::warn("{}: gnuplot failed on it (exit {}): {}", file.string(), WEXITSTATUS(status),
                 text);
    return false;
  }
  if (!text.empty())
    spdlog::debug("{}: gnuplot says: {}", file.string(), text);
  return true;
}

}  // namespace hydestoc
