#pragma once
// The SIMD kernels' interface to batch.cpp: lane counts, the per-step result block and the kernel
// entry points (batch_avx2.cpp, batch_avx512.cpp; their body is batch_kernel.inl). Internal to core's
// batch (not installed); callers use affineDecomposeBatch / rebuildShearFreeBatch (batch.hpp).

namespace skewlab::detail {

/// Lanes per SIMD step of each kernel, and the most any kernel uses (the size of a LaneBlock).
inline constexpr int kAvx2Lanes = 8;     // one 256-bit register of floats
inline constexpr int kAvx512Lanes = 32;  // two 512-bit registers of floats
inline constexpr int kMaxLanes = 32;    // scalarLanes holds one bit per lane

/// One step's results of a SIMD kernel, structure of arrays: entry e of lane l is x[e][l];
/// matrices column-major (e = column * 3 + row). Internal to batch.cpp / batch_avx2.cpp /
/// batch_avx512.cpp; a kernel writes its own lane count of each row.
struct alignas(64) LaneBlock {
  float q[9][kMaxLanes];  // polar factor Q (= F R)
  float u[9][kMaxLanes];  // snuggled U (only when asked for)
  float k[3][kMaxLanes];  // snuggled k
  float f[kMaxLanes];     // sign of det Q
  int polarIterations[kMaxLanes];
  int jacobiSweeps[kMaxLanes];
  unsigned scalarLanes;  // bit l set: lane l must be recomputed by affineDecompose
};

/// True when batch_avx2.cpp was compiled with the AVX2 kernel (x86-64 with GCC or Clang).
bool avx2KernelCompiled();
/// True when batch_avx512.cpp was compiled with the AVX-512 kernel (x86-64 with GCC or Clang).
bool avx512KernelCompiled();

/// Runs the AVX2 kernel on `count` (1..kAvx2Lanes) consecutive column-major 4x4 float matrices
/// (16 floats each). Lanes >= count are padded with the identity; their results are meaningless and
/// never flagged. wantU = false leaves out.u unwritten (the shear-free rebuild does not need it).
/// Precondition: avx2KernelCompiled() and the CPU supports AVX2 and FMA.
void decomposeLanesAvx2(const float* matrices, int count, LaneBlock& out, bool wantU);

/// The same kernel (batch_kernel.inl), for 1..kAvx512Lanes matrices, with AVX-512F+DQ.
/// Precondition: avx512KernelCompiled() and the CPU supports AVX-512F and AVX-512DQ.
void decomposeLanesAvx512(const float* matrices, int count, LaneBlock& out, bool wantU);

}  // namespace skewlab::detail
