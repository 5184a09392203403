// libFuzzer target: bytes -> a 4x4 affine matrix -> affineDecompose, checked against the contract in
// decompose_invariants.hpp; a violation traps (__builtin_trap) and libFuzzer saves the input.
// Input layout:
//   byte 0, bits 0-1: encoding. 0 = 12 raw float bit patterns, 1 = 12 raw double bit patterns (every
//         NaN, Inf, subnormal, huge and tiny value is reachable), 2 = float and 3 = double built
//         from 12 signed bytes times 2^(signed byte) (exact small integers: rank 0/1/2, repeated
//         eigenvalues, exact 90/180 degree rotations and mirrors are all a few bytes away).
//   byte 0, bits 2-4: options. bit 2 plain Newton, bit 3 QR spectral, bit 4 unshifted QR.
//   byte 0, bit 5: snuggle towards a reference built from the remaining bytes (else identity).
//   then the entries, column-major over the upper 3x4 (X then t); missing bytes are 0.
// The last row is forced to 0 0 0 1.
#include "decompose_invariants.hpp"

#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

using namespace skewlab;

template <class Scalar> void run(const std::uint8_t* data, std::size_t size, bool raw, const AffineOptions& options) {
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
  m[0][3] = m[1][3] = m[2][3] = Scalar(0);
  m[3][3] = Scalar(1);
  const AffineDecomposition<Scalar> d = affineDecompose(m, options);
  const test::InvariantReport report = test::checkDecomposition(m, d, options);
  if (report.violation) {
    // Printed so a reproducer explains itself: ./skewlab_fuzz_decompose crash-<hash>
    std::fprintf(stderr, "decompose invariant violated: %s\n  %s, status %s, kappa_F %Lg, ||X||_F %Lg, det %Lg, recon %Lg\n  M (column-major) =",
                 report.violation, sizeof(Scalar) == 4 ? "float" : "double", std::string(toString(d.status)).c_str(),
                 report.kappa, report.normX, report.det, report.reconstruction);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) std::fprintf(stderr, " %a", double(m[c][r]));  // exact, to rebuild the case
    std::fprintf(stderr, "\n  f %g k %g %g %g, polar iterations %d, spectral %d\n", double(d.f), double(d.k.x), double(d.k.y),
                 double(d.k.z), d.polarIterations, d.spectralIterations);
    __builtin_trap();
  }
  // Same input, same answer (no hidden state in the default path).
  const AffineDecomposition<Scalar> again = affineDecompose(m, options);
  if (again.status != d.status || again.R != d.R || again.U != d.U || !(again.k == d.k)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  AffineOptions options;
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
  switch (mode & 3) {
    case 0: run<float>(data + 1, size - 1, true, options); break;
    case 1: run<double>(data + 1, size - 1, true, options); break;
    case 2: run<float>(data + 1, size - 1, false, options); break;
    default: run<double>(data + 1, size - 1, false, options); break;
  }
  return 0;
}
