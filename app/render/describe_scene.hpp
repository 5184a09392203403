#pragma once
// describe_scene: turns core results (a hierarchy and its world matrices under a policy) into a
// FrameDesc. Every number it puts on screen comes from core: angles from skewlab::diagnoseBasis,
// matrix entries straight from the world matrices.
// It does NOT evaluate policies itself (the caller passes the world matrices) or touch GL.
#include "render/frame_desc.hpp"

#include <skewlab/hierarchy.hpp>
#include <skewlab/policy.hpp>

#include <optional>
#include <string>

namespace skewlab::render {

struct SceneDescription {
  std::string sceneName;      // e.g. "abc"
  std::string policyName;     // e.g. "chain"
  std::string parameterText;  // e.g. "B rotation z = 38\xC2\xB0" (empty: none)
  /// World matrices of the same hierarchy under another policy, drawn as dashed ghosts.
  const WorldMatrices<float>* ghostWorld = nullptr;
  std::string ghostPolicyName;  // for the caption
  bool matricesPanel = true;    // one monospace line per node: basis columns, angle, det
  CameraDesc camera;
};

/// A panel for `h` evaluated to `world` (world.world.size() must equal h.size()). With
/// matricesPanel, panelLines[i] and compactPanelLines[i] are node i's.
FrameDesc describeScene(const Hierarchy& h, const WorldMatrices<float>& world, const SceneDescription& description);

}  // namespace skewlab::render
