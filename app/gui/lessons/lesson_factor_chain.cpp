// lesson_factor_chain: the factor-chain lesson's panel: it scrubs, plays and steps t, lists the
// keyframes and shows core's factors. The lesson itself (time, view, keys) is app/lessons/factor_chain.
// It does NOT decompose or interpolate (core's affineDecompose and factorChainAt).
#include "gui/lessons/lesson.hpp"
#include "gui/widgets.hpp"
#include "lessons/factor_chain.hpp"

#include <skewlab/transform.hpp>

#include <algorithm>
#include <cmath>

namespace skewlab::gui {

using lessons::factorChainStep;
using lessons::FactorChainStep;

namespace {

/// Play / pause, previous and next keyframe, the t slider and the speed.
void transport(AppState& state) {
  lessons::FactorChainState& c = lessons::stateOf<lessons::FactorChainState>(state);
  const float width = ImGui::GetContentRegionAvail().x;
  if (ImGui::Button(text::label(c.playing ? TextId::chain_pause : TextId::chain_play, "play").c_str())) c.playing = !c.playing;
  remember(state, "factor-chain/play");
  tip(TextId::chain_play_tip);
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::chain_previous_step, "previous-step").c_str()))
    c.t = lessons::neighbouringKeyframe(c.t, -1);  // unlike ←, the button leaves playback running
  remember(state, "factor-chain/previous-step");
  tip(TextId::chain_previous_step_tip);
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::chain_next_step, "next-step").c_str()))
    c.t = lessons::neighbouringKeyframe(c.t, +1);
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

/// The keyframes, the one the view's caption names highlighted with what it does.
void keyframeList(const AppState& state) {
  const int current = lessons::shownKeyframe(lessons::stateOf<lessons::FactorChainState>(state).t);
  for (int k = 0; k <= kFactorChainSteps; ++k) {
    const FactorChainStep& s = factorChainStep(k);
    const bool on = k == current;
    ImGui::TextColored(on ? kHighlight : kMuted, "%s %d  %s", on ? "\xE2\x86\x92" : " ", k,
                       text::verbatim(s.formula).c_str());  // core's formula: notation
    if (on) ImGui::TextWrapped("    %s", tr(s.meaning));
  }
}

/// k, f, the rotation angles of R and U and t: core's factors of the node's world matrix.
void factorValues(const AppState& state) {
  const AffineDecomposition<float>& d = state.selection.decomposition;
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

}  // namespace

void showFactorChainPanel(AppState& state) {
  if (!state.selection.valid) {
    selectNodeHint();
    return;
  }
  transport(state);
  ImGui::Separator();
  keyframeList(state);
  ImGui::Separator();
  factorValues(state);
}

}  // namespace skewlab::gui
