// camera: auto-framing and the world -> pixel mapping for the top and orbit views.
#include "render/camera.hpp"

#include <skewlab/transform.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace skewlab::render {

void WorldBounds::add(const glm::vec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void WorldBounds::add(const WorldBounds& other) {
  if (other.empty) return;
  add(other.min);
  add(other.max);
}

WorldBounds frameBounds(const FrameDesc& frame) {
  WorldBounds b;
  if (frame.camera.fixedFramingBox) {
    b.add(frame.camera.framingMin);
    b.add(frame.camera.framingMax);
    return b;
  }
  for (const DrawNode& n : frame.nodes) {
    const float hw = 0.5f * n.shape.width, hh = 0.5f * n.shape.height;
    for (const glm::vec2 c : {glm::vec2(-hw, -hh), glm::vec2(hw, -hh), glm::vec2(hw, hh), glm::vec2(-hw, hh)})
      b.add(glm::vec3(n.world * glm::vec4(c, 0.0f, 1.0f)));
    const glm::vec3 origin(n.world[3]);
    b.add(origin);
    if (n.ghost) continue;
    b.add(origin + glm::vec3(n.world[0]));
    b.add(origin + glm::vec3(n.world[1]));
    if (frame.camera.drawZAxis) b.add(origin + glm::vec3(n.world[2]));
  }
  return b;
}

std::optional<glm::vec2> ResolvedCamera::toPixel(const glm::vec3& world) const {
  const glm::vec4 clip = viewProjection * glm::vec4(world, 1.0f);
  if (!(clip.w > 1e-6f)) return std::nullopt;
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::vec2(static_cast<float>(plot.x) + (ndc.x * 0.5f + 0.5f) * static_cast<float>(plot.width),
                   static_cast<float>(plot.y) + (0.5f - ndc.y * 0.5f) * static_cast<float>(plot.height));
}

ResolvedCamera resolveCamera(const CameraDesc& camera, const WorldBounds& boundsIn, Viewport plot, float marginPx) {
  ResolvedCamera out;
  out.plot = plot;
  WorldBounds bounds = boundsIn;
  if (bounds.empty) {
    bounds.add(glm::vec3(-1.0f));
    bounds.add(glm::vec3(1.0f));
  }
  const float plotW = static_cast<float>(std::max(plot.width, 1));
  const float plotH = static_cast<float>(std::max(plot.height, 1));
  const float aspect = plotW / plotH;

  if (camera.kind == CameraKind::topOrthographic) {
    out.orthographic = true;
    glm::vec2 centre(camera.target);
    float viewHeight = std::max(camera.viewHeight, 1e-6f);
    if (camera.autoFrame) {
      const glm::vec2 lo(bounds.min), hi(bounds.max);
      glm::vec2 extent = glm::max(hi - lo, glm::vec2(1e-3f));
      extent *= 1.0f + 2.0f * camera.marginFraction;
      centre = 0.5f * (lo + hi);
      // Fit in the plot after keeping marginPx free on every side for labels.
      const float usableW = std::max(plotW - 2.0f * marginPx, 0.25f * plotW);
      const float usableH = std::max(plotH - 2.0f * marginPx, 0.25f * plotH);
      const float pixelsPerUnit = std::min(usableW / extent.x, usableH / extent.y);
      viewHeight = plotH / pixelsPerUnit;
    }
    const float halfH = 0.5f * viewHeight, halfW = halfH * aspect;
    const glm::mat4 projection = glm::ortho(centre.x - halfW, centre.x + halfW, centre.y - halfH, centre.y + halfH,
                                            -1000.0f, 1000.0f);
    out.viewProjection = projection;  // view = identity: looking down -Z with +Y up
    out.pixelsPerWorldUnit = plotH / viewHeight;
    out.target = glm::vec3(centre, 0.0f);
    return out;
  }

  out.orthographic = false;
  const glm::vec3 target = camera.autoFrame ? 0.5f * (bounds.min + bounds.max) : camera.target;
  const float fovY = radians(std::clamp(camera.fovYDeg, 5.0f, 150.0f));
  const float fovMin = aspect >= 1.0f ? fovY : 2.0f * std::atan(std::tan(0.5f * fovY) * aspect);
  const float radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f) * (1.0f + camera.marginFraction);
  float distance = camera.distance;
  if (camera.autoFrame || !(distance > 0.0f)) distance = radius / std::sin(0.5f * fovMin) * 1.05f;
  const float yaw = radians(camera.yawDeg), pitch = radians(std::clamp(camera.pitchDeg, -89.0f, 89.0f));
  const glm::vec3 toEye(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  const glm::vec3 eye = target + distance * toEye;
  const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0.0f, 0.0f, 1.0f));
  const float nearPlane = std::max(distance - 4.0f * radius, distance * 0.01f);
  const glm::mat4 projection = glm::perspective(fovY, aspect, nearPlane, distance + 4.0f * radius);
  out.viewProjection = projection * view;
  out.pixelsPerWorldUnit = 0.5f * plotH / (distance * std::tan(0.5f * fovY));
  out.target = target;
  return out;
}

}  // namespace skewlab::render
