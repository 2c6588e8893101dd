#include "sim/base/gnuplot.h"

#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/base/staged_dir.h"

namespace hydestoc {

bool render_gnuplot(const std::filesystem::path& file, const std::string& script) {
  write_file_atomically(file, script);
  const std::string folder = file.parent_path().empty() ? "." : file.parent_path().string();
  const std::string name = file.filename().string();
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(folder.c_str()) == 0)
      ::execlp("gnuplot", "gnuplot", name.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status)) {
    spdlog::warn("{}: gnuplot could not be run", file.string());
    return false;
  }
  if (WEXITSTATUS(status) == 127) {
    spdlog::warn("{}: no gnuplot to render it (launch/deps.sh installs gnuplot-nox)",
                 file.string());
    return false;
  }
  if (WEXITSTATUS(status) != 0) {
    spdlog::warn("{}: gnuplot failed on it (exit {})", file.string(), WEXITSTATUS(status));
    return false;
  }
  return true;
}

}  // namespace hydestoc
