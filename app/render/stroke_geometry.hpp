#pragma once
// stroke_geometry: screen-space triangle geometry for thick lines, arrows, discs and polygons.
//
// It does: turn pixel-space polylines into mitred quads of a set pixel width (the core profile has
// no wide lines), keep painter's order across the two passes (fill, lines), carry a per-vertex
// distance along the line so the lines shader can dash it.
// It does NOT: project world points (camera.hpp), or touch GL (renderer.cpp uploads the result).
#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace skewlab::render {

/// Vertex of the fill pass (shaders/fill.*): panel pixel position and colour.
struct FillVertex {
  glm::vec2 position;
  glm::vec4 color;
};

/// Vertex of the line pass (shaders/lines.*): adds the distance along the line and the dash
/// length in pixels (0 = solid).
struct LineVertex {
  glm::vec2 position;
  glm::vec4 color;
  glm::vec2 dash;  // x: distance along the polyline, y: dash length
};

enum class Pass { fill, lines };

/// A run of consecutive triangles of one pass.
struct DrawRun {
  Pass pass;
  int first;
  int count;
};

/// Geometry for one panel in painter's order.
class StrokeGeometry {
 public:
  /// A thick polyline with mitred joins (miter limit 3) and butt ends; dashPx > 0 dashes it.
  void polyline(std::span<const glm::vec2> points, bool closed, float widthPx, const glm::vec4& color,
                float dashPx = 0.0f);
  void segment(glm::vec2 a, glm::vec2 b, float widthPx, const glm::vec4& color, float dashPx = 0.0f);
  /// A convex polygon, filled (triangle fan).
  void convexPolygon(std::span<const glm::vec2> points, const glm::vec4& color);
  /// A fan from `centre` over `rim` (e.g. an angle wedge); rim need not be convex around centre.
  void fan(glm::vec2 centre, std::span<const glm::vec2> rim, const glm::vec4& color);
  void disc(glm::vec2 centre, float radiusPx, const glm::vec4& color);
  /// A shaft plus a triangular head whose tip is exactly at `tip`.
  void arrow(glm::vec2 from, glm::vec2 tip, float shaftWidthPx, float headLengthPx, float headWidthPx,
             const glm::vec4& color);

  const std::vector<FillVertex>& fillVertices() const { return fill_; }
  const std::vector<LineVertex>& lineVertices() const { return lines_; }
  const std::vector<DrawRun>& runs() const { return runs_; }
  void clear();

 private:
  void extendRun(Pass pass, int added);
  void fillTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const glm::vec4& color);

  std::vector<FillVertex> fill_;
  std::vector<LineVertex> lines_;
  std::vector<DrawRun> runs_;
  std::vector<glm::vec2> scratch_;
  std::vector<glm::vec2> offsets_;  // polyline(): per-vertex miter offsets, kept to avoid reallocating
};

}  // namespace skewlab::render
