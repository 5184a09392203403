#pragma once
#include <string>
#include <vector>

namespace skewlab::cli {

/// `skewlab world`: world matrices and basis diagnostics of every node. Returns the exit code.
int runWorldCommand(std::vector<std::string> args);

}  // namespace skewlab::cli
