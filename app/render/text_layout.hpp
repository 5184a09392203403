#pragma once
// text_layout: fits lines of text into a panel: the view's caption and its bottom band (the
// matrices, the lesson formulas). Pure arithmetic over a text-width function, no GL and no ImGui,
// so the rules are unit-tested (tests/render/text_layout_test.cpp); the renderer applies them.
//
// The rules, for a class reading a projector from the back of the room:
//   1. the preferred size when every line fits the width;
//   2. else smaller, but never below the minimum size;
//   3. else the lines' compact form, if the caller gave one (the matrices band without the basis
//      columns), at the largest size between preferred and minimum that fits;
//   4. else, at the minimum size, each line too wide is wrapped at its field separators (runs of
//      two or more spaces; a lone "·" or "→" stays with the field before it; a field too wide
//      on its own breaks at single spaces), continuation lines indented by two spaces;
//   5. when the lines are taller than the room, whole lines are left out, the emphasised one
//      last, and a last line says how many ("(+2 more)"). One line is always kept.
// A line may still be too wide when one word is (it is clipped, never shrunk below the minimum).
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::render {

/// Width in pixels of `text` drawn at `sizePx`.
using TextWidthFn = std::function<float(std::string_view text, float sizePx)>;

struct TextFitRequest {
  std::span<const std::string> lines;
  std::span<const std::string> compactLines;  // empty, or one shorter form per line
  int emphasised = -1;                        // index of the line left out last (-1: none)
  float widthPx = 0.0f;                       // room for the widest line
  float maxHeightPx = 0.0f;                   // room for all lines, line height included
  float preferredPx = 0.0f;
  float minimumPx = 0.0f;
  float lineSpacing = 1.2f;                   // line height = round(size * lineSpacing)
};

struct FittedText {
  float sizePx = 0.0f;
  float lineHeightPx = 0.0f;
  std::vector<std::string> lines;  // as drawn, top to bottom
  bool compact = false;            // the compact forms were used
  int wrapped = 0;                 // lines that wrapped onto continuation lines
  int dropped = 0;                 // lines left out for lack of height
};

FittedText fitText(const TextFitRequest& request, const TextWidthFn& width);

/// How one panel's text was fitted when it was last drawn (the app's --dump-state reports it).
struct PanelTextReport {
  FittedText caption;
  FittedText band;  // the bottom lines; empty when the panel has none
};

/// Splits `line` into lines no wider than `widthPx` at `sizePx` by rule 4 above.
std::vector<std::string> wrapLine(const std::string& line, float widthPx, float sizePx, const TextWidthFn& width);

}  // namespace skewlab::render
