#pragma once
// Batched affine decomposition: many float matrices at once, 16 per step (two 8-lane registers)
// with AVX2+FMA when the CPU has it, otherwise item by item through the scalar affineDecompose. Two entry points:
//   * affineDecomposeBatch   -> BatchDecomposition (per-field arrays: t, R, U, k, f, status);
//   * rebuildShearFreeBatch  -> the shear-free matrices T R diag(f k), what the "decompose"
//                               hierarchy policy needs (see recomposeShearFree).
// What it does NOT do: a snuggle reference other than identity (the temporal policy stays scalar),
// plain Newton or the QR eigen-iteration (the kernel is scaled Newton + cyclic Jacobi, the scalar
// defaults), iterates, residuals or candidate angles (use affineDecompose for the explorer), and it
// does not vectorise double (double goes item by item through affineDecompose).
//
// Agreement with the scalar path: a lane the SIMD kernel is not sure about (non-finite entries,
// a zero or subnormal largest entry, rcond <= 64 eps where the scalar path may take its
// rank-deficient branch, Newton or Jacobi not converged within the scalar caps, a snuggle near-tie
// where the best two candidate traces are within 1e-3) is recomputed by
// affineDecompose, so those items are bit-identical to it. Every other lane runs the same phases
// with the same stopping tests in a different operation order, so it differs from the scalar
// result only by rounding: see tests/core/test_decompose_batch.cpp for the stated tolerance.
#include "affine.hpp"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace skewlab {

/// Which implementation runs a batch.
enum class BatchKernel {
  automatic,  // avx2 if compiled in and the CPU supports AVX2 and FMA, else scalar
  scalar,     // affineDecompose item by item (bit-identical to it); always available
  avx2,       // 8 float lanes per step; falls back to scalar if unavailable
};

/// "automatic", "scalar" or "avx2".
std::string_view toString(BatchKernel kernel);

/// True if `kernel` can run on this build and CPU (automatic and scalar always can).
bool batchKernelAvailable(BatchKernel kernel);

struct BatchOptions {
  BatchKernel kernel = BatchKernel::automatic;
};

/// What a batch call did: the kernel that actually ran and how the items were split.
struct BatchReport {
  BatchKernel kernel = BatchKernel::scalar;  // resolved: scalar or avx2, never automatic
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

/// Decomposes every matrix of `in` as affineDecompose(in[i]) with default options would.
///   in[i] = T F R U K U^T;  out is resized to in.size().
/// Phases per lane (AVX2): power-of-two normalisation; conditioning test; scaled Newton polar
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

namespace batch_detail {

/// Lanes per SIMD step: two AVX2 registers of 8 floats, interleaved for instruction-level parallelism.
inline constexpr int kLanes = 8;

/// One step's results of the SIMD kernel, structure of arrays: entry e of lane l is x[e][l];
/// matrices column-major (e = column * 3 + row). Internal to batch.cpp / batch_avx2.cpp.
struct alignas(32) LaneBlock {
  float q[9][kLanes];  // polar factor Q (= F R)
  float u[9][kLanes];  // snuggled U (only when asked for)
  float k[3][kLanes];  // snuggled k
  float f[kLanes];     // sign of det Q
  int polarIterations[kLanes];
  int jacobiSweeps[kLanes];
  unsigned scalarLanes;  // bit l set: lane l must be recomputed by affineDecompose
};

/// True when batch_avx2.cpp was compiled with the AVX2 kernel (x86-64 with GCC or Clang).
bool avx2KernelCompiled();

/// Runs the kernel on `count` (1..kLanes) consecutive column-major 4x4 float matrices (16 floats each).
/// Lanes >= count are padded with the identity; their results are meaningless and never flagged.
/// wantU = false leaves out.u unwritten (the shear-free rebuild does not need it).
/// Precondition: avx2KernelCompiled() and the CPU supports AVX2 and FMA.
void decomposeLanesAvx2(const float* matrices, int count, LaneBlock& out, bool wantU);

}  // namespace batch_detail

}  // namespace skewlab
