// lesson_factor_chain: M = T·F·R·U·K·Uᵀ built from I one factor at a time. Its tab scrubs, plays
// and steps t; its view draws the matrix at t over the previous keyframe (dashed); Space plays,
// the arrows step keyframes, and it is the one lesson that moves with time.
// It does NOT decompose or interpolate (core's affineDecompose and factorChainAt, factor_chain.hpp).
#include "gui/factor_chain.hpp"
#include "gui/lessons/lesson.hpp"
#include "gui/lessons/lesson_view.hpp"
#include "gui/widgets.hpp"
#include "render/factor_chain_caption.hpp"

#include <skewlab/transform.hpp>

#include <algorithm>
#include <cmath>

namespace skewlab::gui {

namespace {

void stepChain(AppState& state, int direction) {
  FactorChainState& c = state.chain;
  c.playing = false;
  c.t = direction > 0 ? std::min(static_cast<float>(kFactorChainSteps), std::floor(c.t) + 1.0f)
                      : std::max(0.0f, std::ceil(c.t) - 1.0f);
}

void playPauseChain(AppState& state) {
  FactorChainState& c = state.chain;
  if (c.t >= static_cast<float>(kFactorChainSteps)) c.t = 0.0f;
  c.playing = !c.playing;
}

void advanceChain(AppState& state, float dtSeconds) {
  FactorChainState& c = state.chain;
  if (!c.playing) return;
  c.t += dtSeconds * c.stepsPerSecond;
  // Hold the finished matrix for a moment, then loop: a lesson playing on a projector repeats.
  if (c.t >= static_cast<float>(kFactorChainSteps) + 1.0f) c.t = 0.0f;
}

/// Play / pause, previous and next keyframe, the t slider and the speed.
void transport(AppState& state) {
  FactorChainState& c = state.chain;
  const float width = ImGui::GetContentRegionAvail().x;
  if (ImGui::Button(text::label(c.playing ? TextId::chain_pause : TextId::chain_play, "play").c_str())) c.playing = !c.playing;
  remember(state, "factor-chain/play");
  tip(TextId::chain_play_tip);
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::chain_previous_step, "previous-step").c_str()))
    c.t = std::max(0.0f, std::ceil(c.t) - 1.0f);  // unlike ←, the button leaves playback running
  remember(state, "factor-chain/previous-step");
  tip(TextId::chain_previous_step_tip);
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::chain_next_step, "next-step").c_str()))
    c.t = std::min(static_cast<float>(kFactorChainSteps), std::floor(c.t) + 1.0f);
  remember(state, "factor-chain/next-step");
  tip(TextId::chain_next_step_tip);
  ImGui::SetNextItemWidth(width);
  ImGui::SliderFloat("##t", &c.t, 0.0f, static_cast<float>(kFactorChainSteps), tr(TextId::chain_t_format));
  remember(state, "factor-chain/t");
  tip(TextId::chain_t_tip);
  ImGui::SetNextItemWidth(width * 0.6f);
  ImGui::SliderFloat(text::label(TextId::chain_speed, "speed").c_str(), &c.stepsPerSecond, 0.1f, 3.0f,
                     tr(TextId::chain_speed_format));
  remember(state, "factor-chain/speed");
  tip(TextId::chain_speed_tip);
}

/// The keyframes, the current one highlighted with what it does.
void keyframeList(const AppState& state) {
  const int current = static_cast<int>(std::floor(state.chain.t + 1e-4f));
  for (int k = 0; k <= kFactorChainSteps; ++k) {
    const FactorChainStep& s = factorChainStep(k);
    const bool on = k == std::min(current, kFactorChainSteps);
    ImGui::TextColored(on ? kHighlight : kMuted, "%s %d  %s", on ? "\xE2\x86\x92" : " ", k,
                       text::verbatim(s.formula).c_str());  // core's formula: notation
    if (on) ImGui::TextWrapped("    %s", tr(s.meaning));
  }
}

/// k, f, the rotation angles of R and U and t: core's factors of the node's world matrix.
void factorValues(const AppState& state) {
  const AffineDecomposition<float>& d = state.lessons.decomposition;
  ImGui::TextUnformatted(trf(TextId::chain_k_f, fmt("%.3f", d.k.x).c_str(), fmt("%.3f", d.k.y).c_str(),
                             fmt("%.3f", d.k.z).c_str(), static_cast<double>(d.f))
                             .c_str());
  tip(TextId::chain_k_f_tip);
  const Vec3<float> rEuler = eulerXYZFromQuat(glm::quat_cast(d.R));
  ImGui::TextUnformatted(trf(TextId::chain_r_rotation, fmt("%.2f", degrees(rEuler.z)).c_str()).c_str());
  const Vec3<float> uEuler = eulerXYZFromQuat(glm::quat_cast(d.U));
  ImGui::TextUnformatted(trf(TextId::chain_u_rotation, fmt("%.2f", degrees(uEuler.z)).c_str()).c_str());
  ImGui::TextUnformatted(
      trf(TextId::chain_translation, fmt("%.3f", d.t.x).c_str(), fmt("%.3f", d.t.y).c_str(), fmt("%.3f", d.t.z).c_str()).c_str());
}

void showFactorChainPanel(AppState& state) {
  if (!state.lessons.valid) {
    selectNodeHint();
    return;
  }
  transport(state);
  ImGui::Separator();
  keyframeList(state);
  ImGui::Separator();
  factorValues(state);
}

// The view's caption and bottom lines are the renderer's text (app/render's side of the catalogue).
LessonView factorChainView(const AppState& s) {
  const auto& node = s.scene.hierarchy[s.selected];
  const AffineDecomposition<float>& d = s.lessons.decomposition;
  const float t = std::clamp(s.chain.t, 0.0f, static_cast<float>(kFactorChainSteps));
  // Core's step: the transition under way at t (ceil(t), at least 1) and the stage it starts from.
  const int current = factorChainAt(d, t).step;
  const int previous = current - 1;
  render::FrameDesc f;
  if (t > 1e-4f)
    f.nodes.push_back(viewNode(std::string(factorChainStep(previous).formula),
                               factorChainMatrix(d, static_cast<float>(previous)), node.shape, s.selected, true));
  f.nodes.push_back(viewNode(node.name, factorChainMatrix(d, t), node.shape, s.selected, false));
  // The caption and the chain line: render's builders with core's step, as `skewlab render
  // --lesson factor-chain --at t` draws them.
  f.caption = render::factorChainCaption(node.name, current);
  f.panelLines.push_back(render::factorChainLine(current));
  f.panelLines.push_back(trf(TextId::view_factor_chain_factors, text::formatShown("%.3f", d.k.x).c_str(),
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

}  // namespace

extern const LessonInfo kFactorChainLesson;
const LessonInfo kFactorChainLesson{"factor-chain",   TextId::lesson_factor_chain_title, TextId::lesson_factor_chain_help,
                                    showFactorChainPanel, factorChainView, stepChain, playPauseChain, advanceChain};

}  // namespace skewlab::gui
