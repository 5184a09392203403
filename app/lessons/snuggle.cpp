// snuggle: the Snuggle lesson's model (see snuggle.hpp): core's snuggled decomposition of the
// selected node against the chosen reference, the table's row text, and the view: the skewed world
// matrix (dashed) and its shear-free rebuild T·R·diag(f k).
// It does NOT choose or sign anything: candidates and angles are core's (kSnuggleCandidates,
// affineDecompose with diagnostics, TemporalSnuggle).
#include "lessons/snuggle.hpp"

#include "lessons/lesson.hpp"
#include "lessons/view_node.hpp"
#include "text/number_format.hpp"

namespace skewlab::lessons {

using text::TextId;

SnuggleRowText snuggleRowText(int i, bool chosen) {
  const SnuggleCandidateTerms& c = snuggleCandidateTerms(i);  // core's table: axes and signs
  SnuggleRowText row;
  row.index = (chosen ? "\xE2\x86\x92 " : "") + std::to_string(i);
  for (int j = 0; j < 3; ++j) {
    row.axes += "xyz"[c.axis[static_cast<std::size_t>(j)]];
    row.signs += c.sign[static_cast<std::size_t>(j)] > 0 ? '+' : '-';
  }
  return row;
}

namespace {

void evaluateSnuggle(Workspace& w, bool inputsChanged) {
  SnuggleState& sn = stateOf<SnuggleState>(w);
  if (!w.selection.valid || (!inputsChanged && sn.evaluatedWithPrevious == sn.previousFrameReference)) return;
  const Mat4<float>& m = w.world.world[static_cast<std::size_t>(w.selected)];
  AffineOptions options = withDiagnostics();  // the Snuggle table shows all 24 candidate angles
  if (sn.previousUNode != w.selected) sn.history.reset();  // a new selection starts from I
  if (sn.previousFrameReference) options.snuggleReference = sn.history.reference();
  sn.snuggled = affineDecompose(m, options);
  sn.shearFree = recomposeShearFree(sn.snuggled);
  sn.history.record(sn.snuggled);  // core's rule: a not_finite result leaves no reference
  sn.previousUNode = w.selected;
  sn.evaluatedWithPrevious = sn.previousFrameReference;
}

/// The skewed world matrix (dashed) and its shear-free rebuild T·R·diag(f k).
LessonView snuggleView(const Workspace& w) {
  const auto& node = w.scene.hierarchy[w.selected];
  const Mat4<float>& world = w.world.world[static_cast<std::size_t>(w.selected)];
  const SnuggleState& sn = stateOf<SnuggleState>(w);
  const AffineDecomposition<float>& d = sn.snuggled;
  render::FrameDesc f;
  f.nodes.push_back(viewNode(text::trf(TextId::view_snuggle_skewed_node, node.name.c_str()), world, node.shape, w.selected, true));
  f.nodes.push_back(viewNode(node.name, sn.shearFree, node.shape, w.selected, false));
  f.caption = text::trf(sn.previousFrameReference ? TextId::view_snuggle_caption_previous : TextId::view_snuggle_caption_identity,
                        node.name.c_str(), d.snuggleIndex);
  f.panelLines.push_back(text::trf(TextId::view_snuggle_line, text::formatShown("%.3f", d.k.x).c_str(),
                                   text::formatShown("%.3f", d.k.y).c_str(), text::formatShown("%.3f", d.k.z).c_str()));
  LessonView view;
  view.panels.push_back(std::move(f));
  return view;
}

std::unique_ptr<LessonState> makeSnuggleState() { return std::make_unique<SnuggleState>(); }

}  // namespace

extern const LessonModel kSnuggleLesson;
const LessonModel kSnuggleLesson{"snuggle",   TextId::lesson_snuggle_title, TextId::lesson_snuggle_help, makeSnuggleState,
                                 evaluateSnuggle, snuggleView,              nullptr,                     nullptr,
                                 nullptr,     {},  nullptr};

}  // namespace skewlab::lessons
