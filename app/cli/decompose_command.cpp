#include "cli/decompose_command.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"
#include "cli/matrix_text.hpp"
#include "cli/report.hpp"

#include <skewlab/decompose/affine.hpp>

#include <iostream>
#include <limits>
#include <optional>

namespace skewlab::cli {
namespace {

// The method that produced the factors, as the report names it (a fallback shows as what ran).
const char* polarMethodText(PolarMethod m) {
  switch (m) {
    case PolarMethod::quaternion: return "quaternion, Horn's 4x4 eigenvector";
    case PolarMethod::scaled: return "scaled Newton, Higham 1986";
    case PolarMethod::newton: return "Newton averaging Q <- (Q + Q^-T)/2";
  }
  return "?";
}
const char* spectralMethodText(SpectralMethod m) {
  switch (m) {
    case SpectralMethod::direct: return "direct: cubic root and cross products";
    case SpectralMethod::jacobi: return "cyclic Jacobi";
    case SpectralMethod::qr: return "QR iteration";
  }
  return "?";
}

struct DecomposeOptions {
  std::optional<std::string> matrixText;
  bool rowVector = false;
  bool useDouble = false;
  bool json = false;
  AffineOptions affine = withDiagnostics();  // it prints the residuals
};

nlohmann::ordered_json jsonQuat(const Quat<float>& q) {
  return {{"w", jsonNumber(q.w)}, {"x", jsonNumber(q.x)}, {"y", jsonNumber(q.y)}, {"z", jsonNumber(q.z)}};
}
nlohmann::ordered_json jsonQuat(const Quat<double>& q) {
  return {{"w", jsonNumber(q.w)}, {"x", jsonNumber(q.x)}, {"y", jsonNumber(q.y)}, {"z", jsonNumber(q.z)}};
}

template <class Scalar> nlohmann::ordered_json toJson(const AffineDecomposition<Scalar>& d, const DecomposeOptions& o, const ParsedMatrix& parsed) {
  const ShoemakeParts<Scalar> s = toShoemake(d);
  nlohmann::ordered_json j;
  j["status"] = std::string(toString(d.status));
  j["scalar"] = sizeof(Scalar) == sizeof(float) ? "float" : "double";
  j["input"] = {{"convention", o.rowVector ? "row-vector (transposed on input)" : "column-vector"},
                {"transposed", parsed.wasTransposed},
                {"three_by_three", parsed.wasThreeByThree}};
  j["T"] = jsonVector(d.t);
  j["X"] = jsonRows(d.X);
  j["Q"] = jsonRows(d.Q);
  j["S"] = jsonRows(d.S);
  j["F"] = jsonNumber(d.f);
  j["R"] = jsonRows(d.R);
  j["U"] = jsonRows(d.U);
  j["K"] = jsonVector(d.k);
  j["Ut"] = jsonRows(d.Ut);
  j["shoemake"] = {{"t", jsonVector(s.t)}, {"q", jsonQuat(s.q)}, {"u", jsonQuat(s.u)}, {"k", jsonVector(s.k)}, {"f", jsonNumber(s.f)}};
  j["polar"] = {{"method", std::string(toString(o.affine.polar.method))},
                {"method_used", std::string(toString(d.polarMethodUsed))},
                {"iterations", d.polarIterations},
                {"converged", d.polarConverged}};
  j["spectral"] = {{"method", std::string(toString(o.affine.spectral.method))},
                   {"method_used", std::string(toString(d.spectralMethodUsed))},
                   {"iterations", d.spectralIterations}};
  j["snuggle"] = {{"index", d.snuggleIndex}, {"angle_deg", jsonNumber(degrees(d.snuggleAngleRad))}};
  j["residuals"] = {{"reconstruction", jsonNumber(d.residuals.reconstruction)},
                    {"orthogonality", jsonNumber(d.residuals.orthogonality)},
                    {"symmetry", jsonNumber(d.residuals.symmetry)}};
  j["shear_free"] = jsonRows(recomposeShearFree(d));
  return j;
}

template <class Scalar> void printBoard(std::ostream& out, const AffineDecomposition<Scalar>& d, const DecomposeOptions& o, const ParsedMatrix& parsed) {
  const std::string pad(10, ' ');
  auto block = [&](const std::string& label, const auto& m, const std::string& note) {
    const std::string head = label + std::string(label.size() < 10 ? 10 - label.size() : 1, ' ');
    out << head << textRows(m, pad) << (note.empty() ? "" : "   " + note) << "\n";
  };
  const ShoemakeParts<Scalar> s = toShoemake(d);
  if (parsed.wasTransposed)
    out << "input read in the row-vector convention (translation in the last row) and transposed to column vectors\n";
  if (parsed.wasThreeByThree) out << "input is 3x3: the linear part X, translation 0\n";
  out << "M = T F R U K Uᵀ   (" << (sizeof(Scalar) == sizeof(float) ? "float" : "double") << ", status " << toString(d.status)
      << ")\n\n";
  out << "T  translation   t = (" << fixed(d.t.x) << ", " << fixed(d.t.y) << ", " << fixed(d.t.z) << ")\n";
  block("X  linear", d.X, "M = T X");
  out << "\npolar  X = Q S   (" << polarMethodText(d.polarMethodUsed) << ": " << d.polarIterations
      << (d.polarMethodUsed == PolarMethod::quaternion ? " root steps, " : " iterations, ")
      << (d.polarConverged ? "converged" : "NOT converged") << ")\n";;
  block("Q", d.Q, "orthogonal");
  block("S", d.S, "symmetric stretch");
  out << "\nflip   Q = F R   f = " << (d.f < 0 ? "-1 (mirror)" : "+1 (no mirror)") << "\n";
  block("R", d.R, "rotation, q = (w " + fixed(s.q.w) + ", x " + fixed(s.q.x) + ", y " + fixed(s.q.y) + ", z " + fixed(s.q.z) + ")");
  out << "\nspectral  S = U K Uᵀ   (" << spectralMethodText(d.spectralMethodUsed);
  if (d.spectralMethodUsed != SpectralMethod::direct)
    out << ": " << d.spectralIterations << (d.spectralMethodUsed == SpectralMethod::jacobi ? " sweeps" : " steps");
  out << ")\n";;
  block("U", d.U, "stretch rotation, u = (w " + fixed(s.u.w) + ", x " + fixed(s.u.x) + ", y " + fixed(s.u.y) + ", z " + fixed(s.u.z) + ")");
  out << "K  stretch   k = (" << fixed(d.k.x) << ", " << fixed(d.k.y) << ", " << fixed(d.k.z) << ")\n";
  out << "snuggle   candidate " << d.snuggleIndex << " of 24, " << fixed(degrees(d.snuggleAngleRad), 3) << " deg from the "
      << (o.affine.snuggleReference ? "given reference" : "identity") << "\n\n";
  block("T R (fK)", recomposeShearFree(d), "shear-free rebuild (F folded into K)");
  out << "\nresiduals  reconstruction " << d.residuals.reconstruction << "   orthogonality " << d.residuals.orthogonality
      << "   symmetry " << d.residuals.symmetry << "\n";
}

template <class Scalar> int decompose(const DecomposeOptions& o, const ParsedMatrix& parsed) {
  if constexpr (sizeof(Scalar) == sizeof(float)) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (std::abs(parsed.m[c][r]) > double(std::numeric_limits<float>::max()))
          throw UsageError("an entry does not fit a float; pass --double");
  }
  const AffineDecomposition<Scalar> d = affineDecompose(Mat4<Scalar>(parsed.m), o.affine);
  if (o.json) std::cout << prettyJson(toJson(d, o, parsed));
  else printBoard(std::cout, d, o, parsed);
  return kExitOk;
}

/// A method flag read by core's name parser: "unknown --polar \"x\" (expected quaternion|scaled|newton)".
template <class Method>
void addMethodOption(Parser& parser, const std::string& flag, std::optional<Method> (*parse)(std::string_view),
                     const std::string& expected, Method& target, const std::string& help) {
  parser.addValue(
      flag,
      [flag, parse, expected, &target](const std::string& v) {
        const std::optional<Method> m = parse(v);
        if (!m) throw UsageError("unknown " + flag + " \"" + v + "\" (expected " + expected + ")");
        target = *m;
      },
      help, "M");
}

}  // namespace

int runDecomposeCommand(std::vector<std::string> args) {
  DecomposeOptions o;
  Parser parser("skewlab decompose",
                "Decomposes an affine matrix as M = T F R U K Uᵀ and prints each factor:\n"
                "  T translation; X = Q S polar decomposition of the linear part; Q = F R with f = ±1 and R a\n"
                "  rotation; S = U K Uᵀ spectral decomposition of the stretch; snuggle picks the (U, K) of the 24\n"
                "  equivalent ones whose U is closest to the reference. Also prints the shear-free rebuild T R (fK).\n"
                "e.g. skewlab decompose \"2 0 0 1; 0 3 0 2; 0 0 4 3; 0 0 0 1\"",
                "A singular matrix prints its factors with status \"singular\"; a malformed one exits 2.");
  parser.addPositional("MATRIX", o.matrixText,
                       "rows in reading order separated by ';', column-vector convention: translation in\n"
                       "the last column, last row 0 0 0 1. Three rows of three give a 3x3 linear part.",
                       "more than one matrix given (quote the matrix as one argument)");
  parser.addFlag("--row-vector", o.rowVector, "read the text's convention instead (translation in the last row) and transpose");
  addMethodOption(parser, "--polar", parsePolarMethod, "quaternion|scaled|newton", o.affine.polar.method,
                  "quaternion (Horn's 4x4 eigenvector, no iteration; default), scaled (Higham's\n"
                  "scaled Newton) or newton (the text's averaging, cap 20)");
  addMethodOption(parser, "--spectral", parseSpectralMethod, "direct|jacobi|qr", o.affine.spectral.method,
                  "direct (closed-form eigenvalues and cross-product eigenvectors; default),\n"
                  "jacobi (cyclic Jacobi) or qr (the text's QR iteration)");
  parser.addValue(
      "--reference",
      [&o](const std::string& v) {
        if (v == "identity") {
          o.affine.snuggleReference.reset();
          return;
        }
        const auto q = parseNumberList(v, "--reference");
        if (q.size() != 4) throw UsageError("--reference takes identity or 4 numbers w,x,y,z");
        const Quat<double> quat(q[0], q[1], q[2], q[3]);
        const double n = glm::length(quat);
        if (!(n > 1e-12)) throw UsageError("--reference quaternion has zero length");
        o.affine.snuggleReference = glm::mat3_cast(quat / n);
      },
      "snuggle towards identity (default) or the rotation quaternion w,x,y,z", "R");
  parser.addFlag("--double", o.useDouble, "compute in double precision (default float)");
  parser.addFlag("--json", o.json, "machine-readable output, full precision");
  if (!parser.parse(std::move(args))) return kExitOk;
  if (!o.matrixText) throw UsageError("no matrix given");
  const ParsedMatrix parsed = parseMatrixText(*o.matrixText, o.rowVector);
  return o.useDouble ? decompose<double>(o, parsed) : decompose<float>(o, parsed);
}

}  // namespace skewlab::cli
