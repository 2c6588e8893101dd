#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace hydestoc {

/// The frame of every executable: adds --log-level and --log-file, parses
/// the command line, sets up the process's logger, runs `body` and turns a
/// refused input (InputError) into one clear message and exit status 2, and
/// any other failure into exit status 1. Returns the exit status.
int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// Adds an option of comma-separated values, its help saying so.
template <typename T>
CLI::Option* add_list_option(CLI::App& app, const std::string& name, std::vector<T>& values,
                             const std::string& help) {
  return app.add_option(name, values, help + ", comma-separated")->delimiter(',');
}

/// "VERSION (BUILD)": the project's version and the build (compiler, type,
/// instruction set), as --version prints them.
std::string hydestoc_version();

/// The command line as it bears on what a tool makes, for the record in its
/// output (a policy's trained_by, a gains file's header): `tool` and the
/// arguments, without where the output goes and how (--out DIR, --out=DIR,
/// --replace, --resume), so two runs of it record the same.
std::string recorded_command(const std::string& tool, int argc, char** argv);

}  // namespace hydestoc
