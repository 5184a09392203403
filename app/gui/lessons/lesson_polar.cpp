// lesson_polar: the polar lesson's panel: it picks the iterate and lists core's step norms of the
// plain and scaled Newton iterations. The lesson (state, view, keys) is app/lessons/polar.
// It does NOT iterate anything: the iterates are core's (polarDecompose with keepIterates).
#include "gui/lessons/lesson.hpp"
#include "gui/widgets.hpp"
#include "lessons/polar.hpp"

#include <algorithm>

namespace skewlab::gui {

namespace {

/// ||Q_{i+1} - Q_i|| of both methods, the shown step highlighted.
void stepNormTable(int shownStep, const PolarResult<float>& plain, const PolarResult<float>& scaled) {
  if (!ImGui::BeginTable("norms", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) return;
  ImGui::TableSetupColumn(text::label(TextId::polar_column_step, "step").c_str());
  ImGui::TableSetupColumn(text::label(TextId::polar_column_plain, "plain").c_str());
  ImGui::TableSetupColumn(text::label(TextId::polar_column_scaled, "scaled").c_str());
  ImGui::TableHeadersRow();
  const std::size_t rows = std::max(plain.stepNorms.size(), scaled.stepNorms.size());
  for (std::size_t i = 0; i < rows; ++i) {
    ImGui::TableNextRow();
    if (static_cast<int>(i) + 1 == shownStep)
      ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, ImGui::GetColorU32(kRowHighlight));
    ImGui::TableSetColumnIndex(0);
    ImGui::Text("%zu \xE2\x86\x92 %zu", i, i + 1);
    ImGui::TableSetColumnIndex(1);
    if (i < plain.stepNorms.size()) ImGui::Text("%.3e", static_cast<double>(plain.stepNorms[i]));
    ImGui::TableSetColumnIndex(2);
    if (i < scaled.stepNorms.size()) ImGui::Text("%.3e", static_cast<double>(scaled.stepNorms[i]));
  }
  ImGui::EndTable();
}

}  // namespace

void showPolarPanel(AppState& state) {
  if (!state.selection.valid) {
    selectNodeHint();
    return;
  }
  lessons::PolarState& p = lessons::stateOf<lessons::PolarState>(state);
  const PolarResult<float>& plain = p.plain;
  const PolarResult<float>& scaled = p.scaled;
  const int last = lessons::polarIterateCount(p) - 1;
  p.step = std::clamp(p.step, 0, std::max(last, 0));
  ImGui::TextWrapped("%s", tr(TextId::polar_intro));
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  ImGui::SliderInt(text::label(TextId::polar_iterate, "iterate").c_str(), &p.step, 0, std::max(last, 0),
                   tr(TextId::polar_iterate_format));
  remember(state, "polar/iterate");
  tip(TextId::polar_iterate_tip);
  stepNormTable(p.step, plain, scaled);
  ImGui::TextUnformatted(trf(TextId::polar_summary, plain.iterations, std::string(toString(plain.status)).c_str(),
                             scaled.iterations, std::string(toString(scaled.status)).c_str())
                             .c_str());
  tip(TextId::polar_summary_tip);
}

}  // namespace skewlab::gui
