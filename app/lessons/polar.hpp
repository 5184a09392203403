#pragma once
// polar: the polar lesson. Newton's iteration Q ← (Q + Q⁻ᵀ)/2 converging to the polar factor of
// the selected node's linear part, plain and scaled side by side; its state is the iterate shown
// and core's two iteration histories. It does NOT iterate anything itself (polarDecompose with
// keepIterates does) or draw (its panel is in app/gui).
#include "lessons/workspace.hpp"

#include <skewlab/decompose/polar.hpp>

#include <string_view>

namespace skewlab::lessons {

struct PolarState : LessonState {
  static constexpr std::string_view kLessonId = "polar";
  int step = 0;                   // iterate index shown (clamped to the longer history)
  PolarResult<float> plain;       // Newton, keepIterates
  PolarResult<float> scaled;      // scaled Newton, keepIterates
  void sceneReplaced() override { step = 0; }
};

/// The number of iterates of the longer history (Q_0 included).
int polarIterateCount(const PolarState& p);

}  // namespace skewlab::lessons
