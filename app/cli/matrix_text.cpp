#include "cli/matrix_text.hpp"

#include "cli/args.hpp"

#include <string>
#include <vector>

namespace skewlab::cli {

ParsedMatrix parseMatrixText(std::string_view text, bool rowVector) {
  std::vector<std::vector<double>> rows;
  std::string normalized(text);
  for (char& c : normalized)
    if (c == '\n') c = ';';
  for (std::string_view rowText : split(normalized, ';')) {
    if (trim(rowText).empty()) continue;  // tolerate a trailing ';'
    std::vector<double> row;
    std::string token;
    auto flush = [&] {
      if (!token.empty()) {
        row.push_back(parseNumber(token, "matrix row " + std::to_string(rows.size() + 1)));
        token.clear();
      }
    };
    for (char c : rowText) {
      if (c == ' ' || c == '\t' || c == ',' || c == '\r') flush();
      else token += c;
    }
    flush();
    rows.push_back(std::move(row));
  }
  if (rows.size() != 3 && rows.size() != 4)
    throw UsageError("expected 3 or 4 rows separated by ';', got " + std::to_string(rows.size()));
  const std::size_t n = rows.size();
  for (std::size_t r = 0; r < n; ++r)
    if (rows[r].size() != n)
      throw UsageError("row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) + " numbers, expected " +
                       std::to_string(n) + " (a " + std::to_string(n) + "x" + std::to_string(n) + " matrix)");
  ParsedMatrix out;
  out.wasThreeByThree = n == 3;
  out.wasTransposed = rowVector;
  // rows[r][c] is reading order; in the row-vector convention the matrix is the transpose.
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) {
      const int col = static_cast<int>(rowVector ? r : c), row = static_cast<int>(rowVector ? c : r);
      out.m[col][row] = rows[r][c];
    }
  if (n == 4) {
    const bool affine = out.m[0][3] == 0.0 && out.m[1][3] == 0.0 && out.m[2][3] == 0.0 && out.m[3][3] == 1.0;
    if (!affine)
      throw UsageError(std::string(rowVector ? "the last column" : "the last row") +
                       " must be 0 0 0 1 (an affine matrix; perspective is out of scope" +
                       (rowVector ? ")" : "; for the text's row-vector layout pass --row-vector)"));
  }
  return out;
}

}  // namespace skewlab::cli
