// stroke_geometry: thick mitred polylines, arrows, discs and fans as triangles, in panel pixels.
#include "render/stroke_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace skewlab::render {

namespace {
constexpr float kMiterLimit = 3.0f;
glm::vec2 perpendicular(glm::vec2 d) { return {-d.y, d.x}; }
}  // namespace

void StrokeGeometry::clear() {
  fill_.clear();
  lines_.clear();
  runs_.clear();
}

void StrokeGeometry::extendRun(Pass pass, int added) {
  if (added <= 0) return;
  if (!runs_.empty() && runs_.back().pass == pass) {
    runs_.back().count += added;
    return;
  }
  const int first = static_cast<int>(pass == Pass::fill ? fill_.size() : lines_.size()) - added;
  runs_.push_back({pass, first, added});
}

void StrokeGeometry::fillTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const glm::vec4& color) {
  fill_.push_back({a, color});
  fill_.push_back({b, color});
  fill_.push_back({c, color});
  extendRun(Pass::fill, 3);
}

void StrokeGeometry::polyline(std::span<const glm::vec2> input, bool closed, float widthPx, const glm::vec4& color,
                              float dashPx) {
  // Drop repeated points: they have no direction.
  scratch_.clear();
  for (const glm::vec2 p : input) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (scratch_.empty() || glm::length(p - scratch_.back()) > 1e-3f) scratch_.push_back(p);
  }
  if (closed && scratch_.size() > 2 && glm::length(scratch_.front() - scratch_.back()) <= 1e-3f) scratch_.pop_back();
  const std::size_t n = scratch_.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  const float half = 0.5f * widthPx;

  // Offset (miter vector scaled to the half width) at every vertex.
  std::vector<glm::vec2>& offsets = offsets_;
  offsets.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool hasPrev = closed || i > 0;
    const bool hasNext = closed || i + 1 < n;
    const glm::vec2 p = scratch_[i];
    const glm::vec2 dPrev = hasPrev ? glm::normalize(p - scratch_[(i + n - 1) % n]) : glm::vec2(0.0f);
    const glm::vec2 dNext = hasNext ? glm::normalize(scratch_[(i + 1) % n] - p) : glm::vec2(0.0f);
    const glm::vec2 nPrev = perpendicular(dPrev), nNext = perpendicular(dNext);
    if (!hasPrev) {
      offsets[i] = nNext * half;
    } else if (!hasNext) {
      offsets[i] = nPrev * half;
    } else {
      glm::vec2 miter = nPrev + nNext;
      const float len = glm::length(miter);
      miter = len > 1e-4f ? miter / len : nNext;
      const float cosHalf = std::max(glm::dot(miter, nNext), 1.0f / kMiterLimit);
      offsets[i] = miter * (half / cosHalf);
    }
  }

  float along = 0.0f;
  int added = 0;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t i = s, j = (s + 1) % n;
    const glm::vec2 a = scratch_[i], b = scratch_[j];
    const float length = glm::length(b - a);
    const glm::vec2 dashA(along, dashPx), dashB(along + length, dashPx);
    const LineVertex al{a + offsets[i], color, dashA}, ar{a - offsets[i], color, dashA};
    const LineVertex bl{b + offsets[j], color, dashB}, br{b - offsets[j], color, dashB};
    lines_.insert(lines_.end(), {al, ar, bl, bl, ar, br});
    added += 6;
    along += length;
  }
  extendRun(Pass::lines, added);
}

void StrokeGeometry::segment(glm::vec2 a, glm::vec2 b, float widthPx, const glm::vec4& color, float dashPx) {
  const glm::vec2 pts[2] = {a, b};
  polyline(pts, false, widthPx, color, dashPx);
}

void StrokeGeometry::convexPolygon(std::span<const glm::vec2> points, const glm::vec4& color) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i) fillTriangle(points[0], points[i], points[i + 1], color);
}

void StrokeGeometry::fan(glm::vec2 centre, std::span<const glm::vec2> rim, const glm::vec4& color) {
  for (std::size_t i = 0; i + 1 < rim.size(); ++i) fillTriangle(centre, rim[i], rim[i + 1], color);
}

void StrokeGeometry::disc(glm::vec2 centre, float radiusPx, const glm::vec4& color) {
  constexpr int kSides = 24;
  glm::vec2 previous = centre + glm::vec2(radiusPx, 0.0f);
  for (int k = 1; k <= kSides; ++k) {
    const float t = 6.28318530718f * static_cast<float>(k) / kSides;
    const glm::vec2 next = centre + radiusPx * glm::vec2(std::cos(t), std::sin(t));
    fillTriangle(centre, previous, next, color);
    previous = next;
  }
}

void StrokeGeometry::arrow(glm::vec2 from, glm::vec2 tip, float shaftWidthPx, float headLengthPx, float headWidthPx,
                           const glm::vec4& color) {
  const float length = glm::length(tip - from);
  if (!(length > 1e-3f)) return;
  const glm::vec2 dir = (tip - from) / length;
  // Short arrows keep a head no longer than half the arrow.
  const float shrink = std::min(1.0f, 0.5f * length / headLengthPx);
  const float headLength = headLengthPx * shrink, headWidth = headWidthPx * shrink;
  const glm::vec2 base = tip - dir * headLength;
  segment(from, base + dir * (0.25f * headLength), shaftWidthPx, color);  // overlap hides the seam
  const glm::vec2 side = perpendicular(dir) * (0.5f * headWidth);
  fillTriangle(tip, base + side, base - side, color);
}

}  // namespace skewlab::render
