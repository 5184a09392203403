#pragma once
// factor_chain: the factor-chain lesson. A world matrix M = T F R U K Uᵀ is built up from I one
// factor at a time: I -> Uᵀ -> K Uᵀ -> S = U K Uᵀ -> Q S = X -> T X = M. Every keyframe is a
// product of core's factors (affineDecompose); the in-betweens are core's (factorChainAt).
// The lesson's state is its time t in [0, kFactorChainSteps], which plays, loops and steps.
// It does NOT decompose or interpolate anything itself, or draw (its panel is in app/gui).
#include "lessons/workspace.hpp"
#include "render/frame_desc.hpp"
#include "text/catalogue.hpp"

#include <skewlab/decompose/affine.hpp>
#include <skewlab/factor_chain.hpp>

#include <string_view>

namespace skewlab::lessons {


/// The lesson's state: t runs over [0, kFactorChainSteps]; integer t is a keyframe.
struct FactorChainState : LessonState {
  static constexpr std::string_view kLessonId = "factor-chain";
  float t = 0.0f;
  bool playing = false;
  float stepsPerSecond = 0.5f;
  void sceneReplaced() override { t = 0.0f, playing = false, stepsPerSecond = 0.5f; }
};

struct FactorChainStep {
  std::string_view formula;  // the product reached at the keyframe, e.g. "K·Uᵀ" (core's notation)
  text::TextId meaning;      // what this step does, one line (the catalogue's)
};

/// Keyframe k in [0, kFactorChainSteps] (clamped): formula and meaning.
const FactorChainStep& factorChainStep(int keyframe);

/// The matrix at continuous time t in [0, kFactorChainSteps] (integer t: the keyframe product).
Mat4<float> factorChainMatrix(const AffineDecomposition<float>& d, float t);

/// The keyframe before (-1) or after (+1) lesson time t, within [0, kFactorChainSteps]: from a
/// keyframe the neighbouring one, from between two the one in that direction.
float neighbouringKeyframe(float t, int direction);

/// The keyframe the view shows as reached at lesson time t: 0 at the start, else the end of the
/// transition under way (core's factorChainFrame step, ceil(t)), as the caption names it.
int shownKeyframe(float t);

/// The ← / → keys: t moves to the neighbouring keyframe and playback stops.
void stepFactorChain(Workspace& w, int direction);

/// The headless frame of `render --lesson factor-chain` at lesson time t: the selected node's
/// rectangle drawn with core's chain matrix over the stage before it (dashed), captioned with
/// core's step. Needs a valid selection.
render::FrameDesc factorChainFrame(const Workspace& w, float t);

}  // namespace skewlab::lessons
