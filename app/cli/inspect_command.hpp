#pragma once
#include <string>
#include <vector>

namespace skewlab::cli {

/// The exit code of `skewlab inspect --max-skew DEG` when a node's skew exceeds DEG: a lint result
/// for asset pipelines and CI, apart from usage (2) and input (1) errors.
inline constexpr int kExitSkewAboveLimit = 3;

/// `skewlab inspect FILE.gltf|.glb`: every node's world axes, skew and determinant sign under glTF's
/// chain and under a policy; the nodes that shear and why. Returns the exit code.
int runInspectCommand(std::vector<std::string> args);

}  // namespace skewlab::cli
