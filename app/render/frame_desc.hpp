#pragma once
// frame_desc: what one rendered panel shows, as plain data. The renderer draws exactly this;
// describe_scene.hpp builds it from core results. No GL, no ImGui here.
#include <skewlab/hierarchy.hpp>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace skewlab::render {

/// One node as drawn: its world matrix (from a core policy), its local rectangle, a palette slot
/// and the x/y angle as core's diagnoseBasis computed it (the renderer never recomputes it).
struct DrawNode {
  std::string name;
  glm::mat4 world{1.0f};
  Shape shape;
  int colorIndex = 0;
  float angleXYDeg = 90.0f;  // from skewlab::diagnoseBasis(world).angleXYDeg
  bool ghost = false;        // faint dashed outline only (the same node under another policy)
};

enum class CameraKind {
  topOrthographic,   // looking down -Z at the XY plane (the planar lessons)
  orbitPerspective,  // yaw/pitch orbit around a target, for 3D scenes
};

struct CameraDesc {
  CameraKind kind = CameraKind::topOrthographic;
  bool autoFrame = true;         // fit the scene's bounds (plus margin) into the panel
  float marginFraction = 0.08f;  // extra room around the bounds, per side, as a fraction of the extent
  // Used when autoFrame is false (orthographic): the world point at the panel centre and the
  // world height visible.
  glm::vec3 target{0.0f};
  float viewHeight = 10.0f;
  // Orbit camera. distance <= 0 means: choose one that fits the bounds.
  float yawDeg = -35.0f;
  float pitchDeg = 35.0f;  // above the XY plane
  float distance = 0.0f;
  float fovYDeg = 40.0f;
  bool drawZAxis = false;  // blue z arrows (off in the planar top view, where z points at the viewer)
  // When set, auto-framing fits this world box instead of the frame's own contents, so every frame
  // of an animated sequence keeps the same scale and position.
  bool fixedFramingBox = false;
  glm::vec3 framingMin{0.0f};
  glm::vec3 framingMax{0.0f};
};

/// One panel: the nodes, a caption line, optional monospace lines (matrices, formulas), a camera.
/// Text too wide for the panel is fitted by render/text_layout.hpp's rules: smaller down to a
/// minimum size, then the compact lines, then wrapped; lines the height cannot hold are left out.
struct FrameDesc {
  std::vector<DrawNode> nodes;
  std::string caption;
  std::vector<std::string> panelLines;
  std::vector<std::string> compactPanelLines;  // empty, or a shorter form of each panel line
  int emphasisedPanelLine = -1;                // the line left out last (e.g. the selected node's)
  CameraDesc camera;
};

/// A rectangle of the framebuffer in pixels, origin at the TOP-left (like ImGui and PNG rows).
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// The framebuffer height every size is given for (line widths, margins, fonts, the ImGui style):
/// a frame H lines high draws them H / kReferenceHeight times as large.
inline constexpr float kReferenceHeight = 720.0f;

/// The whole framebuffer being drawn into; sizes scale with height / kReferenceHeight.
struct FramebufferSize {
  int width = 0;
  int height = 0;
};

}  // namespace skewlab::render
