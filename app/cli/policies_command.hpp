#pragma once
// `skewlab policies`: the policy catalogue (engine, setting, formula, source) and, for a scene,
// which policies give the same world matrices there. It does NOT draw anything.
#include <string>
#include <vector>

namespace skewlab::cli {

/// `skewlab policies [--scene S] [--json]`. Returns the exit code.
int runPoliciesCommand(std::vector<std::string> args);

}  // namespace skewlab::cli
