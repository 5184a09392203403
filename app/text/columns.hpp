#pragma once
// columns: the codepoints of a UTF-8 string (the one decoder of app/text, also used for the font
// atlas's glyph set) and how many monospace cells it takes, for padding a table of names (the
// matrices lines under a frame). ASCII and other narrow characters take one cell, East Asian wide
// ones (CJK ideographs, kana, Hangul, full-width forms) two, as terminals and monospace CJK fonts do.
// It does NOT measure pixels (ImGui's CalcTextSize does) and does NOT handle combining marks
// (they count as one cell; no row or node name of the app uses them).
#include <cstddef>
#include <string_view>

namespace skewlab::text {

/// True for the East Asian Wide / Fullwidth blocks (UAX #11) the app's text can contain.
constexpr bool isWideCodepoint(unsigned c) {
  return (c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0xA4CF && c != 0x303F) || (c >= 0xAC00 && c <= 0xD7A3) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFF60) ||
         (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x20000 && c <= 0x3FFFD);
}

/// The bytes a UTF-8 sequence with lead byte `b` claims: 1 for ASCII, a stray continuation byte or
/// an invalid lead; else 2, 3 or 4.
constexpr std::size_t sequenceBytes(unsigned char b) {
  return b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 1;
}

/// The bytes of the codepoint starting at `text[i]` (i < text.size()): what its lead byte claims,
/// at most what is left of `text`.
constexpr std::size_t codepointBytes(std::string_view text, std::size_t i) {
  const std::size_t n = sequenceBytes(static_cast<unsigned char>(text[i]));
  return n < text.size() - i ? n : text.size() - i;
}

/// Calls `visit(codepoint)` for each codepoint of UTF-8 `text`, in order. A malformed or cut-off
/// sequence gives its lead byte's bits and resumes after the bytes it claimed (never past the end).
template <class Visit> constexpr void forEachCodepoint(std::string_view text, Visit visit) {
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const std::size_t n = sequenceBytes(b);
    unsigned c = n == 1 ? b : n == 2 ? (b & 0x1Fu) : n == 3 ? (b & 0x0Fu) : (b & 0x07u);
    for (std::size_t k = 1; k < n && i + k < text.size(); ++k) c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3Fu);
    visit(c);
    i += n;
  }
}

/// Monospace cells of UTF-8 `text`: sum over its codepoints of 1, or 2 for isWideCodepoint.
constexpr std::size_t displayColumns(std::string_view text) {
  std::size_t cells = 0;
  forEachCodepoint(text, [&](unsigned c) { cells += isWideCodepoint(c) ? 2 : 1; });
  return cells;
}

}  // namespace skewlab::text
