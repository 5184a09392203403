#pragma once
// demo_scenes: the scenes the render demo, the benchmark and the golden-image tests draw, built
// directly with core (so the goldens do not move when a preset is edited).
// It does NOT render; it returns FrameDescs for headless_renderer.hpp.
#include "render/frame_desc.hpp"

#include <skewlab/hierarchy.hpp>

#include <string_view>
#include <vector>

namespace skewlab::headless {

/// The source text's example: A (scale (2,1,1)) with child B (position (2,2,0), rotation
/// z = rotationBDeg), and C, a root at the origin with unit scale.
Hierarchy makeAbcHierarchy(float rotationBDeg = 38.0f);

enum class AbcView {
  chain,    // matrix chain, the trs result as dashed ghosts
  trs,      // pure TRS chain, the chain result as dashed ghosts
  compare,  // two panels: chain | trs
};

/// The panels of one view of abc, evaluated with skewlab::evaluateWorld.
std::vector<render::FrameDesc> abcPanels(AbcView view, float rotationBDeg = 38.0f);

/// Name used for files: "chain", "trs", "compare".
std::string_view abcViewName(AbcView view);

}  // namespace skewlab::headless
