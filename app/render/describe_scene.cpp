// describe_scene: core results -> FrameDesc (draw nodes, caption, matrices lines).
#include "render/describe_scene.hpp"

#include <skewlab/diagnostics.hpp>

#include <cmath>
#include <cstdio>

namespace skewlab::render {

namespace {

std::string formatNumber(float v) {
  char buf[32];
  // Print -0.00 as 0.00: a sign on a rounded zero only distracts.
  const double d = std::abs(v) < 0.005f ? 0.0 : static_cast<double>(v);
  std::snprintf(buf, sizeof buf, "%5.2f", d);
  return buf;
}

// "  ∠xy= 126.0°  det= 2.00", the tail both matrices-line forms share.
std::string angleAndDet(const BasisDiagnostics<float>& d) {
  char buf[64];
  if (std::isfinite(d.angleXYDeg))
    std::snprintf(buf, sizeof buf, "  \xE2\x88\xA0xy=%5.1f\xC2\xB0", static_cast<double>(d.angleXYDeg));
  else
    std::snprintf(buf, sizeof buf, "  \xE2\x88\xA0xy=undefined");
  return std::string(buf) + "  det=" + formatNumber(d.det);
}

std::string matrixLine(const std::string& name, std::size_t nameWidth, const glm::mat4& m,
                       const BasisDiagnostics<float>& d, bool planar) {
  std::string line = name + std::string(nameWidth - name.size(), ' ');
  const auto column = [&](const char* label, int c) {
    std::string s = std::string("  ") + label + "=(" + formatNumber(m[c][0]) + "," + formatNumber(m[c][1]);
    if (!planar) s += "," + formatNumber(m[c][2]);
    return s + ")";
  };
  line += column("x", 0) + column("y", 1);
  if (!planar) line += column("z", 2);
  return line + angleAndDet(d);
}

/// The line for a narrow panel: the name, the x/y angle and det (the basis columns are in the
/// app's Matrices tab).
std::string compactMatrixLine(const std::string& name, std::size_t nameWidth, const BasisDiagnostics<float>& d) {
  std::string line = name + std::string(nameWidth - name.size(), ' ');
  return line + angleAndDet(d);
}

}  // namespace

FrameDesc describeScene(const Hierarchy& h, const WorldMatrices<float>& world, const SceneDescription& description) {
  FrameDesc frame;
  frame.camera = description.camera;
  const bool planar = description.camera.kind == CameraKind::topOrthographic;
  const std::size_t count = std::min(static_cast<std::size_t>(h.size()), world.world.size());
  const bool withGhosts = description.ghostWorld != nullptr && description.ghostWorld->world.size() >= count;

  std::size_t nameWidth = 1;
  for (std::size_t i = 0; i < count; ++i) nameWidth = std::max(nameWidth, h[static_cast<NodeIndex>(i)].name.size());

  if (withGhosts) {
    for (std::size_t i = 0; i < count; ++i) {
      const auto& node = h[static_cast<NodeIndex>(i)];
      const glm::mat4& gw = description.ghostWorld->world[i];
      if (gw == world.world[i]) continue;  // identical under both policies: no ghost to show
      frame.nodes.push_back({node.name, gw, node.shape, static_cast<int>(i), diagnoseBasis(gw).angleXYDeg, true});
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    const auto& node = h[static_cast<NodeIndex>(i)];
    const glm::mat4& w = world.world[i];
    const BasisDiagnostics<float> d = diagnoseBasis(w);
    frame.nodes.push_back({node.name, w, node.shape, static_cast<int>(i), d.angleXYDeg, false});
    if (description.matricesPanel) {
      frame.panelLines.push_back(matrixLine(node.name, nameWidth, w, d, planar));
      frame.compactPanelLines.push_back(compactMatrixLine(node.name, nameWidth, d));
    }
  }

  const std::string dot = "  \xC2\xB7  ";
  frame.caption = description.sceneName.empty() ? std::string() : description.sceneName + dot;
  frame.caption += "policy: " + description.policyName;
  if (!description.parameterText.empty()) frame.caption += dot + description.parameterText;
  if (withGhosts && !description.ghostPolicyName.empty())
    frame.caption += dot + "dashed: " + description.ghostPolicyName;
  return frame;
}

}  // namespace skewlab::render
