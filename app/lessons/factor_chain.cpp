// factor_chain: the factor-chain lesson's model (see factor_chain.hpp): its keyframes, its time
// (play, loop, step), the view the app draws and the frame `skewlab render` writes.
// It does NOT decompose or interpolate: factors are affineDecompose's, in-betweens factorChainAt's.
#include "lessons/factor_chain.hpp"

#include "lessons/lesson.hpp"
#include "lessons/view_node.hpp"
#include "render/describe_scene.hpp"
#include "render/factor_chain_caption.hpp"
#include "text/number_format.hpp"
#include "text/phrase.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skewlab::lessons {

using text::TextId;

namespace {
// What each keyframe means; the formulas themselves are core's (kFactorChainFormulas).
const std::array<TextId, kFactorChainSteps + 1> kMeanings{{
    TextId::chain_meaning_0,
    TextId::chain_meaning_1,
    TextId::chain_meaning_2,
    TextId::chain_meaning_3,
    TextId::chain_meaning_4,
    TextId::chain_meaning_5,
}};
const std::array<FactorChainStep, kFactorChainSteps + 1> kSteps = [] {
  std::array<FactorChainStep, kFactorChainSteps + 1> steps{};
  for (std::size_t i = 0; i < steps.size(); ++i) steps[i] = {skewlab::kFactorChainFormulas[i], kMeanings[i]};
  return steps;
}();
}  // namespace

const FactorChainStep& factorChainStep(int keyframe) {
  return kSteps[static_cast<std::size_t>(std::clamp(keyframe, 0, kFactorChainSteps))];
}

// The lesson's matrices are core's (core/factor_chain.hpp), so the app, `skewlab render` and the
// tests all draw the same in-betweens.
Mat4<float> factorChainMatrix(const AffineDecomposition<float>& d, float t) { return factorChainAt(d, t).matrix; }

float neighbouringKeyframe(float t, int direction) {
  return direction > 0 ? std::min(static_cast<float>(kFactorChainSteps), std::floor(t) + 1.0f) : std::max(0.0f, std::ceil(t) - 1.0f);
}

int shownKeyframe(float t) {
  return t <= 0.0f ? 0 : factorChainStepAt(t);
}

void stepFactorChain(Workspace& w, int direction) {
  FactorChainState& c = stateOf<FactorChainState>(w);
  c.playing = false;
  c.t = neighbouringKeyframe(c.t, direction);
}

namespace {

std::string vecText(const Vec3<float>& v) {
  return "(" + text::fixed(v.x, 3) + ", " + text::fixed(v.y, 3) + ", " + text::fixed(v.z, 3) + ")";
}

}  // namespace

render::FrameDesc factorChainFrame(const Workspace& w, float time) {
  const AffineDecomposition<float>& d = w.selection.decomposition;
  const FactorChainFrame<float> f = factorChainAt(d, time);
  Hierarchy single;
  NodeT<float> copy = w.scene.hierarchy[w.selected];
  copy.parent = kNoParent;
  single.add(copy);
  const WorldMatrices<float> now{{f.matrix}}, before{{f.previousStage}};
  render::SceneDescription description;
  description.sceneName = w.scene.name;
  description.policyName = w.policy;
  description.parameterText = render::factorChainCaption(copy.name, f.step);
  description.ghostWorld = &before;
  description.ghostPolicyName = text::tr(TextId::render_factor_chain_previous);
  render::FrameDesc frame = render::describeScene(single, now, description);
  frame.panelLines.insert(frame.panelLines.begin(), render::factorChainLine(f.step));
  frame.panelLines.push_back(text::phrase(TextId::render_factor_chain_factors, vecText(d.k), d.f < 0 ? "-1" : "+1",
                                          vecText(d.t), text::fixed(f.fraction * 100.0, 0)));
  return frame;
}

namespace {

void playPauseChain(Workspace& w) {
  FactorChainState& c = stateOf<FactorChainState>(w);
  if (c.t >= static_cast<float>(kFactorChainSteps)) c.t = 0.0f;
  c.playing = !c.playing;
}

void advanceChain(Workspace& w, float dtSeconds) {
  FactorChainState& c = stateOf<FactorChainState>(w);
  if (!c.playing) return;
  c.t += dtSeconds * c.stepsPerSecond;
  // Hold the finished matrix for a moment, then loop: a lesson playing on a projector repeats.
  if (c.t >= static_cast<float>(kFactorChainSteps) + 1.0f) c.t = 0.0f;
}

// The view's caption and bottom lines are the renderer's text (app/render's side of the catalogue).
LessonView factorChainView(const Workspace& w) {
  const auto& node = w.scene.hierarchy[w.selected];
  const AffineDecomposition<float>& d = w.selection.decomposition;
  const float t = std::clamp(stateOf<FactorChainState>(w).t, 0.0f, static_cast<float>(kFactorChainSteps));
  // Core's step: the transition under way at t (ceil(t), at least 1) and the stage it starts from.
  const int current = factorChainAt(d, t).step;
  const int previous = current - 1;
  render::FrameDesc f;
  if (t > 1e-4f)
    f.nodes.push_back(viewNode(std::string(factorChainStep(previous).formula),
                               factorChainMatrix(d, static_cast<float>(previous)), node.shape, w.selected, true));
  f.nodes.push_back(viewNode(node.name, factorChainMatrix(d, t), node.shape, w.selected, false));
  // The caption and the chain line: render's builders with core's step, as `skewlab render
  // --lesson factor-chain --at t` draws them.
  f.caption = render::factorChainCaption(node.name, current);
  f.panelLines.push_back(render::factorChainLine(current));
  f.panelLines.push_back(text::trf(TextId::view_factor_chain_factors, text::formatShown("%.3f", d.k.x).c_str(),
                                   text::formatShown("%.3f", d.k.y).c_str(), text::formatShown("%.3f", d.k.z).c_str(),
                                   text::formatShown("%+.0f", d.f).c_str(), std::string(factorChainStep(previous).formula).c_str()));
  LessonView view;
  view.panels.push_back(std::move(f));
  // Frame every keyframe and half-step at once, so the camera holds still while the rectangle moves.
  render::FrameDesc all;
  for (int k = 0; k <= 2 * kFactorChainSteps; ++k)
    all.nodes.push_back(viewNode("", factorChainMatrix(d, 0.5f * static_cast<float>(k)), node.shape, 0, false));
  view.framing.push_back(std::move(all));
  return view;
}

float chainDuration(const Workspace&) { return static_cast<float>(kFactorChainSteps); }
void seekChain(Workspace& w, float t) {
  FactorChainState& c = stateOf<FactorChainState>(w);
  c.playing = false;
  c.t = std::clamp(t, 0.0f, static_cast<float>(kFactorChainSteps));
}
std::vector<render::FrameDesc> chainFrame(const Workspace& w, float t) { return {factorChainFrame(w, t)}; }

std::unique_ptr<LessonState> makeChainState() { return std::make_unique<FactorChainState>(); }

// Step s of the handout: the chain once transition s is complete, and the transition growing.
const std::array<NarrationStep, kFactorChainSteps> kNarrationSteps{{
    {TextId::handout_factor_chain_step1_title, TextId::handout_factor_chain_step1_text, kFactorChainFormulas[1]},
    {TextId::handout_factor_chain_step2_title, TextId::handout_factor_chain_step2_text, kFactorChainFormulas[2]},
    {TextId::handout_factor_chain_step3_title, TextId::handout_factor_chain_step3_text, kFactorChainFormulas[3]},
    {TextId::handout_factor_chain_step4_title, TextId::handout_factor_chain_step4_text, kFactorChainFormulas[4]},
    {TextId::handout_factor_chain_step5_title, TextId::handout_factor_chain_step5_text, kFactorChainFormulas[5]},
}};
const LessonNarration kNarration{TextId::handout_factor_chain_title, TextId::handout_factor_chain_intro,
                                 TextId::handout_picture_alt, TextId::handout_animation_alt, kNarrationSteps};

}  // namespace

extern const LessonModel kFactorChainLesson;
const LessonModel kFactorChainLesson{"factor-chain",
                                     TextId::lesson_factor_chain_title,
                                     TextId::lesson_factor_chain_help,
                                     makeChainState,
                                     nullptr,
                                     factorChainView,
                                     stepFactorChain,
                                     playPauseChain,
                                     advanceChain,
                                     {chainDuration, seekChain, chainFrame, false},
                                     &kNarration};

}  // namespace skewlab::lessons
