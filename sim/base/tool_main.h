#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace hydestoc {

/// The frame of every executable: adds --log-level and --log-file, parses
/// the command line, sets up the process's logger, runs `body` and turns a
/// refused input (InputError) into one clear message and exit status 2, and
/// any other failure into exit status 1. Returns the exit status.
int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace hydestoc
