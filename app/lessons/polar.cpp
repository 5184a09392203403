// polar: the polar lesson's model (see polar.hpp): core's two iteration histories for the selected
// node, the iterate shown (← / → step it; its motion walks them), and the view: iterate i of each
// method over the limit R (dashed).
// It does NOT iterate anything: the iterates are core's (polarDecompose with keepIterates).
#include "lessons/polar.hpp"

#include "lessons/lesson.hpp"
#include "lessons/view_node.hpp"
#include "text/number_format.hpp"

#include <skewlab/transform.hpp>

#include <algorithm>

namespace skewlab::lessons {

using text::TextId;

int polarIterateCount(const PolarState& p) { return static_cast<int>(std::max(p.plain.iterates.size(), p.scaled.iterates.size())); }

namespace {

void evaluatePolar(Workspace& w, bool inputsChanged) {
  if (!inputsChanged || !w.selection.valid) return;
  PolarState& p = stateOf<PolarState>(w);
  const Mat3<float> m = linearPart(w.world.world[static_cast<std::size_t>(w.selected)]);
  PolarOptions plain, scaled;  // core's iteration cap (PolarOptions::maxIterations)
  plain.method = PolarMethod::newton;
  scaled.method = PolarMethod::scaled;
  plain.keepIterates = scaled.keepIterates = true;
  p.plain = polarDecompose(m, plain);
  p.scaled = polarDecompose(m, scaled);
}

void stepIterate(Workspace& w, int direction) {
  PolarState& p = stateOf<PolarState>(w);
  p.step = std::max(0, p.step + direction);
}

/// One method's half of the view: iterate i over the limit R (dashed).
render::FrameDesc polarPanel(const Workspace& w, const PolarResult<float>& p, TextId title) {
  const auto& node = w.scene.hierarchy[w.selected];
  render::FrameDesc f;
  const int n = static_cast<int>(p.iterates.size());
  const int i = std::clamp(stateOf<PolarState>(w).step, 0, std::max(n - 1, 0));
  const Vec3<float> origin(0.0f);
  f.nodes.push_back(viewNode("R", affineMatrix(p.Q, origin), node.shape, 3, true));
  if (n > 0)
    f.nodes.push_back(viewNode("Q" + std::to_string(i), affineMatrix(p.iterates[static_cast<std::size_t>(i)], origin),
                               node.shape, w.selected, false));
  f.caption = text::trf(TextId::view_polar_caption, text::tr(title), i, std::max(n - 1, 0));
  if (i > 0 && i - 1 < static_cast<int>(p.stepNorms.size()))
    // core's norm as it is: "%.3e" shows 1.788e-07, which the fixed-point rounding of
    // text::formatShown() would print as 0
    f.panelLines.push_back(text::trf(TextId::view_polar_step_norm, i, i - 1,
                                     text::formatNumber("%.3e", p.stepNorms[static_cast<std::size_t>(i - 1)]).c_str()));
  else
    f.panelLines.push_back(text::tr(TextId::view_polar_first_iterate));
  f.panelLines.push_back(text::trf(TextId::view_polar_steps, p.iterations, std::string(toString(p.status)).c_str()));
  return f;
}

LessonView polarView(const Workspace& w) {
  const PolarState& p = stateOf<PolarState>(w);
  return {{polarPanel(w, p.plain, TextId::view_polar_plain), polarPanel(w, p.scaled, TextId::view_polar_scaled)}, {}};
}

// Lesson time is the iterate index: one pass shows Q_0 .. Q_last.
float polarDuration(const Workspace& w) { return static_cast<float>(std::max(0, polarIterateCount(stateOf<PolarState>(w)) - 1)); }
void seekPolar(Workspace& w, float t) { stateOf<PolarState>(w).step = std::max(0, static_cast<int>(t + 0.5f)); }

std::unique_ptr<LessonState> makePolarState() { return std::make_unique<PolarState>(); }

}  // namespace

extern const LessonModel kPolarLesson;
const LessonModel kPolarLesson{"polar",     TextId::lesson_polar_title, TextId::lesson_polar_help, makePolarState, evaluatePolar,
                               polarView,   stepIterate,                nullptr,                   nullptr,
                               {polarDuration, seekPolar, nullptr, true}, nullptr};

}  // namespace skewlab::lessons
