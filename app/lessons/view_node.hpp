#pragma once
// view_node: what the lessons' describeView functions share: a drawn node with core's skew
// angle and the caption separator. It does NOT draw (render::Renderer does).
#include "text/number_format.hpp"
#include "render/describe_scene.hpp"

#include <skewlab/diagnostics.hpp>

#include <string>

namespace skewlab::lessons {

/// A node of the central view: its world matrix, shape, colour index and core's xy angle.
inline render::DrawNode viewNode(const std::string& name, const Mat4<float>& world, Shape shape, int color, bool ghost) {
  return {name, world, shape, color, diagnoseBasis(world).angleXYDeg, ghost};
}

inline constexpr const char* kViewDot = "  \xC2\xB7  ";  // between a caption's parts

}  // namespace skewlab::lessons
