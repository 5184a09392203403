#pragma once
#include <string>
#include <vector>

namespace skewlab::cli {

/// `skewlab decompose`: M = T F R U K Uᵀ of one matrix, each factor labelled. Returns the exit code.
int runDecomposeCommand(std::vector<std::string> args);

}  // namespace skewlab::cli
