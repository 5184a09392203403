#pragma once
#include <string>
#include <vector>

namespace skewlab::cli {

/// `skewlab world`: world matrices and basis diagnostics of every node. Returns the exit code.
int runWorldCommand(std::vector<std::string> args);

/// The help text of `skewlab world`.
std::string worldHelp();

}  // namespace skewlab::cli
