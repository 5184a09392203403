// Hierarchy accumulation: the abc lesson's known values, chain vs TRS properties, and the flat
// O(N) pass against the text's recursive GetWorldMatrix.
#include <doctest/doctest.h>

#include "test_support.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/policies/chain.hpp>
#include <skewlab/policies/trs.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

using namespace skewlab;
using skewlab::test::eps;

namespace {

// The source text's GetWorldMatrix, kept here only as a cross-check: it recomputes every ancestor
// for every node (O(N * depth)). Written in this library's column-vector order: Parent * Local.
template <class Scalar> Mat4<Scalar> recursiveWorld(const HierarchyT<Scalar>& h, NodeIndex i) {
  const Mat4<Scalar> local = toMatrix(h[i].local);
  if (h[i].parent == kNoParent) return local;
  return recursiveWorld(h, h[i].parent) * local;
}

template <class Scalar> Scalar maxEntry(const Mat4<Scalar>& m) {
  Scalar out = 1;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out = std::max(out, std::abs(m[c][r]));
  return out;
}

}  // namespace

TEST_CASE("abc under chain: B is skewed, exactly as derived by hand") {
  // B_world = S(2,1,1) * T(2,2,0) * Rz(38).
  //   translation: S * (2,2,0) = (4,2,0).
  //   x axis = S * (cos38, sin38, 0) = (2 cos38, sin38, 0); y axis = S * (-sin38, cos38, 0) = (-2 sin38, cos38, 0).
  //   |x| = sqrt(4 cos^2 38 + sin^2 38) = sqrt(1 + 3 cos^2 38) = 1.692005...
  //   |y| = sqrt(4 sin^2 38 + cos^2 38) = sqrt(1 + 3 sin^2 38) = 1.461888...
  //   x.y = -4 sin cos + sin cos = -3 sin38 cos38 = -1.5 sin76, so angle(x,y) = acos(-1.5 sin76 / (|x||y|)) = 126.04 deg.
  //   det = 2 * 1 * 1 = 2 (a rotation does not change volume).
  const Scene abc = *makePreset("abc");
  const auto world = evaluateWorld(abc.hierarchy.cast<double>(), "chain").world;
  const NodeIndex b = *abc.hierarchy.find("B");
  const double c = std::cos(radians(38.0)), s = std::sin(radians(38.0));
  const double lx = std::sqrt(1 + 3 * c * c), ly = std::sqrt(1 + 3 * s * s);
  const double angle = degrees(std::acos(-3 * s * c / (lx * ly)));
  // B's local rotation comes from float input (the preset is float): 38 deg rounds to a float and
  // the quaternion carries float error, so compare at float resolution: 16 float eps.
  const double tol = 16 * eps<float>();
  const auto d = diagnoseBasis(world[b]);
  CHECK(translationPart(world[b]).x == doctest::Approx(4.0).epsilon(tol));
  CHECK(translationPart(world[b]).y == doctest::Approx(2.0).epsilon(tol));
  CHECK(std::abs(translationPart(world[b]).z) <= tol);
  CHECK(d.axisLengths.x == doctest::Approx(lx).epsilon(tol));
  CHECK(d.axisLengths.y == doctest::Approx(ly).epsilon(tol));
  CHECK(d.angleXYDeg == doctest::Approx(angle).epsilon(tol));
  CHECK(d.angleXYDeg == doctest::Approx(126.044).epsilon(1e-5));  // the figure quoted in the README
  CHECK(d.det == doctest::Approx(2.0).epsilon(tol));
}

TEST_CASE("abc under trs: B is a rotated 2x1 box, no skew") {
  // P_w = 0 + I * ((2,1,1) ⊙ (2,2,0)) = (4,2,0);  R_w = Rz(38);  S_w = (2,1,1).
  const Scene abc = *makePreset("abc");
  const auto world = evaluateWorld(abc.hierarchy.cast<double>(), "trs").world;
  const NodeIndex b = *abc.hierarchy.find("B");
  const double tol = 16 * eps<float>();
  const auto d = diagnoseBasis(world[b]);
  CHECK(translationPart(world[b]).x == doctest::Approx(4.0).epsilon(tol));
  CHECK(translationPart(world[b]).y == doctest::Approx(2.0).epsilon(tol));
  CHECK(d.axisLengths.x == doctest::Approx(2.0).epsilon(tol));
  CHECK(d.axisLengths.y == doctest::Approx(1.0).epsilon(tol));
  CHECK(d.angleXYDeg == doctest::Approx(90.0).epsilon(tol));
  // The x axis points along 38 degrees.
  CHECK(degrees(std::atan2(world[b][0][1], world[b][0][0])) == doctest::Approx(38.0).epsilon(tol));
}

TEST_CASE("uniform preset: chain and trs agree, no skew anywhere") {
  const Scene u = *makePreset("uniform");
  const auto chain = evaluateWorld(u.hierarchy, "chain").world;
  const auto trs = evaluateWorld(u.hierarchy, "trs").world;
  for (NodeIndex i = 0; i < u.hierarchy.size(); ++i) {
    CHECK(test::maxAbsDiff(chain[i], trs[i]) <= 16 * eps<float>() * maxEntry(chain[i]));
    CHECK(diagnoseBasis(chain[i]).angleXYDeg == doctest::Approx(90.0).epsilon(1e-5));
  }
}

TEST_CASE("mirror and deep presets: det sign and compounding skew") {
  const Scene m = *makePreset("mirror");
  const auto mw = evaluateWorld(m.hierarchy, "chain").world;
  for (const auto& w : mw) CHECK(diagnoseBasis(w).det < 0);
  const Scene deep = *makePreset("deep");
  CHECK(deep.hierarchy.size() == 8);
  CHECK(deep.hierarchy.depth(7) == 7);
  const auto dw = evaluateWorld(deep.hierarchy, "chain").world;
  // Skew grows down the chain under the matrix chain; the TRS chain keeps every basis orthogonal.
  CHECK(std::abs(diagnoseBasis(dw[7]).skewXYDeg) > std::abs(diagnoseBasis(dw[1]).skewXYDeg));
  const auto tw = evaluateWorld(deep.hierarchy, "trs").world;
  for (const auto& w : tw) CHECK(std::abs(diagnoseBasis(w).skewXYDeg) <= 1e-3);
}

TEST_CASE_TEMPLATE("property: chain == trs when every scale is uniform", Scalar, float, double) {
  test::Random rng(20261214);
  for (int trial = 0; trial < 200; ++trial) {
    const auto h = rng.hierarchy<Scalar>(24, /*uniformScales=*/true);
    const auto chain = evaluateWorld(h, "chain").world;
    const auto trs = evaluateWorld(h, "trs").world;
    for (NodeIndex i = 0; i < h.size(); ++i) {
      // Each level adds a few roundings per entry to both routes (a 4x4 product vs a quaternion
      // product plus a rotate): 32 eps per level of depth, relative to the largest entry.
      const Scalar tol = Scalar(32) * eps<Scalar>() * Scalar(h.depth(i) + 1) * maxEntry(chain[i]);
      REQUIRE(test::maxAbsDiff(chain[i], trs[i]) <= tol);
    }
  }
}

TEST_CASE_TEMPLATE("property: chain != trs once a non-uniform parent has a rotated child", Scalar, float, double) {
  test::Random rng(4242);
  for (int trial = 0; trial < 200; ++trial) {
    HierarchyT<Scalar> h;
    TransformT<Scalar> parent = rng.transform<Scalar>(true);
    parent.scale = {Scalar(rng.logUniform(1.5, 3)), Scalar(rng.logUniform(0.3, 0.7)), Scalar(1)};
    h.add("parent", "", parent);
    TransformT<Scalar> childT = rng.transform<Scalar>(true);
    // A rotation about z by 10..80 degrees never maps the parent's x/y scale axes onto themselves.
    childT.rotation = glm::angleAxis(Scalar(radians(rng.uniform(10, 80))), Vec3<Scalar>(0, 0, 1));
    h.add("child", "parent", childT);
    const auto chain = evaluateWorld(h, "chain").world;
    const auto trs = evaluateWorld(h, "trs").world;
    CHECK(test::maxAbsDiff(Mat4<Scalar>(linearPart(chain[1])), Mat4<Scalar>(linearPart(trs[1]))) > Scalar(1e-2));
    // The chain's child basis is skewed; the TRS child basis is orthogonal.
    CHECK(std::abs(diagnoseBasis(chain[1]).skewXYDeg) > Scalar(0.5));
    CHECK(std::abs(diagnoseBasis(trs[1]).skewXYDeg) < Scalar(1e-2));
    // Translations agree: P_w = P_p + R_p (S_p ⊙ P_c) is exactly what the matrix chain does to the origin.
    CHECK(glm::length(translationPart(chain[1]) - translationPart(trs[1])) <=
          Scalar(32) * eps<Scalar>() * (Scalar(1) + glm::length(translationPart(chain[1]))));
  }
}

TEST_CASE_TEMPLATE("property: the flat O(N) pass equals the recursive reference", Scalar, float, double) {
  test::Random rng(777);
  for (int trial = 0; trial < 100; ++trial) {
    const auto h = rng.hierarchy<Scalar>(40, false);
    const auto chain = evaluateWorld(h, "chain").world;
    for (NodeIndex i = 0; i < h.size(); ++i) {
      // Same products in the same order: bit-identical.
      REQUIRE(chain[i] == recursiveWorld(h, i));
    }
  }
}

TEST_CASE("hierarchy invariants are enforced") {
  Hierarchy h;
  h.add("A", "", Transform{});
  CHECK_THROWS_AS(h.add("A", "", Transform{}), HierarchyError);
  CHECK_THROWS_AS(h.add("B", "missing", Transform{}), HierarchyError);
  CHECK_THROWS_AS(h.add("", "", Transform{}), HierarchyError);
  CHECK_THROWS_AS(h.add(NodeT<float>{"C", 5, {}, {}, {}}), HierarchyError);
  CHECK(h.size() == 1);
}

TEST_CASE("policy catalogue lists chain and trs and makes them by name") {
  bool chain = false, trs = false;
  for (const auto& p : policyCatalog()) {
    chain = chain || p.name == "chain";
    trs = trs || p.name == "trs";
    auto made = makePolicy<float>(p.name);
    REQUIRE(made);
    CHECK(made->name() == p.name);
  }
  CHECK(chain);
  CHECK(trs);
  CHECK_FALSE(makePolicy<double>("no-such-policy"));
  CHECK_THROWS_AS(evaluateWorld(Hierarchy{}, "no-such-policy"), std::invalid_argument);
}

TEST_CASE("hierarchy name index: find, rename and reserve keep names unique and lookups right") {
  Hierarchy h;
  h.reserve(1000);
  for (int i = 0; i < 1000; ++i) h.add("n" + std::to_string(i), i == 0 ? "" : "n" + std::to_string(i - 1), Transform{});
  REQUIRE(h.size() == 1000);
  for (int i = 0; i < 1000; i += 37) CHECK(h.find("n" + std::to_string(i)) == std::optional<NodeIndex>(i));
  CHECK_FALSE(h.find("n1000"));
  h.rename(5, "five");
  CHECK(h[5].name == "five");
  CHECK(h.find("five") == std::optional<NodeIndex>(5));
  CHECK_FALSE(h.find("n5"));
  h.add("n5", "five", Transform{});  // the old name is free again
  CHECK(h.find("n5") == std::optional<NodeIndex>(1000));
  CHECK(h[1000].parent == 5);
  h.rename(5, "five");  // to its own name: a no-op
  CHECK(h.find("five") == std::optional<NodeIndex>(5));
  CHECK_THROWS_AS(h.rename(5, "n6"), HierarchyError);  // taken
  CHECK_THROWS_AS(h.rename(5, ""), HierarchyError);
  CHECK_THROWS_AS(h.rename(-1, "x"), HierarchyError);
  CHECK_THROWS_AS(h.rename(h.size(), "x"), HierarchyError);
  CHECK(h.find("five") == std::optional<NodeIndex>(5));  // failed renames change nothing
  CHECK(h[5].name == "five");
  // Copies and casts carry the index.
  const Hierarchy copy = h;
  CHECK(copy.find("five") == std::optional<NodeIndex>(5));
  const HierarchyT<double> d = h.cast<double>();
  CHECK(d.find("five") == std::optional<NodeIndex>(5));
  CHECK(d.find("n999") == std::optional<NodeIndex>(999));
}

TEST_CASE("hierarchy: building 200000 nodes through add() is linear (name index, not a scan)") {
  // With the old linear find this is ~2e10 string comparisons (minutes); with the index, well under 1 s.
  Hierarchy h;
  h.reserve(200000);
  for (int i = 0; i < 200000; ++i) h.add("n" + std::to_string(i), "", Transform{});
  CHECK(h.size() == 200000);
  CHECK(h.find("n199999") == std::optional<NodeIndex>(199999));
}
