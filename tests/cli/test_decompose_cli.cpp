// `skewlab decompose` as a user runs it: every key of the JSON, known factors, and bad matrices.
#include <doctest/doctest.h>

#include "run_process.hpp"
#include "test_support.hpp"

#include <skewlab/decompose/affine.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>

using namespace skewlab;

namespace {

test::ProcessResult runSkewlab(const std::string& args) { return test::runCommand(std::string(SKEWLAB_EXE) + " " + args); }

nlohmann::json decomposeJson(const std::string& args) {
  const auto r = runSkewlab("decompose --json " + args);
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  return nlohmann::json::parse(r.out);
}

// Reading-order text of a column-vector matrix, at full double precision.
std::string matrixText(const Mat4<double>& m) {
  std::string s;
  char buf[40];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, "%.17g ", m[c][r]);
      s += buf;
    }
    s += r < 3 ? "; " : "";
  }
  return "\"" + s + "\"";
}

Mat4<double> trsKnown() {
  // T(1,2,3) * Rz(30 deg) * S(2,3,4)
  return trsMatrix(Vec3<double>(1, 2, 3), glm::angleAxis(radians(30.0), Vec3<double>(0, 0, 1)), Vec3<double>(2, 3, 4));
}

}  // namespace

TEST_CASE("decompose --json has every documented key") {
  const auto j = decomposeJson(matrixText(trsKnown()));
  for (const char* key : {"status", "T", "X", "Q", "S", "F", "R", "U", "K", "Ut", "shoemake", "polar", "spectral", "snuggle", "residuals"})
    CHECK_MESSAGE(j.contains(key), key);
  for (const char* key : {"t", "q", "u", "k", "f"}) CHECK(j["shoemake"].contains(key));
  for (const char* key : {"w", "x", "y", "z"}) CHECK(j["shoemake"]["q"].contains(key));
  for (const char* key : {"method", "iterations", "converged"}) CHECK(j["polar"].contains(key));
  for (const char* key : {"method", "iterations"}) CHECK(j["spectral"].contains(key));
  for (const char* key : {"index", "angle_deg"}) CHECK(j["snuggle"].contains(key));
  for (const char* key : {"reconstruction", "orthogonality", "symmetry"}) CHECK(j["residuals"].contains(key));
  CHECK(j["T"].size() == 3);
  CHECK(j["K"].size() == 3);
  CHECK(j["R"].size() == 3);
  CHECK(j["R"][0].size() == 3);
}

TEST_CASE("decompose: T(1,2,3) Rz(30) S(2,3,4) gives exactly those parts back, in float and double") {
  for (const char* precision : {"", "--double"}) {
    CAPTURE(precision);
    const auto j = decomposeJson(std::string(precision) + " " + matrixText(trsKnown()));
    const double tol = std::string(precision).empty() ? 64 * test::eps<float>() : 64 * test::eps<double>();
    CHECK(j["status"] == "ok");
    CHECK(j["T"][0].get<double>() == doctest::Approx(1).epsilon(tol));
    CHECK(j["T"][1].get<double>() == doctest::Approx(2).epsilon(tol));
    CHECK(j["T"][2].get<double>() == doctest::Approx(3).epsilon(tol));
    CHECK(j["F"].get<double>() == 1.0);
    CHECK(j["K"][0].get<double>() == doctest::Approx(2).epsilon(tol));
    CHECK(j["K"][1].get<double>() == doctest::Approx(3).epsilon(tol));
    CHECK(j["K"][2].get<double>() == doctest::Approx(4).epsilon(tol));
    const double c = std::cos(radians(30.0)), s = std::sin(radians(30.0));
    CHECK(j["R"][0][0].get<double>() == doctest::Approx(c).epsilon(tol));
    CHECK(j["R"][0][1].get<double>() == doctest::Approx(-s).epsilon(tol));
    CHECK(j["R"][1][0].get<double>() == doctest::Approx(s).epsilon(tol));
    CHECK(j["shoemake"]["q"]["z"].get<double>() == doctest::Approx(std::sin(radians(15.0))).epsilon(tol));
    CHECK(std::abs(j["U"][0][0].get<double>()) == doctest::Approx(1).epsilon(tol));
  }
}

TEST_CASE("decompose --json prints core's own numbers (float, bit-exact)") {
  const Mat4<double> m = trsKnown();
  const auto j = decomposeJson(matrixText(m));
  const AffineDecomposition<float> d = affineDecompose(Mat4<float>(m), withDiagnostics());  // as the CLI asks
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      CHECK(j["R"][r][c].get<float>() == d.R[c][r]);
      CHECK(j["S"][r][c].get<float>() == d.S[c][r]);
      CHECK(j["U"][r][c].get<float>() == d.U[c][r]);
    }
  CHECK(j["polar"]["iterations"] == d.polarIterations);
  CHECK(j["snuggle"]["index"] == d.snuggleIndex);
}

TEST_CASE("decompose: the mirror S(-1,1,1) Rz(30) has f = -1") {
  // X = diag(-1,1,1) Rz(30). det X = -1, so Q = X (X is orthogonal) and f = -1, R = -X:
  // R = -diag(-1,1,1) Rz(30) = diag(1,-1,-1) Rz(30), a proper rotation (det +1).
  const Mat4<double> m = Mat4<double>(glm::scale(Mat4<double>(1), Vec3<double>(-1, 1, 1))) *
                         glm::mat4_cast(glm::angleAxis(radians(30.0), Vec3<double>(0, 0, 1)));
  const auto j = decomposeJson("--double " + matrixText(m));
  CHECK(j["status"] == "ok");
  CHECK(j["F"].get<double>() == -1.0);
  const double c = std::cos(radians(30.0)), s = std::sin(radians(30.0));
  const double expected[3][3] = {{c, -s, 0}, {-s, -c, 0}, {0, 0, -1}};  // rows of diag(1,-1,-1) Rz(30)
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) CHECK(j["R"][r][col].get<double>() == doctest::Approx(expected[r][col]).epsilon(1e-12));
}

TEST_CASE("decompose: --row-vector reads the text's layout and says it transposed") {
  const auto rowVector = decomposeJson("--row-vector \"1 0 0 0; 0 1 0 0; 0 0 1 0; 5 6 7 1\"");
  CHECK(rowVector["T"] == nlohmann::json({5.0, 6.0, 7.0}));
  CHECK(rowVector["input"]["transposed"] == true);
  const auto text = runSkewlab("decompose --row-vector \"1 0 0 0; 0 1 0 0; 0 0 1 0; 5 6 7 1\"");
  CHECK(text.exitCode == 0);
  CHECK(text.out.find("transposed") != std::string::npos);
  const auto three = decomposeJson("\"2 0 0; 0 3 0; 0 0 4\"");
  CHECK(three["input"]["three_by_three"] == true);
  CHECK(three["T"] == nlohmann::json({0.0, 0.0, 0.0}));
}

TEST_CASE("decompose: a singular matrix prints its factors with status singular") {
  const auto r = runSkewlab("decompose --json \"1 0 0 0; 0 0 0 0; 0 0 1 0; 0 0 0 1\"");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "singular");
  for (const auto& row : j["R"])
    for (const auto& v : row) CHECK(v.is_number());  // finite: JSON null would mean NaN
  const auto zero = nlohmann::json::parse(runSkewlab("decompose --json \"0 0 0; 0 0 0; 0 0 0\"").out);
  CHECK(zero["status"] == "singular");
}

TEST_CASE("decompose: malformed matrices exit 2 with one line") {
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"\"1 0 0; 0 1 0\"", "expected 3 or 4 rows"},
      {"\"1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0\"", "row 4 has 3 numbers, expected 4"},
      {"\"1 0 0 0; 0 1 x 0; 0 0 1 0; 0 0 0 1\"", "\"x\" is not a number"},
      {"\"1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1 1\"", "must be 0 0 0 1"},
      {"\"1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 2\"", "perspective is out of scope"},
      {"\"1 0 0; 0 nan 0; 0 0 1\"", "is not a number"},
      {"\"1 0 0; 0 1e999 0; 0 0 1\"", "out of range"},
      {"\"1 0 0; 0 1e300 0; 0 0 1\"", "does not fit a float; pass --double"},
      {"", "no matrix given"},
      {"\"1 0 0; 0 1 0; 0 0 1\" \"1 0 0; 0 1 0; 0 0 1\"", "more than one matrix"},
      {"--polar fast \"1 0 0; 0 1 0; 0 0 1\"", "unknown --polar \"fast\""},
      {"--spectral svd \"1 0 0; 0 1 0; 0 0 1\"", "unknown --spectral \"svd\""},
      {"--reference 1,0,0 \"1 0 0; 0 1 0; 0 0 1\"", "--reference takes identity or 4 numbers"},
      {"--frob \"1 0 0; 0 1 0; 0 0 1\"", "unknown argument \"--frob\""},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const auto r = runSkewlab("decompose " + c.args);
    CHECK(r.exitCode == 2);
    CHECK(r.out.empty());
    CHECK_MESSAGE(r.err.find(c.expected) != std::string::npos, r.err);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("decompose: options reach core (methods, reference)") {
  const std::string m = matrixText(trsKnown());
  const auto newton = decomposeJson("--double --polar newton " + m);
  const auto scaled = decomposeJson("--double --polar scaled " + m);
  CHECK(newton["polar"]["method"] == "newton");
  CHECK(scaled["polar"]["method"] == "scaled");
  CHECK(newton["polar"]["iterations"].get<int>() > scaled["polar"]["iterations"].get<int>());
  const auto qr = decomposeJson("--spectral qr " + m);
  CHECK(qr["spectral"]["method"] == "qr");
  // A reference of Rz(90) picks a different one of the 24 (U, K) pairs than the identity.
  const auto ref = decomposeJson("--reference 0.70710678,0,0,0.70710678 " + m);
  CHECK(ref["snuggle"]["index"] != scaled["snuggle"]["index"]);
  const auto help = runSkewlab("decompose --help");
  for (const char* flag : {"--row-vector", "--polar", "--spectral", "--reference", "--double", "--json"})
    CHECK(help.out.find(flag) != std::string::npos);
}
