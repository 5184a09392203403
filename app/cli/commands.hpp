#pragma once
// The table of skewlab subcommands and the top-level dispatcher.
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::cli {

/// Runs `skewlab ARGS...` and returns the process exit code. Usage errors print one line on stderr
/// and return 2; input errors return 1. Never throws.
int runSkewlab(std::vector<std::string> args);

}  // namespace skewlab::cli
