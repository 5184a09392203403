// Batched affine decomposition: kernel choice at run time, the scalar path, and the conversion of the
// SIMD kernels' lanes (batch_avx2.cpp, batch_avx512.cpp) into BatchDecomposition or shear-free matrices.
// It does NOT contain SIMD code (this file is compiled for the baseline ISA) and does NOT decide
// per lane whether the SIMD result is usable (the kernel flags such lanes; they are redone here by
// affineDecompose).
#include "batch.hpp"
#include "detail/batch_lanes.hpp"

#include "../transform.hpp"

#include <algorithm>

namespace skewlab {

namespace {

using detail::LaneBlock;

// glm stores a 4x4 as 16 contiguous scalars, column by column; the kernels read them as such.
static_assert(sizeof(Mat4<float>) == 16 * sizeof(float));

bool cpuSupports(BatchKernel kernel) {
#if defined(__x86_64__) || defined(__i386__)
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  // libgcc's and compiler-rt's AVX-512 feature bits include the OS check (XCR0 saves the zmm state).
  static const bool avx512 = [] {
    __builtin_cpu_init();
    return avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }();
  return kernel == BatchKernel::avx512 ? avx512 : kernel == BatchKernel::avx2 ? avx2 : true;
#else
  return kernel == BatchKernel::scalar || kernel == BatchKernel::automatic;
#endif
}

BatchKernel resolve(BatchKernel requested, bool isFloat) {
  if (requested == BatchKernel::scalar || !isFloat) return BatchKernel::scalar;
  if (requested == BatchKernel::avx2) return batchKernelAvailable(BatchKernel::avx2) ? BatchKernel::avx2 : BatchKernel::scalar;
  if (batchKernelAvailable(BatchKernel::avx512)) return BatchKernel::avx512;  // automatic, or avx512 asked for
  return batchKernelAvailable(BatchKernel::avx2) ? BatchKernel::avx2 : BatchKernel::scalar;
}

// One step of a resolved SIMD kernel: how many matrices it takes and where it is.
struct SimdStep {
  int lanes;
  void (*run)(const float* matrices, int count, LaneBlock& out, bool wantU);
};
SimdStep simdStep(BatchKernel kernel) {
  return kernel == BatchKernel::avx512 ? SimdStep{detail::kAvx512Lanes, detail::decomposeLanesAvx512}
                                       : SimdStep{detail::kAvx2Lanes, detail::decomposeLanesAvx2};
}
bool isSimd(BatchKernel kernel) { return kernel == BatchKernel::avx2 || kernel == BatchKernel::avx512; }

// The kernels' methods (batch.hpp), otherwise the default options (factors only: no residuals, no
// candidate angles).
AffineOptions factorsOnly() {
  AffineOptions options;
  options.polar.method = kBatchPolarMethod;
  options.spectral.method = kBatchSpectralMethod;
  return options;
}

template <class Scalar> Mat4<Scalar> shearFreeOrInput(const Mat4<Scalar>& m) {
  const AffineDecomposition<Scalar> d = affineDecompose(m, factorsOnly());
  return d.status == DecomposeStatus::not_finite ? m : recomposeShearFree(d);
}

template <class Scalar> void storeScalar(const Mat4<Scalar>& m, BatchDecomposition<Scalar>& out, std::size_t i) {
  const AffineDecomposition<Scalar> d = affineDecompose(m, factorsOnly());
  out.t[i] = d.t;
  out.R[i] = d.R;
  out.U[i] = d.U;
  out.k[i] = d.k;
  out.f[i] = d.f;
  out.status[i] = d.status;
}

void noteVectorLanes(const LaneBlock& block, int count, BatchReport& report) {
  for (int l = 0; l < count; ++l) {
    if (block.scalarLanes & (1u << l)) continue;
    report.maxPolarIterations = std::max(report.maxPolarIterations, block.polarIterations[l]);
    report.maxJacobiSweeps = std::max(report.maxJacobiSweeps, block.jacobiSweeps[l]);
  }
}

}  // namespace

std::string_view toString(BatchKernel kernel) {
  switch (kernel) {
    case BatchKernel::automatic: return "automatic";
    case BatchKernel::scalar: return "scalar";
    case BatchKernel::avx2: return "avx2";
    case BatchKernel::avx512: return "avx512";
  }
  return "unknown";
}

bool batchKernelAvailable(BatchKernel kernel) {
  switch (kernel) {
    case BatchKernel::avx2: return detail::avx2KernelCompiled() && cpuSupports(BatchKernel::avx2);
    case BatchKernel::avx512: return detail::avx512KernelCompiled() && cpuSupports(BatchKernel::avx512);
    default: return true;
  }
}

template <class Scalar>
BatchReport affineDecomposeBatch(std::span<const Mat4<Scalar>> in, BatchDecomposition<Scalar>& out, BatchOptions options) {
  BatchReport report;
  report.items = in.size();
  report.kernel = resolve(options.kernel, std::is_same_v<Scalar, float>);
  out.resize(in.size());
  if constexpr (std::is_same_v<Scalar, float>) {
    if (isSimd(report.kernel)) {
      const SimdStep step = simdStep(report.kernel);
      LaneBlock block;
      for (std::size_t base = 0; base < in.size(); base += step.lanes) {
        const int count = static_cast<int>(std::min<std::size_t>(step.lanes, in.size() - base));
        step.run(&in[base][0][0], count, block, true);
        noteVectorLanes(block, count, report);
        for (int l = 0; l < count; ++l) {
          const std::size_t i = base + static_cast<std::size_t>(l);
          if (block.scalarLanes & (1u << l)) {
            storeScalar(in[i], out, i);
            ++report.scalarItems;
            continue;
          }
          const float f = block.f[l];
          Mat3<float>& r = out.R[i];
          Mat3<float>& u = out.U[i];
          for (int c = 0; c < 3; ++c)
            for (int row = 0; row < 3; ++row) {
              r[c][row] = f * block.q[c * 3 + row][l];  // R = f Q (factor_rotation.hpp)
              u[c][row] = block.u[c * 3 + row][l];
            }
          out.t[i] = translationPart(in[i]);
          out.k[i] = Vec3<float>(block.k[0][l], block.k[1][l], block.k[2][l]);
          out.f[i] = f;
          out.status[i] = DecomposeStatus::ok;
          ++report.vectorItems;
        }
      }
      return report;
    }
  }
  for (std::size_t i = 0; i < in.size(); ++i) storeScalar(in[i], out, i);
  report.scalarItems = in.size();
  return report;
}

template <class Scalar>
BatchReport rebuildShearFreeBatch(std::span<const Mat4<Scalar>> in, std::span<Mat4<Scalar>> out, BatchOptions options) {
  BatchReport report;
  report.items = std::min(in.size(), out.size());
  report.kernel = resolve(options.kernel, std::is_same_v<Scalar, float>);
  if constexpr (std::is_same_v<Scalar, float>) {
    if (isSimd(report.kernel)) {
      const SimdStep step = simdStep(report.kernel);
      LaneBlock block;
      for (std::size_t base = 0; base < report.items; base += step.lanes) {
        const int count = static_cast<int>(std::min<std::size_t>(step.lanes, report.items - base));
        step.run(&in[base][0][0], count, block, false);
        noteVectorLanes(block, count, report);
        for (int l = 0; l < count; ++l) {
          const std::size_t i = base + static_cast<std::size_t>(l);
          if (block.scalarLanes & (1u << l)) {
            out[i] = shearFreeOrInput(in[i]);
            ++report.scalarItems;
            continue;
          }
          // R diag(f k) = Q diag(k): column c of Q scaled by k_c; translation kept (in-place safe:
          // in[i] is read before out[i] is written, and only this lane's item is touched).
          Mat4<float> m;
          for (int c = 0; c < 3; ++c)
            m[c] = Vec4<float>(block.q[c * 3 + 0][l] * block.k[c][l], block.q[c * 3 + 1][l] * block.k[c][l],
                               block.q[c * 3 + 2][l] * block.k[c][l], 0.0f);
          m[3] = Vec4<float>(translationPart(in[i]), 1.0f);
          out[i] = m;
          ++report.vectorItems;
        }
      }
      return report;
    }
  }
  for (std::size_t i = 0; i < report.items; ++i) out[i] = shearFreeOrInput(in[i]);
  report.scalarItems = report.items;
  return report;
}

template BatchReport affineDecomposeBatch(std::span<const Mat4<float>>, BatchDecomposition<float>&, BatchOptions);
template BatchReport affineDecomposeBatch(std::span<const Mat4<double>>, BatchDecomposition<double>&, BatchOptions);
template BatchReport rebuildShearFreeBatch(std::span<const Mat4<float>>, std::span<Mat4<float>>, BatchOptions);
template BatchReport rebuildShearFreeBatch(std::span<const Mat4<double>>, std::span<Mat4<double>>, BatchOptions);

}  // namespace skewlab
