// The AVX-512 kernel of the batched affine decomposition: 32 float matrices per step, one per 32-bit
// lane of two 512-bit registers side by side, structure of arrays in registers. This file is the AVX-512 SIMD layer
// (AVX-512F for the arithmetic, AVX-512DQ to turn comparison masks into lane masks and back); the
// kernel itself (phases, stopping tests, snuggle) is batch_kernel.inl, shared with batch_avx2.cpp,
// so both kernels decide every lane the same way and differ only by lane count.
// What it does NOT do: touch glm or any inline function shared with other translation units (only
// file-local functions are compiled for AVX-512); choose the kernel at run time (batch.cpp does);
// use mask registers as such (masks are lane vectors, as in the AVX2 layer, so that the kernel
// source is one; the conversions cost a few instructions per comparison).
#include "batch.hpp"
#include "detail/batch_lanes.hpp"
#include "detail/tolerances.hpp"

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define SKEWLAB_HAVE_AVX512_KERNEL 1
#include <immintrin.h>
#else
#define SKEWLAB_HAVE_AVX512_KERNEL 0
#endif

#include <cfloat>

#if defined(__GNUC__) && !defined(__clang__)
// GCC 12's avx512fintrin.h builds its "undefined" vectors as `__m512 __Y = __Y;`, which -Wuninitialized
// reports at every inlined use (GCC bug 105593, fixed in 12.3 / 13); nothing here reads such a value.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace skewlab::detail {

#if SKEWLAB_HAVE_AVX512_KERNEL

bool avx512KernelCompiled() { return true; }

// Every function below is compiled for AVX-512F+DQ (and FMA) through these attributes (no -mavx512f
// on the file, so nothing else in it, and nothing it includes, is).
#define SKEWLAB_SIMD __attribute__((target("avx512f,avx512dq,fma"), always_inline)) static inline
#define SKEWLAB_SIMD_KERNEL __attribute__((target("avx512f,avx512dq,fma")))

namespace {

constexpr int kKernelLanes = kAvx512Lanes;
// Two 16-lane registers per value, processed side by side: every phase is a chain of dependent
// divisions and square roots, and two independent chains keep the FP units busy (faster than one
// register: docs/notes.md, 2026-12-15).
constexpr int kRegs = kKernelLanes / 16;
static_assert(kKernelLanes % 16 == 0 && kKernelLanes <= kMaxLanes);

// The two registers are named members, not an array: every V operation is inlined into the kernel,
// and each array subscript there would carry its own UBSan pointer-overflow and object-size check,
// thousands of them, which the sanitizer build's optimiser then has to wade through.
struct V {
  __m512 lo, hi;
};
static_assert(kRegs == 2);
// Register i (0 or 1, a constant wherever it is used) of v.
SKEWLAB_SIMD __m512 part(V v, int i) { return i == 0 ? v.lo : v.hi; }
SKEWLAB_SIMD void setPart(V& v, int i, __m512 x) { (i == 0 ? v.lo : v.hi) = x; }

// out = expr for each register i of the result.
#define SKEWLAB_LANEWISE(expr)              \
  V out;                                    \
  {                                         \
    [[maybe_unused]] constexpr int i = 0;   \
    out.lo = expr;                          \
  }                                         \
  {                                         \
    [[maybe_unused]] constexpr int i = 1;   \
    out.hi = expr;                          \
  }                                         \
  return out

SKEWLAB_SIMD __m512 laneMask(__mmask16 k) { return _mm512_castsi512_ps(_mm512_movm_epi32(k)); }
SKEWLAB_SIMD __mmask16 bitMask(__m512 m) { return _mm512_movepi32_mask(_mm512_castps_si512(m)); }

SKEWLAB_SIMD V splat(float x) { SKEWLAB_LANEWISE(_mm512_set1_ps(x)); }
SKEWLAB_SIMD V zero() { SKEWLAB_LANEWISE(_mm512_setzero_ps()); }
SKEWLAB_SIMD V allOnes() { SKEWLAB_LANEWISE(_mm512_castsi512_ps(_mm512_set1_epi32(-1))); }
SKEWLAB_SIMD V operator+(V a, V b) { SKEWLAB_LANEWISE(_mm512_add_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V operator-(V a, V b) { SKEWLAB_LANEWISE(_mm512_sub_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V operator*(V a, V b) { SKEWLAB_LANEWISE(_mm512_mul_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V operator/(V a, V b) { SKEWLAB_LANEWISE(_mm512_div_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V operator&(V a, V b) { SKEWLAB_LANEWISE(_mm512_and_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V operator|(V a, V b) { SKEWLAB_LANEWISE(_mm512_or_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V andNot(V mask, V b) { SKEWLAB_LANEWISE(_mm512_andnot_ps(part(mask, i), part(b, i))); }  // ~mask & b
SKEWLAB_SIMD V fmadd(V a, V b, V c) { SKEWLAB_LANEWISE(_mm512_fmadd_ps(part(a, i), part(b, i), part(c, i))); }  // a b + c
SKEWLAB_SIMD V fmsub(V a, V b, V c) { SKEWLAB_LANEWISE(_mm512_fmsub_ps(part(a, i), part(b, i), part(c, i))); }  // a b - c
SKEWLAB_SIMD V sqrt(V a) { SKEWLAB_LANEWISE(_mm512_sqrt_ps(part(a, i))); }
SKEWLAB_SIMD V maxV(V a, V b) { SKEWLAB_LANEWISE(_mm512_max_ps(part(a, i), part(b, i))); }
SKEWLAB_SIMD V absV(V a) { SKEWLAB_LANEWISE(_mm512_andnot_ps(_mm512_set1_ps(-0.0f), part(a, i))); }
SKEWLAB_SIMD V select(V mask, V ifTrue, V ifFalse) { SKEWLAB_LANEWISE(_mm512_mask_blend_ps(bitMask(part(mask, i)), part(ifFalse, i), part(ifTrue, i))); }
SKEWLAB_SIMD V lessEq(V a, V b) { SKEWLAB_LANEWISE(laneMask(_mm512_cmp_ps_mask(part(a, i), part(b, i), _CMP_LE_OQ))); }
SKEWLAB_SIMD V greater(V a, V b) { SKEWLAB_LANEWISE(laneMask(_mm512_cmp_ps_mask(part(a, i), part(b, i), _CMP_GT_OQ))); }
SKEWLAB_SIMD V greaterEq(V a, V b) { SKEWLAB_LANEWISE(laneMask(_mm512_cmp_ps_mask(part(a, i), part(b, i), _CMP_GE_OQ))); }
SKEWLAB_SIMD V less(V a, V b) { SKEWLAB_LANEWISE(laneMask(_mm512_cmp_ps_mask(part(a, i), part(b, i), _CMP_LT_OQ))); }
SKEWLAB_SIMD V equal(V a, V b) { SKEWLAB_LANEWISE(laneMask(_mm512_cmp_ps_mask(part(a, i), part(b, i), _CMP_EQ_OQ))); }
SKEWLAB_SIMD V signBit(V a) { SKEWLAB_LANEWISE(_mm512_and_ps(_mm512_set1_ps(-0.0f), part(a, i))); }
SKEWLAB_SIMD unsigned laneBits(V m) {
  unsigned bits = 0;
  for (int i = 0; i < kRegs; ++i) bits |= static_cast<unsigned>(bitMask(part(m, i))) << (16 * i);
  return bits;
}
SKEWLAB_SIMD V load(const float* p) { SKEWLAB_LANEWISE(_mm512_load_ps(p + 16 * i)); }
SKEWLAB_SIMD void store(float* p, V v) {
  for (int i = 0; i < kRegs; ++i) _mm512_store_ps(p + 16 * i, part(v, i));
}
SKEWLAB_SIMD void storeInt(int* p, V v) {
  for (int i = 0; i < kRegs; ++i) _mm512_storeu_si512(p + 16 * i, _mm512_cvtps_epi32(part(v, i)));
}

// 2^-e and 2^e for the frexp exponent e of x (x = m 2^e, m in [0.5, 1)), for normal positive x whose
// exponent field E satisfies 1 <= E <= 252 (so that both powers are normal floats): e = E - 126.
SKEWLAB_SIMD void powersOfTwo(V x, V& down, V& up, V& valid) {
  for (int i = 0; i < kRegs; ++i) {
    const __m512i biased = _mm512_srli_epi32(_mm512_castps_si512(part(x, i)), 23);  // x >= 0: no sign bit
    setPart(valid, i, laneMask(_mm512_cmpgt_epi32_mask(biased, _mm512_setzero_si512()) &
                          _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(253), biased)));
    // 2^-e has exponent field 127 - e = 253 - E; 2^e has 127 + e = E + 1.
    setPart(down, i, _mm512_castsi512_ps(_mm512_slli_epi32(_mm512_sub_epi32(_mm512_set1_epi32(253), biased), 23)));
    setPart(up, i, _mm512_castsi512_ps(_mm512_slli_epi32(_mm512_add_epi32(biased, _mm512_set1_epi32(1)), 23)));
  }
}

// Whether all 16 floats of a 4x4 are finite: x - x is 0 for finite x and NaN for NaN or +-inf.
SKEWLAB_SIMD bool matrixFinite(const float* m) {
  const __m512 v = _mm512_loadu_ps(m);
  return _mm512_cmp_ps_mask(_mm512_sub_ps(v, v), _mm512_setzero_ps(), _CMP_NEQ_UQ) == 0;
}

#include "detail/batch_kernel.inl"

}  // namespace

void decomposeLanesAvx512(const float* matrices, int count, LaneBlock& out, bool wantU) { runKernel(matrices, count, out, wantU); }

#else  // no AVX-512 kernel on this target

bool avx512KernelCompiled() { return false; }
void decomposeLanesAvx512(const float*, int count, LaneBlock& out, bool) { out.scalarLanes = ~0u >> (32 - count); }

#endif

}  // namespace skewlab::detail
