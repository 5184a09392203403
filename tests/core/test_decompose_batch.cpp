// Tests of the batched affine decomposition (core/decompose/batch.hpp): the scalar kernel is
// bit-identical to affineDecompose; each SIMD kernel (AVX2, AVX-512) agrees with it to a stated
// rounding tolerance on seeded random families (regular, near-singular, mirrored) and hands every
// degenerate lane to the scalar path; AVX2 and AVX-512 agree bit for bit. It does NOT re-test the
// decomposition's own properties (test_decompose_properties.cpp) or exactly rank-deficient input
// (test_decompose_batch_rank.cpp).
#include "test_decompose_helpers.hpp"

#include "decompose/batch.hpp"
#include "transform.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>


using namespace skewlab;
using namespace skewlab::test;

namespace {

// rotation x scale (log-uniform [0.1, 10], one of them 1e-6 for the near-singular family) x shear
// (entries in [-0.5, 0.5]), every fourth mirrored, translation in [-10, 10]^3.
Mat4<double> randomAffine(Random& rnd, int i, bool nearSingular) {
  Mat3<double> scale = diag3(rnd.logScale(), rnd.logScale(), rnd.logScale());
  if (nearSingular) scale[i % 3][i % 3] = 1e-6;
  const Mat3<double> mirror = i % 4 == 0 ? diag3(-1, 1, 1) : Mat3<double>(1.0);
  Mat4<double> m(rnd.rotationMatrix() * scale * rnd.shear() * mirror);
  m[3] = Vec4<double>(rnd.uniform(-10, 10), rnd.uniform(-10, 10), rnd.uniform(-10, 10), 1.0);
  return m;
}

// Inputs the kernel must hand to the scalar path (or handle exactly like it).
template <class Scalar> std::vector<Mat4<Scalar>> degenerateMatrices() {
  const Scalar inf = std::numeric_limits<Scalar>::infinity(), nan = std::numeric_limits<Scalar>::quiet_NaN();
  std::vector<Mat4<Scalar>> out;
  Mat4<Scalar> m(Scalar(1));
  out.push_back(m);  // identity: repeated eigenvalues, snuggle index 0
  m[0][0] = nan;
  out.push_back(m);
  m = Mat4<Scalar>(Scalar(1));
  m[1][2] = inf;
  out.push_back(m);
  m = Mat4<Scalar>(Scalar(1));
  m[3][0] = nan;  // non-finite translation only
  out.push_back(m);
  out.push_back(affineMatrix(Mat3<Scalar>(Scalar(0)), Vec3<Scalar>(Scalar(1), Scalar(2), Scalar(3))));  // X == 0
  out.push_back(affineMatrix(Mat3<Scalar>(diag3(2, 2, 0)), Vec3<Scalar>(Scalar(0))));                      // rank 2
  Mat3<double> rank1(0.0);
  rank1[0] = Vec3<double>(1, 2, 3);
  rank1[1] = Vec3<double>(2, 4, 6);
  out.push_back(affineMatrix(Mat3<Scalar>(rank1), Vec3<Scalar>(Scalar(0))));  // rank 1
  out.push_back(affineMatrix(Mat3<Scalar>(rotZ(0.3) * diag3(1e30, 2e30, 3e30)), Vec3<Scalar>(Scalar(0))));  // huge
  out.push_back(affineMatrix(Mat3<Scalar>(rotZ(0.3) * diag3(1e-30, 2e-30, 3e-30)), Vec3<Scalar>(Scalar(0))));  // tiny
  out.push_back(affineMatrix(Mat3<Scalar>(rotX(1.0) * diag3(3, 3, 3)), Vec3<Scalar>(Scalar(5))));  // uniform scale
  out.push_back(affineMatrix(Mat3<Scalar>(rotX(1.0) * diag3(-2, 1, 1)), Vec3<Scalar>(Scalar(0))));  // mirror
  return out;
}

template <class Scalar> std::vector<Mat4<Scalar>> testMatrices(std::uint64_t seed, int regular, int nearSingular) {
  Random rnd(seed);
  std::vector<Mat4<Scalar>> out;
  for (int i = 0; i < regular; ++i) out.push_back(Mat4<Scalar>(randomAffine(rnd, i, false)));
  for (int i = 0; i < nearSingular; ++i) out.push_back(Mat4<Scalar>(randomAffine(rnd, i, true)));
  for (const auto& m : degenerateMatrices<Scalar>()) out.push_back(m);
  // Degenerate items interleaved with regular ones, so they share SIMD steps with good lanes.
  for (int i = 0; i < 40; ++i) {
    out.push_back(degenerateMatrices<Scalar>()[static_cast<std::size_t>(i) % degenerateMatrices<Scalar>().size()]);
    out.push_back(Mat4<Scalar>(randomAffine(rnd, i, false)));
  }
  return out;
}

template <class Scalar> bool sameBits(const Scalar& a, const Scalar& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <class T> bool sameBitsObj(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Sensitivity of the polar factor: ||dQ||_F <= 2 ||dX||_F / (s2 + s3) (Higham, Functions of
// Matrices, Thm 8.9), with Newton's backward error ||dX|| ~ eps ||X||; s = the stretch factors.
template <class Scalar> double polarCondition(const Vec3<Scalar>& k) {
  double s[3] = {std::abs(double(k.x)), std::abs(double(k.y)), std::abs(double(k.z))};
  std::sort(s, s + 3);
  return s[2] / (s[0] + s[1]);
}

// Second-smallest minus smallest candidate angle of the identity snuggle: below this the choice
// is a near-tie that rounding may decide either way (a discrete jump, not an error).
template <class Scalar> double snuggleMargin(const AffineDecomposition<Scalar>& d) {
  std::array<double, kSnuggleCandidateCount> a{};
  for (int i = 0; i < kSnuggleCandidateCount; ++i) a[static_cast<std::size_t>(i)] = d.snuggleCandidateAnglesRad[static_cast<std::size_t>(i)];
  std::sort(a.begin(), a.end());
  return a[1] - a[0];
}

}  // namespace

TEST_CASE("batch kernel names and availability") {
  CHECK(std::string(toString(BatchKernel::automatic)) == "automatic");
  CHECK(std::string(toString(BatchKernel::scalar)) == "scalar");
  CHECK(std::string(toString(BatchKernel::avx2)) == "avx2");
  CHECK(std::string(toString(BatchKernel::avx512)) == "avx512");
  CHECK(batchKernelAvailable(BatchKernel::scalar));
  CHECK(batchKernelAvailable(BatchKernel::automatic));
  // AVX-512F implies AVX2 on every CPU that has it; the avx512 kernel is only offered beside avx2.
  if (batchKernelAvailable(BatchKernel::avx512)) CHECK(batchKernelAvailable(BatchKernel::avx2));
  // automatic resolves to the widest available kernel; an unavailable request falls back.
  BatchDecomposition<float> none;
  const BatchKernel widest = batchKernelAvailable(BatchKernel::avx512) ? BatchKernel::avx512
                             : batchKernelAvailable(BatchKernel::avx2) ? BatchKernel::avx2
                                                                       : BatchKernel::scalar;
  CHECK((affineDecomposeBatch<float>({}, none).kernel == widest));
  CHECK((affineDecomposeBatch<float>({}, none, {BatchKernel::avx512}).kernel == widest));
  MESSAGE("batch kernels available: avx2 " << batchKernelAvailable(BatchKernel::avx2) << ", avx512 "
                                           << batchKernelAvailable(BatchKernel::avx512));
}

namespace {
// The SIMD kernels this machine can run, each tested against the scalar path on its own.
std::vector<BatchKernel> simdKernelsHere() {
  std::vector<BatchKernel> out;
  for (BatchKernel k : {BatchKernel::avx2, BatchKernel::avx512})
    if (batchKernelAvailable(k)) out.push_back(k);
    else MESSAGE(std::string(toString(k)) << " kernel not available on this build/CPU: skipped");
  return out;
}
}  // namespace

TEST_CASE_TEMPLATE("batch, scalar kernel: bit-identical to affineDecompose and recomposeShearFree", Scalar, float, double) {
  const std::vector<Mat4<Scalar>> in = testMatrices<Scalar>(sizeof(Scalar) == 4 ? 7001u : 7002u, 2000, 500);
  BatchOptions scalar;
  scalar.kernel = BatchKernel::scalar;
  BatchDecomposition<Scalar> out;
  const BatchReport report = affineDecomposeBatch<Scalar>(in, out, scalar);
  CHECK((report.kernel == BatchKernel::scalar));
  CHECK(report.scalarItems == in.size());
  REQUIRE(out.size() == in.size());
  std::vector<Mat4<Scalar>> rebuilt(in.size());
  rebuildShearFreeBatch<Scalar>(in, rebuilt, scalar);
  int mismatches = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const AffineDecomposition<Scalar> d = affineDecompose(in[i], batchMethods());
    const Mat4<Scalar> expected = d.status == DecomposeStatus::not_finite ? in[i] : recomposeShearFree(d);
    const bool same = out.status[i] == d.status && sameBitsObj(out.t[i], d.t) && sameBitsObj(out.R[i], d.R) &&
                      sameBitsObj(out.U[i], d.U) && sameBitsObj(out.k[i], d.k) && sameBits(out.f[i], d.f) &&
                      sameBitsObj(rebuilt[i], expected);
    if (!same) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("batch, double: automatic runs the scalar kernel (double is not vectorised)") {
  const std::vector<Mat4<double>> in = testMatrices<double>(7003u, 20, 5);
  BatchDecomposition<double> out;
  const BatchReport report = affineDecomposeBatch<double>(in, out);
  CHECK((report.kernel == BatchKernel::scalar));
  CHECK(report.scalarItems == in.size());
}

TEST_CASE("batch, SIMD kernels (AVX2, AVX-512): agree with the scalar path on random, near-singular, mirrored and degenerate lanes") {
  for (const BatchKernel kernel : simdKernelsHere()) {
  CAPTURE(std::string(toString(kernel)));
  constexpr double eps = double(test::eps<float>());
  // Tolerances (float, in eps units), for lanes whose scalar snuggle choice is not a near-tie:
  // Both paths run scaled Newton to the same stopping test (step <= 64 eps), so each returns the
  // polar factor of X + dX with ||dX|| <= ~8 eps ||X|| (rounding of the last steps: cofactors,
  // 1/det and the average, ~3 eps per entry each); by the polar perturbation bound (see
  // polarCondition) ||Q_batch - Q_scalar||_F <= 2 x 2 x 8 eps kappa_p = 32 eps kappa_p, kappa_p =
  // s1 / (s2 + s3). The rebuilt linear part Q diag(k) adds |dk| <= ||dS|| (Weyl) ~ 8 eps ||X||:
  // ||rebuilt_b - rebuilt_s||_F / ||X||_F <= 32 eps (kappa_p + 1). The factors R = f Q get the same
  // bound as Q; U only where the eigenvalue gap is large (Davis-Kahan: ||dU|| ~ ||dS|| / gap).
  // Measured worst values are printed below and are 3-10x under these bounds.
  constexpr double kQ = 32, kRebuild = 32, kU = 32, kK = 16;
  const std::vector<Mat4<float>> in = testMatrices<float>(7004u, 40000, 10000);
  BatchDecomposition<float> vec;
  BatchOptions options;  // the kernel under test
  options.kernel = kernel;
  const BatchReport report = affineDecomposeBatch<float>(in, vec, options);
  CHECK((report.kernel == kernel));
  CHECK(report.vectorItems + report.scalarItems == in.size());
  std::vector<Mat4<float>> rebuilt(in.size());
  const BatchReport rebuildReport = rebuildShearFreeBatch<float>(in, rebuilt, options);
  CHECK(rebuildReport.vectorItems == report.vectorItems);
  // In place gives the same as out of place.
  std::vector<Mat4<float>> inPlace = in;
  rebuildShearFreeBatch<float>(std::span<const Mat4<float>>(inPlace), std::span<Mat4<float>>(inPlace), options);
  CHECK(std::memcmp(inPlace.data(), rebuilt.data(), rebuilt.size() * sizeof(Mat4<float>)) == 0);

  double worstQ = 0, worstRebuild = 0, worstU = 0, worstK = 0;
  int ties = 0, statusMismatch = 0, signMismatch = 0, degenerateNotScalar = 0, compared = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const AffineDecomposition<float> d = affineDecompose(in[i], withDiagnostics(batchMethods()));
    if (vec.status[i] != d.status) {
      ++statusMismatch;
      MESSAGE("status mismatch at " << i << ": batch " << std::string(toString(vec.status[i])) << ", scalar " << std::string(toString(d.status)) << " polar it " << d.polarIterations << " sweeps " << d.spectralIterations << " k " << d.k.x << " " << d.k.y << " " << d.k.z);
    }
    if (d.status != DecomposeStatus::ok) {
      // Every lane the scalar path does not call ok must have been computed by it: bit-identical.
      const Mat4<float> expected = d.status == DecomposeStatus::not_finite ? in[i] : recomposeShearFree(d);
      if (!sameBitsObj(rebuilt[i], expected) || !sameBitsObj(vec.R[i], d.R) || !sameBitsObj(vec.k[i], d.k))
        ++degenerateNotScalar;
      continue;
    }
    if (vec.f[i] != d.f) ++signMismatch;
    if (snuggleMargin(d) < 1e-3) {  // the rounding of U may legitimately pick the other candidate
      ++ties;
      continue;
    }
    ++compared;
    const Mat3<double> x(linearPart(in[i]));
    const double normX = frobenius<double>(x);
    const double kappa = polarCondition(d.k);
    const double dq = frobenius<double>(Mat3<double>(vec.R[i]) - Mat3<double>(d.R)) / (eps * kappa);
    const Mat4<float> expected = recomposeShearFree(d);
    const double dr = frobenius<double>(Mat4<double>(rebuilt[i]) - Mat4<double>(expected)) / (eps * (kappa + 1) * normX);
    const double dk = glm::length(Vec3<double>(vec.k[i]) - Vec3<double>(d.k)) / (eps * normX);
    CHECK(dq <= kQ);
    CHECK(dr <= kRebuild);
    CHECK(dk <= kK);
    worstQ = std::max(worstQ, dq);
    worstRebuild = std::max(worstRebuild, dr);
    worstK = std::max(worstK, dk);
    // U where every eigenvalue gap is >= 5% of ||X||.
    double s[3] = {d.k.x, d.k.y, d.k.z};
    std::sort(s, s + 3);
    const double gap = std::min(s[1] - s[0], s[2] - s[1]);
    if (gap >= 0.05 * normX) {
      const double du = frobenius<double>(Mat3<double>(vec.U[i]) - Mat3<double>(d.U)) / (eps * normX / gap);
      CHECK(du <= kU);
      worstU = std::max(worstU, du);
    }
  }
  CHECK(statusMismatch == 0);
  CHECK(signMismatch == 0);
  CHECK(degenerateNotScalar == 0);
  CHECK(ties <= static_cast<int>(in.size() / 200));  // near-ties are rare (measured: see message)
  MESSAGE(std::string(toString(kernel)) << " vs scalar over " << in.size() << " items (" << report.vectorItems << " vector, " << report.scalarItems
                                 << " scalar lanes; " << compared << " compared, " << ties
                                 << " snuggle near-ties skipped): worst |dQ|/(eps kappa_p) " << worstQ
                                 << ", |d rebuilt|/(eps (kappa_p+1) |X|) " << worstRebuild << ", |dk|/(eps |X|) "
                                 << worstK << ", |dU|/(eps |X|/gap) " << worstU << "; max Newton steps "
                                 << report.maxPolarIterations << ", max Jacobi sweeps " << report.maxJacobiSweeps);
  }
}

TEST_CASE("batch, SIMD kernels: every batch length 0..70 (tails, one and two full steps) matches item-by-item results") {
  const std::vector<Mat4<float>> all = testMatrices<float>(7005u, 70, 0);
  for (const BatchKernel kernel : simdKernelsHere()) {
  CAPTURE(std::string(toString(kernel)));
  BatchOptions options;  // the kernel under test
  options.kernel = kernel;
  for (std::size_t n = 0; n <= 70; ++n) {
    const std::span<const Mat4<float>> in(all.data(), n);
    std::vector<Mat4<float>> out(n);
    const BatchReport r = rebuildShearFreeBatch<float>(in, out, options);
    CHECK(r.items == n);
    for (std::size_t i = 0; i < n; ++i) {
      // Item i decomposed alone (a batch of one) must equal item i decomposed inside the batch:
      // lanes never influence each other.
      Mat4<float> single;
      rebuildShearFreeBatch<float>(std::span<const Mat4<float>>(&all[i], 1), std::span<Mat4<float>>(&single, 1), options);
      CHECK(sameBitsObj(single, out[i]));
    }
  }
}
}

TEST_CASE("batch, SIMD kernels: AVX2 and AVX-512 give bit-identical results (one kernel source, different lane counts)") {
  if (!batchKernelAvailable(BatchKernel::avx2) || !batchKernelAvailable(BatchKernel::avx512)) {
    MESSAGE("needs both the avx2 and the avx512 kernel: skipped");
    return;
  }
  // Both are batch_kernel.inl: per lane the same operations in the same order (FMA, IEEE division and
  // square root), and lanes never interact, so there is no rounding difference to allow for.
  const std::vector<Mat4<float>> in = testMatrices<float>(7006u, 20000, 5000);
  BatchDecomposition<float> a, b;
  const BatchReport ra = affineDecomposeBatch<float>(in, a, {BatchKernel::avx2});
  const BatchReport rb = affineDecomposeBatch<float>(in, b, {BatchKernel::avx512});
  CHECK((ra.kernel == BatchKernel::avx2));
  CHECK((rb.kernel == BatchKernel::avx512));
  CHECK(ra.vectorItems == rb.vectorItems);
  CHECK(ra.maxPolarIterations == rb.maxPolarIterations);
  CHECK(ra.maxJacobiSweeps == rb.maxJacobiSweeps);
  int differ = 0;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!sameBitsObj(a.R[i], b.R[i]) || !sameBitsObj(a.U[i], b.U[i]) || !sameBitsObj(a.k[i], b.k[i]) || a.f[i] != b.f[i] ||
        a.status[i] != b.status[i])
      ++differ;
  CHECK(differ == 0);
  std::vector<Mat4<float>> qa(in.size()), qb(in.size());
  rebuildShearFreeBatch<float>(in, qa, {BatchKernel::avx2});
  rebuildShearFreeBatch<float>(in, qb, {BatchKernel::avx512});
  CHECK(std::memcmp(qa.data(), qb.data(), qa.size() * sizeof(Mat4<float>)) == 0);
}
