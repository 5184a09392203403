#pragma once
// Batched affine decomposition: many float matrices at once, 32 per step with AVX-512 (two 16-lane
// registers) or 8 per step with AVX2+FMA (chosen at run time from what the CPU has), otherwise item
// by item through the scalar affineDecompose. Both SIMD kernels are one source (batch_kernel.inl),
// so they give bit-identical results. Two entry points:
//   * affineDecomposeBatch   -> BatchDecomposition (per-field arrays: t, R, U, k, f, status);
//   * rebuildShearFreeBatch  -> the shear-free matrices T R diag(f k), what the "decompose"
//                               hierarchy policy needs (see recomposeShearFree).
// What it does NOT do: a snuggle reference other than identity (the temporal policy stays scalar),
// plain Newton or the QR eigen-iteration (the kernel is scaled Newton + cyclic Jacobi, the scalar
// defaults), iterates, residuals or candidate angles (use affineDecompose with withDiagnostics), and it
// does not vectorise double (double goes item by item through affineDecompose).
//
// Agreement with the scalar path: a lane the SIMD kernel is not sure about (non-finite entries,
// a zero or subnormal largest entry, cofactors below the scalar path's trust size 2^-10 ||X||_F^2
// (a nearly rank-1 X, whose det and cofactors are rounding noise), rcond <= 64 eps where the scalar
// path may take its rank-deficient branch, Newton or Jacobi not converged within the scalar caps, a
// stretch factor below -64 eps ||X||_F (affineDecompose's wrong-hand test), a snuggle near-tie where
// the best two candidate traces are within 1e-3) is recomputed by affineDecompose, so those items
// are bit-identical to it. Those tests are the scalar path's own predicates and constants
// (decompose_rules.inl, tolerances.hpp), compiled into the kernel. Every other lane runs the same phases
// with the same stopping tests in a different operation order, so it differs from the scalar
// result only by rounding: see tests/core/test_decompose_batch.cpp for the stated tolerance.
// (AVX2's 8 lanes are one register: two side by side spilled with 16 ymm registers; AVX-512 has 32
// zmm registers, and two side by side overlap the dependent division and square-root chains.)
#include "affine.hpp"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace skewlab {

/// Which implementation runs a batch.
enum class BatchKernel {
  automatic,  // the widest available: avx512, else avx2, else scalar
  scalar,     // affineDecompose item by item (bit-identical to it); always available
  avx2,       // 8 float lanes per step (AVX2 + FMA); falls back to scalar if unavailable
  avx512,     // 32 float lanes per step (AVX-512F + DQ, two registers), the same kernel; falls back as automatic
};

/// "automatic", "scalar", "avx2" or "avx512".
std::string_view toString(BatchKernel kernel);

/// True if `kernel` can run on this build and CPU (automatic and scalar always can).
bool batchKernelAvailable(BatchKernel kernel);

struct BatchOptions {
  BatchKernel kernel = BatchKernel::automatic;
};

/// What a batch call did: the kernel that actually ran and how the items were split.
struct BatchReport {
  BatchKernel kernel = BatchKernel::scalar;  // resolved: scalar, avx2 or avx512, never automatic
  std::size_t items = 0;
  std::size_t vectorItems = 0;        // finished by the SIMD kernel
  std::size_t scalarItems = 0;        // finished by affineDecompose (all of them for the scalar kernel)
  int maxPolarIterations = 0;         // over the vector lanes: scaled Newton steps (cap 20)
  int maxJacobiSweeps = 0;            // over the vector lanes: Jacobi sweeps (cap 20)
};

/// Per-item results of a batch, one array per field (structure of arrays), index i = input i.
/// Same meaning as the fields of AffineDecomposition: M = T(t) F R U K U^T with F = f I, K = diag(k).
template <class Scalar> struct BatchDecomposition {
  std::vector<Vec3<Scalar>> t;
  std::vector<Mat3<Scalar>> R;  // rotation, det +1
  std::vector<Mat3<Scalar>> U;  // stretch rotation after the identity snuggle, det +1
  std::vector<Vec3<Scalar>> k;  // stretch factors, permuted like U's columns
  std::vector<Scalar> f;        // +1, or -1 for a mirror
  std::vector<DecomposeStatus> status;

  void resize(std::size_t n) {
    t.resize(n);
    R.resize(n);
    U.resize(n);
    k.resize(n);
    f.resize(n);
    status.resize(n);
  }
  std::size_t size() const { return status.size(); }
};

/// The methods the SIMD kernels implement, scaled Newton and cyclic Jacobi. A lane a kernel hands to
/// the scalar path is finished by affineDecompose with these same methods (not the per-call
/// defaults, quaternion and direct), so every lane of a batch comes from one algorithm.
inline constexpr PolarMethod kBatchPolarMethod = PolarMethod::scaled;
inline constexpr SpectralMethod kBatchSpectralMethod = SpectralMethod::jacobi;

/// Decomposes every matrix of `in` as affineDecompose(in[i]) with kBatchPolarMethod and
/// kBatchSpectralMethod (otherwise default options) would.
///   in[i] = T F R U K U^T;  out is resized to in.size().
/// Phases per lane (SIMD kernels): power-of-two normalisation; conditioning test; scaled Newton polar
///   (Higham 1986) with the scalar stopping test; S = sym(Q^T X); cyclic Jacobi (Golub & Van Loan
///   8.5) with the scalar negligibility test; identity snuggle as the maximal trace of U C_i among
///   the 24 candidates (Shoemake & Duff 1992; Shoemake, Graphics Gems IV).
/// Preconditions: last rows (0, 0, 0, 1) (ignored, as in affineDecompose).
/// Degenerate input: as affineDecompose (those lanes are computed by it).
/// See also rebuildShearFreeBatch, affineDecompose.
template <class Scalar>
BatchReport affineDecomposeBatch(std::span<const Mat4<Scalar>> in, BatchDecomposition<Scalar>& out,
                                 BatchOptions options = {});

/// out[i] = recomposeShearFree(affineDecompose(in[i])) = T R diag(f k), or in[i] unchanged when its
/// decomposition is not_finite: exactly what DecomposePolicy writes for one node.
/// Note R diag(f k) = Q diag(k) (R = f Q, f^2 = 1), so the kernel needs neither f nor U here.
/// Preconditions: out.size() == in.size(); in and out may be the same array, not partially overlapping.
/// See also affineDecomposeBatch, recomposeShearFree, DecomposePolicy.
template <class Scalar>
BatchReport rebuildShearFreeBatch(std::span<const Mat4<Scalar>> in, std::span<Mat4<Scalar>> out,
                                  BatchOptions options = {});

}  // namespace skewlab
