// Symmetric 3x3 eigen-decomposition: cyclic Jacobi and (shifted) QR iteration.
#include "spectral.hpp"

#include "spectral_direct.hpp"
#include "detail/decompose_rules.hpp"
#include "detail/matrix_util.hpp"
#include "detail/qr.hpp"

#include <array>

namespace skewlab {

std::string_view toString(SpectralMethod method) {
  switch (method) {
    case SpectralMethod::jacobi: return "jacobi";
    case SpectralMethod::qr: return "qr";
    case SpectralMethod::direct: return "direct";
  }
  return "unknown";
}

std::optional<SpectralMethod> parseSpectralMethod(std::string_view name) {
  if (name == "jacobi") return SpectralMethod::jacobi;
  if (name == "qr") return SpectralMethod::qr;
  if (name == "direct") return SpectralMethod::direct;
  return std::nullopt;
}

namespace {

using namespace detail;

static_assert(SpectralOptions{}.maxIterations == kDefaultMaxIterations);

// a[r][c], row-major, so that the Jacobi formulas read as in Golub & Van Loan.
template <class Scalar> using Array33 = std::array<std::array<Scalar, 3>, 3>;

// Phase: one Jacobi rotation zeroing a[p][q] (Golub & Van Loan, Algorithm 8.5.1 sym.schur2).
template <class Scalar> void jacobiRotate(Array33<Scalar>& a, Array33<Scalar>& v, int p, int q) {
  const Scalar apq = a[p][q];
  const Scalar theta = (a[q][q] - a[p][p]) / (Scalar(2) * apq);
  // t = tan of the rotation angle, the smaller root of t^2 + 2 theta t - 1 = 0. For huge theta,
  // theta^2 would overflow; then t ~ 1 / (2 theta) to working precision.
  Scalar t;
  if (std::abs(theta) > Scalar(1) / std::numeric_limits<Scalar>::epsilon())
    t = Scalar(1) / (Scalar(2) * theta);
  else
    t = (theta >= Scalar(0) ? Scalar(1) : Scalar(-1)) / (std::abs(theta) + std::sqrt(Scalar(1) + theta * theta));
  const Scalar c = Scalar(1) / std::sqrt(Scalar(1) + t * t);
  const Scalar s = t * c;
  a[p][p] -= t * apq;
  a[q][q] += t * apq;
  a[p][q] = a[q][p] = Scalar(0);
  const int r = 3 - p - q;  // the third index
  const Scalar arp = a[r][p], arq = a[r][q];
  a[r][p] = a[p][r] = c * arp - s * arq;
  a[r][q] = a[q][r] = s * arp + c * arq;
  for (int i = 0; i < 3; ++i) {
    const Scalar vip = v[i][p], viq = v[i][q];
    v[i][p] = c * vip - s * viq;
    v[i][q] = s * vip + c * viq;
  }
}

template <class Scalar> SpectralResult<Scalar> jacobi(const Mat3<Scalar>& sn, int maxSweeps) {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  Array33<Scalar> a{}, v{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      a[r][c] = sn[c][r];
      v[r][c] = r == c ? Scalar(1) : Scalar(0);
    }
  // 16 eps: the S handed over by the polar step carries a few eps of rounding in every entry (3-term
  // dot products of entries of Q and X); below 16 eps sqrt(|a_pp a_qq|) an off-diagonal is
  // indistinguishable from it, and rotating on it would spin a (nearly) repeated eigenspace by an
  // arbitrary angle. The error this leaves is 16 eps relative per eigenvalue (Demmel & Veselic).
  // Compared squared (a_pq^2 <= tol^2 |a_pp a_qq|): the same test without two square roots per pair.
  // sn is normalised (largest entry in [0.5, 1)), so the product cannot overflow; if it underflows
  // the test only gets stricter, and the absolute floor (eps^2 ||sn||_F) then decides.
  const Scalar absoluteFloor = eps * eps * frobeniusNorm(sn);
  auto negligible = [&](int p, int q) { return offDiagonalNegligible(a[p][q], a[p][p], a[q][q], absoluteFloor, eps); };
  constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  SpectralResult<Scalar> out{};
  out.converged = false;
  out.iterations = 0;
  for (;;) {
    bool diagonal = true;
    for (const auto& pq : pairs) diagonal = diagonal && negligible(pq[0], pq[1]);
    if (diagonal) {
      out.converged = true;
      break;
    }
    if (out.iterations >= maxSweeps) break;
    ++out.iterations;
    for (const auto& pq : pairs)
      if (!negligible(pq[0], pq[1])) jacobiRotate(a, v, pq[0], pq[1]);
  }
  for (int c = 0; c < 3; ++c) {
    out.k[c] = a[c][c];
    for (int r = 0; r < 3; ++r) out.U[c][r] = v[r][c];
  }
  return out;
}

// Wilkinson shift of the symmetric 2x2 [[x, y], [y, z]]: its eigenvalue closer to z.
template <class Scalar> Scalar wilkinsonShift(Scalar x, Scalar y, Scalar z) {
  const Scalar d = (x - z) / Scalar(2);
  if (y == Scalar(0)) return z;
  const Scalar sign = d >= Scalar(0) ? Scalar(1) : Scalar(-1);
  return z - sign * y * y / (std::abs(d) + std::hypot(d, y));
}

template <class Scalar> SpectralResult<Scalar> qrIteration(const Mat3<Scalar>& sn, int maxSteps, bool shift) {
  const Scalar tol = Scalar(kQrDeflationEps) * std::numeric_limits<Scalar>::epsilon() * frobeniusNorm(sn);
  Mat3<Scalar> a = sn;
  Mat3<Scalar> u = identity3<Scalar>();
  SpectralResult<Scalar> out{};
  out.converged = false;
  out.iterations = 0;
  // glm is m[column][row]: the strictly lower entries are (row 1, col 0), (row 2, col 0), (row 2, col 1).
  auto lastRowDone = [&] { return std::abs(a[0][2]) <= tol && std::abs(a[1][2]) <= tol; };
  for (;;) {
    if (lastRowDone() && std::abs(a[0][1]) <= tol) {
      out.converged = true;
      break;
    }
    if (out.iterations >= maxSteps) break;
    ++out.iterations;
    Scalar mu(0);
    if (shift) {
      // Active block: all three rows until the last row has decoupled, then the leading 2x2.
      if (!lastRowDone())
        mu = wilkinsonShift(a[1][1], a[2][1], a[2][2]);
      else
        mu = wilkinsonShift(a[0][0], a[1][0], a[1][1]);
    }
    const Mat3<Scalar> shiftI = identity3<Scalar>() * mu;
    const QrResult<Scalar> qr = qrDecompose(a - shiftI);
    a = qr.R * qr.Q + shiftI;  // = Q^T A Q: a similarity, so the eigenvalues are kept
    a = symmetricPart(a);      // keep the rounding from drifting the problem away from symmetric
    u = u * qr.Q;
  }
  // Up to 20 accumulated QR steps leave U orthogonal only to ~66 eps (unshifted, at the cap):
  // re-orthonormalise (Gram-Schmidt, third column by cross product on the side it was) so that
  // U^T U = I to a few eps whatever the step count.
  const Vec3<Scalar> u0 = glm::normalize(u[0]);
  const Vec3<Scalar> u1 = glm::normalize(u[1] - glm::dot(u0, u[1]) * u0);
  const Vec3<Scalar> u2 = glm::cross(u0, u1);
  out.U = Mat3<Scalar>(u0, u1, glm::dot(u2, u[2]) < Scalar(0) ? -u2 : u2);
  out.k = Vec3<Scalar>(a[0][0], a[1][1], a[2][2]);
  return out;
}

}  // namespace

template <class Scalar> SpectralResult<Scalar> spectralDecompose(const Mat3<Scalar>& s, SpectralOptions options) {
  if (options.method == SpectralMethod::direct) {
    const DirectEigenResult<Scalar> direct = directEigen(s);
    if (direct.accepted) return {direct.U, direct.k, 0, true, SpectralMethod::direct};
  }
  const Mat3<Scalar> sym = symmetricPart(s);
  if (!allFinite(sym)) return {identity3<Scalar>(), Vec3<Scalar>(Scalar(0)), 0, false};
  const Scalar big = maxAbs(sym);
  if (big == Scalar(0)) return {identity3<Scalar>(), Vec3<Scalar>(Scalar(0)), 0, true};
  // Exact power-of-two normalisation; eigenvalues scale back by the same power.
  const int e = binaryExponent(big);
  const Mat3<Scalar> sn = scaledByPow2(sym, -e);
  const int cap = std::max(0, options.maxIterations);
  SpectralResult<Scalar> out = options.method == SpectralMethod::qr ? qrIteration(sn, cap, options.qrShift)
                                                                    : jacobi(sn, cap);
  out.methodUsed = options.method == SpectralMethod::qr ? SpectralMethod::qr : SpectralMethod::jacobi;
  for (int i = 0; i < 3; ++i) out.k[i] = std::ldexp(out.k[i], e);
  // Both methods build U from rotations, but guard the hand anyway: S = U K U^T holds for -u_i too.
  if (glm::determinant(out.U) < Scalar(0)) out.U[2] = -out.U[2];
  return out;
}

template SpectralResult<float> spectralDecompose(const Mat3<float>&, SpectralOptions);
template SpectralResult<double> spectralDecompose(const Mat3<double>&, SpectralOptions);

}  // namespace skewlab
