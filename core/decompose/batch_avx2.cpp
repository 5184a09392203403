// The AVX2+FMA kernel of the batched affine decomposition: 8 float matrices per step, one per 32-bit
// lane of a 256-bit register, structure of arrays in registers. This file is the AVX2 SIMD layer; the
// kernel itself (phases, stopping tests, snuggle) is batch_kernel.inl, shared with batch_avx512.cpp.
// It decides per lane whether it can finish the decomposition itself; every other lane is flagged
// for the scalar affineDecompose (batch.cpp).
// What it does NOT do: touch glm or any inline function shared with other translation units (only
// file-local functions are compiled for AVX2, so no AVX2 copy of a shared inline function can be
// picked by the linker for a non-AVX2 caller); choose the kernel at run time (batch.cpp does).
#include "batch.hpp"
#include "detail/batch_lanes.hpp"
#include "detail/tolerances.hpp"

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define SKEWLAB_HAVE_AVX2_KERNEL 1
#include <immintrin.h>
#else
#define SKEWLAB_HAVE_AVX2_KERNEL 0
#endif

#include <cfloat>

namespace skewlab::detail {

#if SKEWLAB_HAVE_AVX2_KERNEL

bool avx2KernelCompiled() { return true; }

// Every function below is compiled for AVX2+FMA through these attributes (no -mavx2 on the file, so
// nothing else in it, and nothing it includes, is).
#define SKEWLAB_SIMD __attribute__((target("avx2,fma"), always_inline)) static inline
#define SKEWLAB_SIMD_KERNEL __attribute__((target("avx2,fma")))

namespace {

// One 8-lane register per value. Not two side by side (as the AVX-512 layer does, to overlap the
// chains of dependent divisions and square roots): the doubled working set does not fit in 16 ymm
// registers and spills, which is slower (docs/notes.md, 2026-12-15).
constexpr int kKernelLanes = kAvx2Lanes;
constexpr int kRegs = kKernelLanes / 8;
static_assert(kKernelLanes % 8 == 0 && kKernelLanes <= kMaxLanes);

struct V {
  __m256 r[kRegs];
};

#define SKEWLAB_LANEWISE(expr)          \
  V out;                                \
  for (int i = 0; i < kRegs; ++i) out.r[i] = expr; \
  return out

SKEWLAB_SIMD V splat(float x) { SKEWLAB_LANEWISE(_mm256_set1_ps(x)); }
SKEWLAB_SIMD V zero() { SKEWLAB_LANEWISE(_mm256_setzero_ps()); }
SKEWLAB_SIMD V allOnes() { SKEWLAB_LANEWISE(_mm256_castsi256_ps(_mm256_set1_epi32(-1))); }
SKEWLAB_SIMD V operator+(V a, V b) { SKEWLAB_LANEWISE(_mm256_add_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V operator-(V a, V b) { SKEWLAB_LANEWISE(_mm256_sub_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V operator*(V a, V b) { SKEWLAB_LANEWISE(_mm256_mul_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V operator/(V a, V b) { SKEWLAB_LANEWISE(_mm256_div_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V operator&(V a, V b) { SKEWLAB_LANEWISE(_mm256_and_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V operator|(V a, V b) { SKEWLAB_LANEWISE(_mm256_or_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V andNot(V mask, V b) { SKEWLAB_LANEWISE(_mm256_andnot_ps(mask.r[i], b.r[i])); }  // ~mask & b
SKEWLAB_SIMD V fmadd(V a, V b, V c) { SKEWLAB_LANEWISE(_mm256_fmadd_ps(a.r[i], b.r[i], c.r[i])); }  // a b + c
SKEWLAB_SIMD V fmsub(V a, V b, V c) { SKEWLAB_LANEWISE(_mm256_fmsub_ps(a.r[i], b.r[i], c.r[i])); }  // a b - c
SKEWLAB_SIMD V sqrt(V a) { SKEWLAB_LANEWISE(_mm256_sqrt_ps(a.r[i])); }
SKEWLAB_SIMD V maxV(V a, V b) { SKEWLAB_LANEWISE(_mm256_max_ps(a.r[i], b.r[i])); }
SKEWLAB_SIMD V absV(V a) { SKEWLAB_LANEWISE(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.r[i])); }
SKEWLAB_SIMD V select(V mask, V ifTrue, V ifFalse) { SKEWLAB_LANEWISE(_mm256_blendv_ps(ifFalse.r[i], ifTrue.r[i], mask.r[i])); }
SKEWLAB_SIMD V lessEq(V a, V b) { SKEWLAB_LANEWISE(_mm256_cmp_ps(a.r[i], b.r[i], _CMP_LE_OQ)); }
SKEWLAB_SIMD V greater(V a, V b) { SKEWLAB_LANEWISE(_mm256_cmp_ps(a.r[i], b.r[i], _CMP_GT_OQ)); }
SKEWLAB_SIMD V greaterEq(V a, V b) { SKEWLAB_LANEWISE(_mm256_cmp_ps(a.r[i], b.r[i], _CMP_GE_OQ)); }
SKEWLAB_SIMD V less(V a, V b) { SKEWLAB_LANEWISE(_mm256_cmp_ps(a.r[i], b.r[i], _CMP_LT_OQ)); }
SKEWLAB_SIMD V equal(V a, V b) { SKEWLAB_LANEWISE(_mm256_cmp_ps(a.r[i], b.r[i], _CMP_EQ_OQ)); }
SKEWLAB_SIMD V signBit(V a) { SKEWLAB_LANEWISE(_mm256_and_ps(_mm256_set1_ps(-0.0f), a.r[i])); }
SKEWLAB_SIMD unsigned laneBits(V m) {
  unsigned bits = 0;
  for (int i = 0; i < kRegs; ++i) bits |= static_cast<unsigned>(_mm256_movemask_ps(m.r[i])) << (8 * i);
  return bits;
}
SKEWLAB_SIMD V load(const float* p) { SKEWLAB_LANEWISE(_mm256_load_ps(p + 8 * i)); }
SKEWLAB_SIMD void store(float* p, V v) {
  for (int i = 0; i < kRegs; ++i) _mm256_store_ps(p + 8 * i, v.r[i]);
}
SKEWLAB_SIMD void storeInt(int* p, V v) {
  for (int i = 0; i < kRegs; ++i) _mm256_storeu_si256(reinterpret_cast<__m256i*>(p + 8 * i), _mm256_cvtps_epi32(v.r[i]));
}

// 2^-e and 2^e for the frexp exponent e of x (x = m 2^e, m in [0.5, 1)), for normal positive x whose
// exponent field E satisfies 1 <= E <= 252 (so that both powers are normal floats): e = E - 126.
SKEWLAB_SIMD void powersOfTwo(V x, V& down, V& up, V& valid) {
  for (int i = 0; i < kRegs; ++i) {
    const __m256i biased = _mm256_srli_epi32(_mm256_castps_si256(x.r[i]), 23);  // x >= 0: no sign bit
    valid.r[i] = _mm256_castsi256_ps(_mm256_and_si256(_mm256_cmpgt_epi32(biased, _mm256_setzero_si256()),
                                                      _mm256_cmpgt_epi32(_mm256_set1_epi32(253), biased)));
    // 2^-e has exponent field 127 - e = 253 - E; 2^e has 127 + e = E + 1.
    down.r[i] = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_sub_epi32(_mm256_set1_epi32(253), biased), 23));
    up.r[i] = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(biased, _mm256_set1_epi32(1)), 23));
  }
}

// Whether all 16 floats of a 4x4 are finite: x - x is 0 for finite x and NaN for NaN or +-inf.
SKEWLAB_SIMD bool matrixFinite(const float* m) {
  const __m256 lo = _mm256_loadu_ps(m), hi = _mm256_loadu_ps(m + 8);
  const __m256 bad = _mm256_or_ps(_mm256_cmp_ps(_mm256_sub_ps(lo, lo), _mm256_setzero_ps(), _CMP_NEQ_UQ),
                                  _mm256_cmp_ps(_mm256_sub_ps(hi, hi), _mm256_setzero_ps(), _CMP_NEQ_UQ));
  return _mm256_movemask_ps(bad) == 0;
}

#include "detail/batch_kernel.inl"

}  // namespace

void decomposeLanesAvx2(const float* matrices, int count, LaneBlock& out, bool wantU) { runKernel(matrices, count, out, wantU); }

#else  // no AVX2 kernel on this target

bool avx2KernelCompiled() { return false; }
void decomposeLanesAvx2(const float*, int count, LaneBlock& out, bool) { out.scalarLanes = ~0u >> (32 - count); }

#endif

}  // namespace skewlab::detail
