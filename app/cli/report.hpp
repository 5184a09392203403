#pragma once
// Formatting of core results for the terminal and for JSON. Every number printed here is a number
// core computed; this file only formats.
#include <skewlab/conventions.hpp>
#include <skewlab/diagnostics.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace skewlab::cli {

/// A float as the shortest decimal that reads back as the same float (full float precision).
nlohmann::ordered_json jsonNumber(float value);
/// A double at full precision; non-finite values become null (JSON has no NaN).
nlohmann::ordered_json jsonNumber(double value);

/// A matrix as an array of rows, in reading order (column-vector convention).
template <int C, int R, class Scalar> nlohmann::ordered_json jsonRows(const glm::mat<C, R, Scalar>& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < R; ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int c = 0; c < C; ++c) row.push_back(jsonNumber(m[c][r]));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <int N, class Scalar> nlohmann::ordered_json jsonVector(const glm::vec<N, Scalar>& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) out.push_back(jsonNumber(v[i]));
  return out;
}

/// JSON text indented by 2, but with arrays of plain values (vectors, matrix rows) kept on one line.
std::string prettyJson(const nlohmann::ordered_json& value);

/// A number for the terminal: fixed decimals, "n/a" for NaN.
std::string fixed(double value, int decimals = 6);

/// Rows of a matrix for the terminal, each "[ a b c d ]", with `indent` before every row but the first.
template <int C, int R, class Scalar>
std::string textRows(const glm::mat<C, R, Scalar>& m, const std::string& indent, int decimals = 6) {
  std::string out;
  for (int r = 0; r < R; ++r) {
    if (r > 0) out += "\n" + indent;
    out += "[";
    for (int c = 0; c < C; ++c) {
      std::string v = fixed(double(m[c][r]), decimals);
      out += std::string(v.size() < 11 ? 11 - v.size() : 1, ' ') + v;
    }
    out += " ]";
  }
  return out;
}

/// JSON of basis diagnostics: det, axis_lengths, axis_angles_deg {xy,yz,zx}, skew_deg {xy,yz,zx}.
/// Defined for float and double.
template <class Scalar> nlohmann::ordered_json jsonDiagnostics(const BasisDiagnostics<Scalar>& d);

/// One line: "det D   axis lengths a b c   angles xy .. yz .. zx ..   skew xy .."
std::string textDiagnostics(const BasisDiagnostics<float>& d);

}  // namespace skewlab::cli
