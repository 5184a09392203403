// lesson_scene: the start-up lesson's panel, Matrices: the selected node's local and world
// matrices, every factor of core's affineDecompose, and where the 16 floats sit in memory. Its
// view is the plain scene view (app/lessons/scene.cpp).
// It does NOT compute anything: matrices come from core (toMatrix, policies, affineDecompose).
#include "gui/lessons/lesson.hpp"
#include "gui/widgets.hpp"

#include <skewlab/policy.hpp>
#include <skewlab/transform.hpp>

#include <glm/gtc/type_ptr.hpp>

namespace skewlab::gui {

namespace {

/// The two conventions: column vectors (skewlab's) or row vectors (the source text's).
void conventionSwitch(AppState& state) {
  const bool transposed = state.rowVectorView;
  if (ImGui::RadioButton(text::label(TextId::matrices_column_vectors, "column-vectors").c_str(), !transposed))
    state.rowVectorView = false;
  tip(TextId::matrices_column_vectors_tip);
  const std::string rowLabel = text::label(TextId::matrices_row_vectors, "row-vectors");
  sameLineIfFits(rowLabel.c_str());
  if (ImGui::RadioButton(rowLabel.c_str(), transposed)) state.rowVectorView = true;
  remember(state, "matrices/row-vectors");
  tip(TextId::matrices_row_vectors_tip);
  ImGui::PushStyleColor(ImGuiCol_Text, transposed ? kHighlight : kMuted);
  ImGui::TextWrapped("%s", transposed ? text::tr(TextId::matrices_shown_transposed) : text::tr(TextId::matrices_column_convention));
  ImGui::PopStyleColor();
}

void localAndWorld(AppState& state, const Hierarchy::Node& node, bool transposed) {
  const Mat4<float> local = toMatrix(node.local);
  const Mat4<float>& world = state.world.world[static_cast<std::size_t>(state.selected)];
  if (!ImGui::CollapsingHeader(text::label(TextId::matrices_local_and_world, "local-and-world").c_str(),
                               ImGuiTreeNodeFlags_DefaultOpen))
    return;
  ImGui::TextUnformatted(trf(transposed ? TextId::matrices_local_transposed : TextId::matrices_local, node.name.c_str()).c_str());
  matrixTable<4, 4>("local", local, transposed);
  basisLine(local);
  // The rule this node's world follows: its inherit override where the policy applies it.
  const std::string& rule = !node.inherit.empty() && nodeInheritError(state.policy, node.inherit).empty() ? node.inherit : state.policy;
  ImGui::TextUnformatted(
      trf(transposed ? TextId::matrices_world_transposed : TextId::matrices_world, node.name.c_str(), rule.c_str()).c_str());
  matrixTable<4, 4>("world", world, transposed);
  basisLine(world);
}

void factorsOfWorld(const AppState& state, bool transposed) {
  const lessons::SelectionResult& l = state.selection;
  if (!l.valid || !ImGui::CollapsingHeader(text::label(TextId::matrices_factors, "factors").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
    return;
  const AffineDecomposition<float>& d = l.decomposition;
  ImGui::TextWrapped("%s", trf(TextId::matrices_factors_summary, std::string(toString(d.status)).c_str(),
                               static_cast<double>(d.f), d.polarIterations)
                               .c_str());
  tip(TextId::matrices_factors_tip);
  ImGui::TextUnformatted(tr(TextId::matrices_factor_t));
  matrixTable<4, 4>("T", d.T, transposed);
  factor3("F", "F", TextId::matrices_factor_f, d.F, transposed);
  factor3("R", "R", TextId::matrices_factor_r, d.R, transposed);
  factor3("U", "U", TextId::matrices_factor_u, d.U, transposed);
  factor3("K", "K", TextId::matrices_factor_k, d.K, transposed);
  factor3("U\xE1\xB5\x80", "U\xE1\xB5\x80",  // Uᵀ (U+1D40 MODIFIER LETTER CAPITAL T)
          TextId::matrices_factor_ut, d.Ut, transposed);
  factor3("Q", "Q", TextId::matrices_factor_q, d.Q, transposed);
  factor3("S", "S", TextId::matrices_factor_s, d.S, transposed);
}

/// A 4x4 grid of storage indices; the translation's cells highlighted.
void memoryGrid(const char* id, bool columnMajor, bool transposedMatrix) {
  if (!ImGui::BeginTable(id, 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) return;
  for (int r = 0; r < 4; ++r) {
    ImGui::TableNextRow();
    for (int c = 0; c < 4; ++c) {
      ImGui::TableSetColumnIndex(c);
      const int index = columnMajor ? c * 4 + r : r * 4 + c;
      const bool translation = transposedMatrix ? (r == 3 && c < 3) : (c == 3 && r < 3);
      if (translation) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, ImGui::GetColorU32(kRowHighlight));
      ImGui::Text("[%2d]", index);
    }
  }
  ImGui::EndTable();
}

void memoryOrder(AppState& state) {
  const bool open = ImGui::CollapsingHeader(text::label(TextId::matrices_memory_order, "memory-order").c_str());
  remember(state, "matrices/memory-order");
  if (!open) return;
  const Mat4<float>& world = state.world.world[static_cast<std::size_t>(state.selected)];
  ImGui::TextWrapped("%s", tr(TextId::matrices_memory_intro));
  ImGui::TextUnformatted(tr(TextId::matrices_column_major));
  memoryGrid("cm", true, false);
  ImGui::TextUnformatted(tr(TextId::matrices_row_major_transposed));
  memoryGrid("rm", false, true);
  ImGui::TextColored(kMuted, "%s", tr(TextId::matrices_row_major_wrong));
  memoryGrid("rmM", false, false);
  const float* flat = glm::value_ptr(world);
  ImGui::TextUnformatted(
      trf(TextId::matrices_flat, fmt("%.3f", flat[12]).c_str(), fmt("%.3f", flat[13]).c_str(), fmt("%.3f", flat[14]).c_str())
          .c_str());
  tip(TextId::matrices_flat_tip);
}

}  // namespace

void showMatricesPanel(AppState& state) {
  if (!hasSelection(state)) {
    selectNodeHint();
    return;
  }
  const auto& node = state.scene.hierarchy[state.selected];
  conventionSwitch(state);
  localAndWorld(state, node, state.rowVectorView);
  factorsOfWorld(state, state.rowVectorView);
  memoryOrder(state);
}

}  // namespace skewlab::gui
