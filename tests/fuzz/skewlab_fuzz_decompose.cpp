// libFuzzer target: bytes -> a 4x4 affine matrix -> affineDecompose, checked against the contract in
// decompose_invariants.hpp; a violation traps (__builtin_trap) and libFuzzer saves the input. With
// the per-call default options (byte 0 bits 2-5 clear) the same matrix also goes through
// affineDecomposeBatch and rebuildShearFreeBatch with every available kernel (scalar, AVX2, AVX-512;
// double runs the scalar kernel), once alone and once among identity lanes so that it sits in every
// lane position of a step. A lane stands for affineDecompose with the batch's methods
// (kBatchPolarMethod, kBatchSpectralMethod; batch.hpp), so it is held to the contract for those
// methods (checkFactors) and to that call's status; a lane the batch finishes by that call (every
// lane of the scalar kernel, a lane a SIMD kernel hands off) must equal it bit for bit.
// Input layout:
//   byte 0, bits 0-1: encoding. 0 = 12 raw float bit patterns, 1 = 12 raw double bit patterns (every
//         NaN, Inf, subnormal, huge and tiny value is reachable), 2 = float and 3 = double built
//         from 12 signed bytes times 2^(signed byte) (exact small integers: rank 0/1/2, repeated
//         eigenvalues, exact 90/180 degree rotations and mirrors are all a few bytes away).
//   byte 0, bits 2-4: options. bit 2 plain Newton, bit 3 QR spectral, bit 4 unshifted QR.
//   byte 0, bit 5: snuggle towards a reference built from the remaining bytes (else identity).
//   byte 0, bits 6-7: rank by construction. 0 = X as decoded; 1 = X = x0 x1^T (columns 0 and 1 of
//         the decoded X); 2 = X = x0 x1^T + x2 t^T; 3 = as 2 with the first row negated. With the
//         small-integer encodings every product and sum is exact, so X has rank <= 1 or <= 2 exactly
//         while its cofactors round (the issue 11 class: det and cof X both rounding noise).
//   then the entries, column-major over the upper 3x4 (X then t); missing bytes are 0.
// The last row is forced to 0 0 0 1.
#include "decompose_invariants.hpp"

#include <skewlab/decompose/batch.hpp>
#include <skewlab/decompose/detail/batch_lanes.hpp>

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace skewlab;

// Prints a violation so that a reproducer explains itself (./skewlab_fuzz_decompose crash-<hash>), then traps.
template <class Scalar>
[[noreturn]] void report(const char* what, const Mat4<Scalar>& m, const test::InvariantReport& r, DecomposeStatus status,
                         const char* path, const Vec3<Scalar>& k, Scalar f) {
  std::fprintf(stderr, "decompose invariant violated (%s): %s\n  %s, status %s, kappa_F %Lg, ||X||_F %Lg, det %Lg, recon %Lg\n  M (column-major) =",
               path, what, sizeof(Scalar) == 4 ? "float" : "double", std::string(toString(status)).c_str(), r.kappa,
               r.normX, r.det, r.reconstruction);
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) std::fprintf(stderr, " %a", double(m[c][row]));  // exact, to rebuild the case
  std::fprintf(stderr, "\n  f %g k %g %g %g\n", double(f), double(k.x), double(k.y), double(k.z));
  __builtin_trap();
}

// What a batch lane computes (batch.hpp): affineDecompose with the kernels' methods, otherwise the
// default options (no residuals, no candidate angles).
AffineOptions batchMethods() {
  AffineOptions options;
  options.polar.method = kBatchPolarMethod;
  options.spectral.method = kBatchSpectralMethod;
  return options;
}

template <class Scalar> bool sameBits(const Scalar* a, const Scalar* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(Scalar)) == 0;
}

// The batch path on m: every available kernel, m alone (lane 0) and m at lane `slot` of a batch of
// identities (so that over the inputs it sits in every lane position of a step and in tails).
template <class Scalar> void runBatch(const Mat4<Scalar>& m, std::size_t slot) {
  const AffineOptions methods = batchMethods();
  const AffineDecomposition<Scalar> scalar = affineDecompose(m, methods);
  const DecomposeStatus scalarStatus = scalar.status;
  for (const BatchKernel kernel : {BatchKernel::scalar, BatchKernel::avx2, BatchKernel::avx512}) {
    if (!batchKernelAvailable(kernel)) continue;
    const char* name = kernel == BatchKernel::scalar ? "batch scalar" : kernel == BatchKernel::avx2 ? "batch avx2" : "batch avx512";
    for (const std::size_t at : {std::size_t(0), slot}) {
      std::vector<Mat4<Scalar>> lanes(at + 1, Mat4<Scalar>(Scalar(1)));
      lanes[at] = m;
      BatchDecomposition<Scalar> out;
      const BatchReport batch = affineDecomposeBatch<Scalar>(lanes, out, {kernel});
      const test::DecomposedFactors<Scalar> f{out.status[at], out.t[at], out.R[at], out.U[at], out.k[at], out.f[at], 0};
      const test::InvariantReport r = test::checkFactors(m, f, methods);
      if (r.violation) report(r.violation, m, r, f.status, name, f.k, f.f);
      // Every lane stands for affineDecompose: a lane the kernel finished must not be called ok
      // where the scalar path says singular (the issue 11 bug), nor the reverse.
      if (f.status != scalarStatus) report("batch status differs from affineDecompose", m, r, f.status, name, f.k, f.f);
      // The scalar kernel runs that call, and a SIMD kernel hands the lanes it is unsure of to it (m
      // alone: the report says whether it did); both give its bits.
      const bool handedOff = kernel == BatchKernel::scalar || (lanes.size() == 1 && batch.scalarItems == 1);
      if (handedOff &&
          !(sameBits(&f.t.x, &scalar.t.x, 3) && sameBits(&f.R[0][0], &scalar.R[0][0], 9) &&
            sameBits(&f.U[0][0], &scalar.U[0][0], 9) && sameBits(&f.k.x, &scalar.k.x, 3) && sameBits(&f.f, &scalar.f, 1)))
        report("a lane finished by affineDecompose differs from it", m, r, f.status, name, f.k, f.f);
      std::vector<Mat4<Scalar>> rebuilt(lanes.size());
      rebuildShearFreeBatch<Scalar>(lanes, rebuilt, {kernel});
      if (r.inputFinite)
        for (int c = 0; c < 4; ++c)
          for (int row = 0; row < 4; ++row)
            if (!std::isfinite(rebuilt[at][c][row]) && scalarStatus != DecomposeStatus::not_converged)
              report("shear-free rebuild not finite", m, r, f.status, name, f.k, f.f);
    }
  }
}

template <class Scalar>
void run(const std::uint8_t* data, std::size_t size, bool raw, int lowRank, const AffineOptions& options,
         bool perCallDefaults) {
  Mat4<Scalar> m(Scalar(1));
  std::size_t at = 0;
  auto byte = [&]() -> std::uint8_t { return at < size ? data[at++] : 0; };
  const int exponent = static_cast<std::int8_t>(raw ? 0 : byte());
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) {
      if (raw) {
        unsigned char bits[sizeof(Scalar)] = {};
        for (auto& b : bits) b = byte();
        std::memcpy(&m[c][r], bits, sizeof(Scalar));
      } else {
        m[c][r] = std::ldexp(Scalar(static_cast<std::int8_t>(byte())), exponent);
      }
    }
  if (lowRank > 0) {
    const Vec3<Scalar> x0(m[0]), x1(m[1]), x2(m[2]), t(m[3]);
    Mat3<Scalar> x = glm::outerProduct(x0, x1);
    if (lowRank >= 2) x += glm::outerProduct(x2, t);
    if (lowRank == 3)
      for (int c = 0; c < 3; ++c) x[c][0] = -x[c][0];
    for (int c = 0; c < 3; ++c) m[c] = Vec4<Scalar>(x[c], Scalar(0));
  }
  m[0][3] = m[1][3] = m[2][3] = Scalar(0);
  m[3][3] = Scalar(1);
  const AffineDecomposition<Scalar> d = affineDecompose(m, options);
  const test::InvariantReport rep = test::checkDecomposition(m, d, options);
  if (rep.violation) {
    std::fprintf(stderr, "polar iterations %d, spectral %d\n", d.polarIterations, d.spectralIterations);
    report(rep.violation, m, rep, d.status, "affineDecompose", d.k, d.f);
  }
  // Same input, same answer (no hidden state in the default path).
  const AffineDecomposition<Scalar> again = affineDecompose(m, options);
  if (again.status != d.status || again.R != d.R || again.U != d.U || !(again.k == d.k)) __builtin_trap();
  if (perCallDefaults) runBatch(m, 1 + size % (2 * detail::kMaxLanes));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  AffineOptions options = withDiagnostics();  // checkDecomposition holds the residuals and angles too
  if (mode & 4) options.polar.method = PolarMethod::newton;
  if (mode & 8) options.spectral.method = SpectralMethod::qr;
  if (mode & 16) options.spectral.qrShift = false;
  if (mode & 32) {
    // A rotation reference from the last 4 bytes (a quaternion; zero falls back to identity).
    Quat<double> q(1, 0, 0, 0);
    if (size >= 5) {
      q = Quat<double>(double(std::int8_t(data[size - 4])), double(std::int8_t(data[size - 3])),
                       double(std::int8_t(data[size - 2])), double(std::int8_t(data[size - 1])));
      q = glm::length(q) > 0 ? glm::normalize(q) : Quat<double>(1, 0, 0, 0);
    }
    options.snuggleReference = glm::mat3_cast(q);
  }
  const int lowRank = mode >> 6;
  const bool perCallDefaults = (mode & (4 | 8 | 16 | 32)) == 0;
  switch (mode & 3) {
    case 0: run<float>(data + 1, size - 1, true, lowRank, options, perCallDefaults); break;
    case 1: run<double>(data + 1, size - 1, true, lowRank, options, perCallDefaults); break;
    case 2: run<float>(data + 1, size - 1, false, lowRank, options, perCallDefaults); break;
    default: run<double>(data + 1, size - 1, false, lowRank, options, perCallDefaults); break;
  }
  return 0;
}
