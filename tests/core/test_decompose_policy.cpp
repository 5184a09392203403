// The decompose / decompose-temporal inheritance policies: registry rows, the non-uniform-scale
// test, state handling, and the source text's A/B scene swept through theta = 0..90 degrees.
#include "test_decompose_helpers.hpp"

#include "hierarchy.hpp"
#include "policies/chain.hpp"
#include "policies/decompose.hpp"
#include "policies/trs.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>


using namespace skewlab;
using namespace skewlab::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Scene A (scale (2,1,1)) with child B (position (2,2,0), rotation theta about z).
template <class Scalar> HierarchyT<Scalar> abcScene() {
  HierarchyT<Scalar> h;
  TransformT<Scalar> a;
  a.scale = Vec3<Scalar>(Scalar(2), Scalar(1), Scalar(1));
  h.add("A", "", a);
  TransformT<Scalar> b;
  b.position = Vec3<Scalar>(Scalar(2), Scalar(2), Scalar(0));
  h.add("B", "A", b);
  return h;
}

template <class Scalar> void setTheta(HierarchyT<Scalar>& h, double thetaRad) {
  h[1].local.rotation = Quat<Scalar>(glm::angleAxis(thetaRad, Vec3<double>(0, 0, 1)));
}

template <class Scalar> Mat4<double> expectedWorld(const Mat3<double>& linear) {
  Mat4<double> m(linear);
  m[3] = Vec4<double>(4, 2, 0, 1);  // A maps B's position (2,2,0) to (4,2,0) under every policy
  return m;
}

}  // namespace

TEST_CASE("decompose policies are registered") {
  for (std::string_view name : {DecomposePolicy<float>::kName, TemporalDecomposePolicy<float>::kName}) {
    auto f = makePolicy<float>(name);
    auto d = makePolicy<double>(name);
    REQUIRE(f);
    REQUIRE(d);
    CHECK(f->name() == name);
    CHECK(d->name() == name);
    const auto catalog = policyCatalog();
    CHECK(std::any_of(catalog.begin(), catalog.end(), [&](const PolicyInfo& p) { return p.name == name; }));
  }
  CHECK(std::string(DecomposePolicy<double>::kName) == "decompose");
  CHECK(std::string(TemporalDecomposePolicy<double>::kName) == "decompose-temporal");
}

TEST_CASE_TEMPLATE("hasNonUniformScale", Scalar, float, double) {
  Random rnd(41);
  const Mat3<double> r = rnd.rotationMatrix();
  auto world = [](const Mat3<double>& l) { return Mat4<Scalar>(Mat4<double>(l)); };
  CHECK_FALSE(hasNonUniformScale(world(r)));
  CHECK_FALSE(hasNonUniformScale(world(r * 3.0)));
  CHECK_FALSE(hasNonUniformScale(world(r * diag3(-2, 2, 2))));  // a uniformly scaled mirror
  CHECK_FALSE(hasNonUniformScale(world(r * 1e30)));
  CHECK_FALSE(hasNonUniformScale(world(Mat3<double>(0.0))));
  CHECK(hasNonUniformScale(world(diag3(2, 1, 1))));
  CHECK(hasNonUniformScale(world(r * diag3(1, 1, 1 + 1e-4))));
  Mat3<double> sheared(1.0);
  sheared[1][0] = 0.1;
  CHECK(hasNonUniformScale(world(sheared)));
  Mat4<Scalar> bad(Scalar(1));
  bad[0][0] = std::numeric_limits<Scalar>::quiet_NaN();
  CHECK(hasNonUniformScale(bad));
}

TEST_CASE_TEMPLATE("decompose policies: uniform parents are left alone, shear is removed", Scalar, float, double) {
  const double eps = double(test::eps<Scalar>());
  HierarchyT<Scalar> h;
  TransformT<Scalar> root;
  root.scale = Vec3<Scalar>(Scalar(3));
  root.rotation = quatFromEulerXYZ(Vec3<Scalar>(Scalar(0.1), Scalar(0.2), Scalar(0.3)));
  h.add("root", "", root);
  TransformT<Scalar> child;
  child.scale = Vec3<Scalar>(Scalar(1), Scalar(2), Scalar(1));
  child.rotation = quatFromEulerXYZ(Vec3<Scalar>(Scalar(0), Scalar(0), Scalar(0.5)));
  child.position = Vec3<Scalar>(Scalar(1), Scalar(0), Scalar(0));
  h.add("child", "root", child);
  TransformT<Scalar> grandchild;
  grandchild.rotation = quatFromEulerXYZ(Vec3<Scalar>(Scalar(0.7), Scalar(0), Scalar(0.4)));
  h.add("grandchild", "child", grandchild);
  const auto chain = MatrixChainPolicy<Scalar>().evaluate(h).world;
  for (std::string_view name : {"decompose", "decompose-temporal"}) {
    const auto w = makePolicy<Scalar>(name)->evaluate(h).world;
    // root and child: parents are uniform (or absent), so the chain product is kept bit for bit.
    CHECK(w[0] == chain[0]);
    CHECK(w[1] == chain[1]);
    // grandchild: parent "child" is non-uniform; the chain would shear it, the policy must not.
    const Mat3<double> l(w[2]);
    CHECK(std::abs(glm::dot(l[0], l[1])) <= 64 * eps * 9);
    CHECK(std::abs(glm::dot(l[0], l[2])) <= 64 * eps * 9);
    CHECK(std::abs(glm::dot(l[1], l[2])) <= 64 * eps * 9);
    const Mat3<double> c(chain[2]);
    CHECK(std::abs(glm::dot(c[0], c[1])) + std::abs(glm::dot(c[0], c[2])) + std::abs(glm::dot(c[1], c[2])) > 0.1);
    CHECK(Vec3<double>(w[2][3]) == Vec3<double>(chain[2][3]));  // translation is read off exactly
  }
}

TEST_CASE_TEMPLATE("abc sweep: B's world under trs, decompose and decompose-temporal, theta = 0..90 deg", Scalar,
                   float, double) {
  // Analysis (checked below). Chain: X = diag(2,1,1) Rz(t). Its polar factors are Q = Rz(t) and
  // S = Rz(-t) diag(2,1,1) Rz(t) (check: Q S = X, S symmetric PD), so R = Rz(t) for every t and the
  // stretch 2 lies along U e_x = Rz(-t) e_x. Identity-referenced snuggle picks between U = Rz(-t)
  // with k = (2,1,1) (angle t) and U = Rz(90 - t) with k = (1,2,1) (angle 90 - t): the former below
  // 45 deg, the latter above; at exactly 45 it is a tie decided by Jacobi's rounding. Rebuilt
  // T R diag(k): below 45 deg Rz(t) diag(2,1,1) = TRS exactly; above, Rz(t) diag(1,2,1): B's x axis
  // has length 1 and y axis length 2, i.e. B's long side jumps by 90 degrees at t = 45; at t = 90
  // that equals the chain product (which has no shear there). Temporal snuggle keeps k = (2,1,1)
  // from t = 0 on, so it equals TRS for the whole sweep.
  const double eps = double(test::eps<Scalar>());
  const double tol = 64 * eps * 3;  // matrices of norm ~3 built by a few products; 64 eps
  HierarchyT<Scalar> h = abcScene<Scalar>();
  TrsChainPolicy<Scalar> trs;
  MatrixChainPolicy<Scalar> chain;
  DecomposePolicy<Scalar> decompose;
  TemporalDecomposePolicy<Scalar> temporal;
  Mat4<double> previousDecompose(1.0), previousTemporal(1.0);
  int decomposeJumps = 0, temporalJumps = 0;
  const double step = kPi / 180;
  for (int deg = 0; deg <= 90; ++deg) {
    const double theta = deg * step;
    setTheta(h, theta);
    const Mat4<double> wTrs(trs.evaluate(h).world[1]);
    const Mat4<double> wChain(chain.evaluate(h).world[1]);
    const Mat4<double> wDec(decompose.evaluate(h).world[1]);
    const Mat4<double> wTmp(temporal.evaluate(h).world[1]);
    CAPTURE(deg);
    const Mat4<double> trsExpected = expectedWorld<Scalar>(rotZ(theta) * diag3(2, 1, 1));
    const Mat4<double> swapped = expectedWorld<Scalar>(rotZ(theta) * diag3(1, 2, 1));
    CHECK(frobenius<double>(wTrs - trsExpected) <= tol);
    CHECK(frobenius<double>(wTmp - trsExpected) <= tol);  // temporal == TRS throughout
    if (deg < 45) CHECK(frobenius<double>(wDec - trsExpected) <= tol);
    if (deg > 45) CHECK(frobenius<double>(wDec - swapped) <= tol);
    if (deg == 45) CHECK(std::min(frobenius<double>(wDec - trsExpected), frobenius<double>(wDec - swapped)) <= tol);
    // Chain vs TRS: equal only at theta = 0 (elsewhere the chain's basis is sheared or, at 90,
    // stretched along the other axis).
    if (deg == 0) CHECK(frobenius<double>(wChain - wTrs) <= tol);
    if (deg > 0) CHECK(frobenius<double>(wChain - wTrs) > 0.01);
    if (deg == 90) CHECK(frobenius<double>(wDec - wChain) <= tol);
    // Continuity: d/dt of Rz(t) diag(2,1,1) has Frobenius norm sqrt(5); a 1-degree step moves the
    // matrix by <= sqrt(5) * step; anything above 0.1 is a jump.
    if (deg > 0) {
      if (frobenius<double>(wDec - previousDecompose) > 0.1) ++decomposeJumps;
      if (frobenius<double>(wTmp - previousTemporal) > 0.1) ++temporalJumps;
      CHECK(frobenius<double>(wTmp - previousTemporal) <= std::sqrt(5.0) * step + tol);
    }
    previousDecompose = wDec;
    previousTemporal = wTmp;
    if (deg % 15 == 0 || deg == 45) {
      const Mat3<double> l(wDec);
      const std::string line = std::string(sizeof(Scalar) == 4 ? "float" : "double") + " theta " +
                               std::to_string(deg) + ": decompose |x| " + std::to_string(glm::length(l[0])) +
                               " |y| " + std::to_string(glm::length(l[1])) + " x-axis angle " +
                               std::to_string(std::atan2(l[0][1], l[0][0]) / step) + " deg; |trs - decompose| " +
                               std::to_string(frobenius<double>(wTrs - wDec));
      MESSAGE(line);
    }
  }
  CHECK(decomposeJumps == 1);  // the swap at 45 degrees
  CHECK(temporalJumps == 0);
}

TEST_CASE("decompose-temporal: reset and a resized hierarchy forget the history") {
  HierarchyT<double> h = abcScene<double>();
  TemporalDecomposePolicy<double> temporal;
  DecomposePolicy<double> plain;
  for (int deg = 0; deg <= 60; deg += 5) {  // walk to 60 degrees: temporal keeps k = (2,1,1)
    setTheta(h, deg * kPi / 180);
    temporal.evaluate(h);
  }
  const Mat4<double> followed = temporal.evaluate(h).world[1];
  const Mat4<double> fresh = plain.evaluate(h).world[1];
  CHECK(frobenius<double>(followed - fresh) > 1.0);  // with history: TRS-like; without: swapped
  temporal.reset();
  CHECK(frobenius<double>(temporal.evaluate(h).world[1] - fresh) <= 1e-12);
  // History again, then a different-sized hierarchy: the state must be dropped, not misapplied.
  for (int deg = 0; deg <= 60; deg += 5) {
    setTheta(h, deg * kPi / 180);
    temporal.evaluate(h);
  }
  HierarchyT<double> bigger = h;
  bigger.add("C", "", TransformT<double>{});
  CHECK(frobenius<double>(temporal.evaluate(bigger).world[1] - fresh) <= 1e-12);
}

namespace {

// A random forest: each node's parent is one of the previous 5 nodes (or none, 1 in 8), random
// rotation, non-uniform scale log-uniform in [0.5, 2] per axis, position in [-3, 3]^3.
template <class Scalar> HierarchyT<Scalar> randomForest(std::uint64_t seed, int n) {
  Random rnd(seed);
  HierarchyT<Scalar> h;
  h.reserve(n);
  for (int i = 0; i < n; ++i) {
    NodeT<Scalar> node;
    node.name = "n" + std::to_string(i);
    node.parent = i == 0 || rnd.uniform(0, 1) < 0.125 ? kNoParent : NodeIndex(i - 1 - int(rnd.uniform(0, 4.999)));
    if (node.parent < 0) node.parent = kNoParent;
    node.local.position = Vec3<Scalar>(Vec3<double>(rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(-3, 3)));
    node.local.rotation = Quat<Scalar>(glm::quat_cast(rnd.rotationMatrix()));
    node.local.scale = Vec3<Scalar>(Vec3<double>(std::exp(rnd.uniform(-0.7, 0.7)), std::exp(rnd.uniform(-0.7, 0.7)),
                                                 std::exp(rnd.uniform(-0.7, 0.7))));
    h.add(std::move(node));
  }
  return h;
}

// The decompose policy as it was written before it was batched: front to back, node by node.
template <class Scalar> std::vector<Mat4<Scalar>> perNodeDecompose(const HierarchyT<Scalar>& h) {
  std::vector<Mat4<Scalar>> world(static_cast<std::size_t>(h.size()));
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const Mat4<Scalar> local = toMatrix(h[i].local);
    if (h[i].parent == kNoParent) {
      world[i] = local;
      continue;
    }
    world[i] = world[h[i].parent] * local;
    if (!hasNonUniformScale(world[h[i].parent])) continue;
    const AffineDecomposition<Scalar> d = affineDecompose(world[i], batchMethods());
    if (d.status != DecomposeStatus::not_finite) world[i] = recomposeShearFree(d);
  }
  return world;
}

}  // namespace

TEST_CASE_TEMPLATE("decompose policy, scalar kernel: bit-identical to the per-node front-to-back loop", Scalar, float,
                   double) {
  // Level order changes only the order in which independent nodes are computed, so with the scalar
  // kernel (and always for double) every node must be the same to the bit.
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const HierarchyT<Scalar> h = randomForest<Scalar>(seed, 3000);
    const std::vector<Mat4<Scalar>> expected = perNodeDecompose(h);
    DecomposePolicy<Scalar> policy(BatchKernel::scalar);
    const std::vector<Mat4<Scalar>> got = policy.evaluate(h).world;
    REQUIRE(got.size() == expected.size());
    int mismatches = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
      if (std::memcmp(&got[i], &expected[i], sizeof got[i]) != 0) ++mismatches;
    CHECK(mismatches == 0);
    // The automatic kernel for double is the scalar one.
    if constexpr (std::is_same_v<Scalar, double>) {
      const std::vector<Mat4<double>> automatic = DecomposePolicy<double>().evaluate(h).world;
      CHECK(std::memcmp(automatic.data(), expected.data(), expected.size() * sizeof expected[0]) == 0);
    }
  }
}

TEST_CASE("decompose policy, automatic (SIMD) kernel: each node within the batch tolerance of the scalar rebuild") {
  // Given the policy's own parent world, node i must be recomposeShearFree(affineDecompose(parent *
  // local)) up to the batch kernel's stated bound (test_decompose_batch.cpp): ||d rebuilt||_F <=
  // 32 eps (kappa_p + 1) ||X||_F, kappa_p = s1 / (s2 + s3); nodes under uniform parents are the plain
  // product, bit for bit. Snuggle near-ties (best two candidate angles within 1e-3 rad) may pick
  // either candidate and are skipped, as there.
  constexpr double eps = double(test::eps<float>());
  const HierarchyT<float> h = randomForest<float>(21u, 20000);
  const std::vector<Mat4<float>> world = DecomposePolicy<float>().evaluate(h).world;
  int rebuilt = 0, ties = 0, far = 0, plainMismatch = 0;
  double worst = 0;
  for (NodeIndex i = 0; i < h.size(); ++i) {
    const Mat4<float> local = toMatrix(h[i].local);
    if (h[i].parent == kNoParent) {
      if (world[i] != local) ++plainMismatch;
      continue;
    }
    const Mat4<float> product = world[h[i].parent] * local;
    if (!hasNonUniformScale(world[h[i].parent])) {
      if (std::memcmp(&world[i], &product, sizeof product) != 0) ++plainMismatch;
      continue;
    }
    ++rebuilt;
    const AffineDecomposition<float> d = affineDecompose(product, withDiagnostics(batchMethods()));
    std::array<double, kSnuggleCandidateCount> angles{};
    for (int c = 0; c < kSnuggleCandidateCount; ++c) angles[static_cast<std::size_t>(c)] = d.snuggleCandidateAnglesRad[static_cast<std::size_t>(c)];
    std::sort(angles.begin(), angles.end());
    if (angles[1] - angles[0] < 1e-3) {
      ++ties;
      continue;
    }
    double s[3] = {std::abs(double(d.k.x)), std::abs(double(d.k.y)), std::abs(double(d.k.z))};
    std::sort(s, s + 3);
    const double kappa = s[2] / (s[0] + s[1]);
    const double err = frobenius<double>(Mat4<double>(world[i]) - Mat4<double>(recomposeShearFree(d))) /
                       (eps * (kappa + 1) * frobenius<double>(Mat3<double>(linearPart(product))));
    worst = std::max(worst, err);
    if (!(err <= 32)) ++far;
  }
  MESSAGE("decompose policy (automatic kernel): " << rebuilt << " rebuilt nodes, " << ties
                                                  << " snuggle near-ties skipped, worst |d rebuilt| / (eps (kappa_p + 1) |X|) = "
                                                  << worst);
  CHECK(rebuilt > 10000);
  CHECK(plainMismatch == 0);
  CHECK(far == 0);
  CHECK(ties <= rebuilt / 200);
}

TEST_CASE("decompose policy: the AVX2 and AVX-512 kernels give bit-identical worlds") {
  if (!batchKernelAvailable(BatchKernel::avx2) || !batchKernelAvailable(BatchKernel::avx512)) {
    MESSAGE("needs both the avx2 and the avx512 kernel: skipped");
    return;
  }
  // One kernel source (batch_kernel.inl), lanes independent: the level batches may be split into
  // steps of 8 or 32, but every node must come out the same, down every chain.
  const HierarchyT<float> h = randomForest<float>(22u, 30000);
  const std::vector<Mat4<float>> a = DecomposePolicy<float>(BatchKernel::avx2).evaluate(h).world;
  const std::vector<Mat4<float>> b = DecomposePolicy<float>(BatchKernel::avx512).evaluate(h).world;
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}
