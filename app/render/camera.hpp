#pragma once
// camera: turns a CameraDesc plus the scene's bounds into a world -> panel-pixel mapping.
// It does: auto-framing (fit bounds with margin), top orthographic and orbit perspective views.
// It does NOT: handle input (the GUI edits CameraDesc), or touch GL.
#include "render/frame_desc.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace skewlab::render {

/// An axis-aligned world box; empty until a point is added.
struct WorldBounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;

  void add(const glm::vec3& p);
  void add(const WorldBounds& other);
};

/// World bounds of what a frame draws: rectangle corners, origins and basis-arrow tips.
WorldBounds frameBounds(const FrameDesc& frame);

/// A resolved camera for one plot rectangle (panel-local pixels, y down).
struct ResolvedCamera {
  glm::mat4 viewProjection{1.0f};
  Viewport plot;                // where NDC [-1,1]^2 lands, panel-local pixels
  bool orthographic = true;
  float pixelsPerWorldUnit = 1.0f;  // at the target (exact everywhere for orthographic)
  glm::vec3 target{0.0f};

  /// Panel-local pixel position of a world point; nullopt if behind the camera.
  std::optional<glm::vec2> toPixel(const glm::vec3& world) const;
};

/// Resolves `camera` for a plot rectangle, fitting `bounds` when camera.autoFrame.
/// `marginPx` keeps labels near the bounds inside the plot.
ResolvedCamera resolveCamera(const CameraDesc& camera, const WorldBounds& bounds, Viewport plot, float marginPx);

}  // namespace skewlab::render
