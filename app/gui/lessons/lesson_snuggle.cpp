// lesson_snuggle: the Snuggle lesson's panel: the reference switch (I or the previous frame's U)
// and the 24 candidates with core's angle to it, the chosen one marked. The lesson (state,
// evaluation, view) is app/lessons/snuggle.
// It does NOT choose or sign anything: candidates and angles are core's (kSnuggleCandidates,
// affineDecompose with SnuggleAngles::all).
#include "gui/lessons/lesson.hpp"
#include "gui/widgets.hpp"
#include "lessons/snuggle.hpp"

#include <skewlab/transform.hpp>

namespace skewlab::gui {

namespace {

/// Reference I (Shoemake) or the previous frame's U (the temporal variant).
void referenceSwitch(AppState& state) {
  bool temporal = lessons::stateOf<lessons::SnuggleState>(state).previousFrameReference;
  if (ImGui::RadioButton(text::label(TextId::snuggle_reference_identity, "reference-identity").c_str(), !temporal))
    temporal = false;
  remember(state, "snuggle/reference-identity");
  tip(TextId::snuggle_reference_identity_tip);
  const std::string previous = text::label(TextId::snuggle_reference_previous, "reference-previous");
  sameLineIfFits(previous.c_str());
  if (ImGui::RadioButton(previous.c_str(), temporal)) temporal = true;
  remember(state, "snuggle/reference-previous");
  tip(TextId::snuggle_reference_previous_tip);
  lessons::stateOf<lessons::SnuggleState>(state).previousFrameReference = temporal;
}

void candidateTable(const AffineDecomposition<float>& d) {
  if (!ImGui::BeginTable("candidates", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                              ImGuiTableFlags_SizingStretchProp))
    return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn(text::label(TextId::snuggle_column_index, "index").c_str());
  ImGui::TableSetupColumn(text::label(TextId::snuggle_column_axes, "axes").c_str());
  ImGui::TableSetupColumn(text::label(TextId::snuggle_column_signs, "signs").c_str());
  ImGui::TableSetupColumn(text::label(TextId::snuggle_column_angle, "angle").c_str());
  ImGui::TableHeadersRow();
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    ImGui::TableNextRow();
    const bool chosen = i == d.snuggleIndex;
    if (chosen) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, ImGui::GetColorU32(kRowHighlight));
    const lessons::SnuggleRowText row = lessons::snuggleRowText(i, chosen);
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(row.index.c_str());
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(text::verbatim(row.axes).c_str());  // axis names: notation
    ImGui::TableSetColumnIndex(2);
    ImGui::TextUnformatted(row.signs.c_str());
    ImGui::TableSetColumnIndex(3);
    ImGui::TextUnformatted(
        trf(TextId::angle_degrees, fmt("%.2f", degrees(d.snuggleCandidateAnglesRad[static_cast<std::size_t>(i)])).c_str()).c_str());
  }
  ImGui::EndTable();
}

}  // namespace

void showSnugglePanel(AppState& state) {
  if (!state.selection.valid) {
    selectNodeHint();
    return;
  }
  referenceSwitch(state);
  const AffineDecomposition<float>& d = lessons::stateOf<lessons::SnuggleState>(state).snuggled;
  ImGui::TextWrapped("%s", trf(TextId::snuggle_summary, d.snuggleIndex, fmt("%.2f", degrees(d.snuggleAngleRad)).c_str()).c_str());
  candidateTable(d);
}

}  // namespace skewlab::gui
