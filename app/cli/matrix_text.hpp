#pragma once
// Parsing a matrix typed on the command line: "m00 m01 m02 m03; m10 ...; ...".
// What it does NOT do: decompose or validate numerically (singular input is fine here).
#include <skewlab/conventions.hpp>

#include <string_view>

namespace skewlab::cli {

/// A parsed 4x4 affine matrix in the column-vector convention.
struct ParsedMatrix {
  Mat4<double> m{1.0};
  bool wasThreeByThree = false;  // three rows of three: a linear part, translation 0
  bool wasTransposed = false;    // read with --row-vector (the text's convention) and transposed
};

/// Rows in reading order separated by ';' or newlines; entries by spaces, tabs or commas.
/// Column-vector convention: translation in the last column, last row 0 0 0 1. With rowVector, the
/// text's convention is read instead (translation in the last row, last column 0 0 0 1) and the
/// matrix is transposed. Throws UsageError with one line: wrong row/column count, a non-number, a
/// non-finite number, or a perspective row (not 0 0 0 1; perspective is out of scope).
ParsedMatrix parseMatrixText(std::string_view text, bool rowVector);

}  // namespace skewlab::cli
