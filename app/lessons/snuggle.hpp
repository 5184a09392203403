#pragma once
// snuggle: the Snuggle lesson. S = U K Uᵀ has 24 equivalent (U C_i, P_iᵀ k); the lesson's state is
// the reference the choice is made against (I, as Shoemake, or the previous frame's U), core's
// temporal history, and core's result; its row model gives each of the 24 table rows' text from
// core's kSnuggleCandidates (the one home of the axis orders and signs).
// It does NOT choose or sign anything (affineDecompose and core's TemporalSnuggle do) or draw.
#include "lessons/workspace.hpp"

#include <skewlab/decompose/affine.hpp>
#include <skewlab/decompose/snuggle.hpp>
#include <skewlab/policies/decompose.hpp>

#include <string>
#include <string_view>

namespace skewlab::lessons {

struct SnuggleState : LessonState {
  static constexpr std::string_view kLessonId = "snuggle";
  bool previousFrameReference = false;  // false: snuggle towards I (Shoemake)
  TemporalSnuggle<float> history;       // core's: the last frame's chosen U (for the temporal variant)
  NodeIndex previousUNode = kNoParent;  // whose U that is: another node's U is no reference
  bool evaluatedWithPrevious = false;   // the reference `snuggled` was computed with
  AffineDecomposition<float> snuggled{};  // snuggle towards I or the previous frame's U (with diagnostics)
  Mat4<float> shearFree{1.0f};            // recomposeShearFree(snuggled)
  void sceneReplaced() override { history.reset(); }
  void structureChanged() override { history.reset(); }
};

/// One row of the candidates table as displayed (the fourth column, the angle, is core's result
/// for the current node and not part of the model).
struct SnuggleRowText {
  std::string index;  // "8", or "→ 8" for the chosen candidate
  std::string axes;   // the axis order, e.g. "yxz" (column j of C_i is ±e_axes[j])
  std::string signs;  // the signs of those columns, e.g. "---"
};

/// Row `i` (0 <= i < kSnuggleCandidateCount) of the table; `chosen` marks the chosen candidate.
SnuggleRowText snuggleRowText(int i, bool chosen = false);

}  // namespace skewlab::lessons
