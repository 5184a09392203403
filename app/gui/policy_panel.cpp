// policy_panel: the Policy panel: core's policy catalogue grouped by family (the text's four, then
// one group per engine), a radio for the view's policy and one for the second, with their number keys
// and a tooltip of summary, formula and source; split view, compare all, ghost overlay, the chosen
// policy's summary.
// It does NOT know any policy: names and summaries are core's (policyCatalog); names are shown as
// data, summaries and family names in the current language (text::coreText).
#include "gui/panels.hpp"
#include "gui/widgets.hpp"

#include <skewlab/policy.hpp>

namespace skewlab::gui {

namespace {

void policyTable(AppState& state) {
  const auto catalog = policyCatalog();
  if (!ImGui::BeginTable("policies", 3, ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableSetupColumn("key");
  ImGui::TableSetupColumn("view");
  ImGui::TableSetupColumn("second");
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    const std::string name(catalog[i].name);
    if (i == 0 || catalog[i].family != catalog[i - 1].family) {
      // A family's header row: the catalogue keeps each family's rows together.
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(1);
      ImGui::TextColored(kMuted, "%s", text::coreText(catalog[i].family).c_str());
    }
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextColored(kMuted, "%zu", i + 1);
    ImGui::TableSetColumnIndex(1);
    if (ImGui::RadioButton(text::label(text::verbatim(name), "policy").c_str(), state.policy == name)) state.policy = name;
    remember(state, "policy/" + name);
    tip(trf(TextId::policy_summary_tip, text::coreText(catalog[i].summary).c_str(),
            text::verbatim(catalog[i].formula).c_str(), text::verbatim(catalog[i].source).c_str(), i + 1));
    ImGui::TableSetColumnIndex(2);
    if (ImGui::RadioButton("##second", state.comparePolicy == name)) state.comparePolicy = name;
    remember(state, "policy/second-" + name);
    tip(TextId::policy_second_tip);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void showPolicyPanel(AppState& state, PanelRect rect) {
  beginFixedWindow(TextId::window_policy, "policy", rect);
  policyTable(state);
  ImGui::Checkbox(text::label(TextId::policy_split_view, "split-view").c_str(), &state.splitView);
  remember(state, "policy/split-view");
  tip(TextId::policy_split_view_tip);
  const std::string all = text::label(TextId::policy_compare_all, "compare-all");
  sameLineIfFits(all.c_str());
  ImGui::Checkbox(all.c_str(), &state.compareAll);
  remember(state, "policy/compare-all");
  tip(TextId::policy_compare_all_tip);
  const std::string ghost = text::label(TextId::policy_ghost, "ghost");
  sameLineIfFits(ghost.c_str());
  ImGui::Checkbox(ghost.c_str(), &state.ghostOverlay);
  remember(state, "policy/ghost");
  tip(TextId::policy_ghost_tip);
  for (const auto& info : policyCatalog())
    if (info.name == state.policy) ImGui::TextWrapped("%s", text::coreText(info.summary).c_str());
  ImGui::End();
}

}  // namespace skewlab::gui
