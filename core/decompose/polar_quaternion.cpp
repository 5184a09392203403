// The quaternion route to the polar factor (Horn 1987, "Closed-form solution of absolute orientation
// using unit quaternions", JOSA A 4; Higham & Noferini 2016, "An algorithm to compute the polar
// decomposition of a 3 x 3 matrix", Numer. Algorithms 73).
#include "polar_quaternion.hpp"

#include "detail/decompose_rules.hpp"
#include "detail/matrix_util.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace skewlab {

namespace {

using namespace detail;
using Work = double;

// Phase 4's stopping test: a Halley step <= 8 eps l for double, <= 2^-13 l for float input
// (kQuaternionRootStepEps, kQuaternionFloatRootStep in tolerances.hpp).
template <class Scalar> constexpr Work rootStepTolerance() {
  return std::is_same_v<Scalar, float> ? Work(kQuaternionFloatRootStep)
                                       : kQuaternionRootStepEps * std::numeric_limits<Work>::epsilon();
}

// Phase 6's acceptance bound on ||skew(Q^T X)||_F / ||X||_F: 64 eps of double for double input,
// one eps of float for float input (the float factors are rounded to ~eps anyway).
template <class Scalar> constexpr Work acceptResidual() {
  return std::is_same_v<Scalar, float> ? Work(std::numeric_limits<float>::epsilon())
                                       : kQuaternionPolarAcceptEps * std::numeric_limits<Work>::epsilon();
}

inline Work det3(Work a00, Work a01, Work a02, Work a10, Work a11, Work a12, Work a20, Work a21, Work a22) {
  return a00 * (a11 * a22 - a12 * a21) - a01 * (a10 * a22 - a12 * a20) + a02 * (a10 * a21 - a11 * a20);
}


// Phases 5-6 for one quaternion (w, x, y, z), any length: Q = hand R(q) by the homogeneous formula,
// t = Q^T X and the relative skew residual ||skew(t)||_F / ||X||_F.
struct QuaternionFit {
  Work w, x, y, z;
  Mat3<Work> q;
  Work t[3][3];
  Work skewResidual;
};
QuaternionFit fitQuaternion(const Mat3<Work>& xw, Work hand, Work w, Work x, Work y, Work z, Work n) {
  QuaternionFit f{w, x, y, z, Mat3<Work>(1.0), {}, std::numeric_limits<Work>::infinity()};
  const Work qq = w * w + x * x + y * y + z * z;
  if (!(qq > 0) || !std::isfinite(qq)) return f;
  const Work r = hand / qq;  // homogeneous form: exact for any |q|
  f.q[0] = Vec3<Work>(w * w + x * x - y * y - z * z, 2 * (x * y + w * z), 2 * (x * z - w * y)) * r;
  f.q[1] = Vec3<Work>(2 * (x * y - w * z), w * w - x * x + y * y - z * z, 2 * (y * z + w * x)) * r;
  f.q[2] = Vec3<Work>(2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z) * r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.t[i][j] = f.q[i][0] * xw[j][0] + f.q[i][1] * xw[j][1] + f.q[i][2] * xw[j][2];
  const Work k01 = f.t[0][1] - f.t[1][0], k02 = f.t[0][2] - f.t[2][0], k12 = f.t[1][2] - f.t[2][1];
  f.skewResidual = std::sqrt(((k01 * k01 + k02 * k02) + k12 * k12) / (2 * n));  // ||skew||^2 = sum k^2 / 2
  return f;
}

// Phase 6b: Q' = Q R(e), ((tr S) I - S) e = 2 k with skew(t) = [k]x, as the quaternion q (1, e / 2).
QuaternionFit polish(const Mat3<Work>& xw, Work hand, const QuaternionFit& f, Work n) {
  const auto& t = f.t;
  const Vec3<Work> k((t[2][1] - t[1][2]) / 2, (t[0][2] - t[2][0]) / 2, (t[1][0] - t[0][1]) / 2);
  const Work trace = t[0][0] + t[1][1] + t[2][2];
  Mat3<Work> m;  // (tr S) I - S, S = sym(t); symmetric, so column/row order does not matter
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] = (i == j ? trace : Work(0)) - (t[i][j] + t[j][i]) / 2;
  const Mat3<Work> cof = cofactorMatrix(m);
  const Work det = glm::dot(m[0], cof[0]);
  if (!(std::abs(det) > 0)) return f;
  const Vec3<Work> e = (glm::transpose(cof) * k) * (2 / det);  // m^-1 = cof^T / det
  const Vec3<Work> h = e * Work(0.5), v(f.x, f.y, f.z);
  const Vec3<Work> nv = v + f.w * h + glm::cross(v, h);  // q (1, h): Hamilton product
  return fitQuaternion(xw, hand, f.w - glm::dot(v, h), nv.x, nv.y, nv.z, n);
}

}  // namespace

template <class Scalar> QuaternionPolarResult<Scalar> quaternionPolar(const Mat3<Scalar>& x, bool checkConditioning) {
  QuaternionPolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, 0.0,
                                    std::numeric_limits<double>::infinity(), QuaternionPolarOutcome::rejected};

  // Phase 1: float as is; double by a power of two.
  const int exponent = doubleWorkExponent(x);
  const Mat3<Work> xw = exponent == 0 ? Mat3<Work>(x) : Mat3<Work>(scaledByPow2(x, -exponent));

  // Phase 2: n, c, d and the conditioning decision; A = h X.
  const Mat3<Work> cof = cofactorMatrix(xw);
  const Work n = sumOfSquares(xw), c = sumOfSquares(cof);
  const Work signedDet = glm::dot(xw[0], cof[0]);
  const Work d = std::abs(signedDet);
  out.rcond = n > 0 && c > 0 ? d / std::sqrt(n * c) : 0.0;
  // Phase 1's rank test (decompose_rules.inl), in float's eps: rcond is computed in double.
  if (checkConditioning && std::is_same_v<Scalar, float> && !rcondAbove(float(out.rcond), kSingularRcondEps)) {
    out.outcome = QuaternionPolarOutcome::rankDeficient;
    return out;
  }
  if (!(n > 0) || !std::isfinite(n * n)) return out;
  // Double input: the quartic is built from cof X and det X, which for a nearly rank-1 X are
  // rounding noise (its 2x2 minors cancel); the cofactor trust test (decompose_rules.inl) hands
  // those, and every X with rcond < 2^-10, to scaled Newton.
  if (!std::is_same_v<Scalar, float> && !cofactorInverseTrusted(n, std::sqrt(n), std::sqrt(c), d)) return out;
  const Work hand = signedDet < 0 ? -1 : 1;
  const Mat3<Work> a = xw * hand;

  // Phase 3: Horn's symmetric matrix B; a_rc = a[c][r] (glm is column-major).
  const Work a00 = a[0][0], a01 = a[1][0], a02 = a[2][0];
  const Work a10 = a[0][1], a11 = a[1][1], a12 = a[2][1];
  const Work a20 = a[0][2], a21 = a[1][2], a22 = a[2][2];
  const Work b00 = a00 + a11 + a22, b01 = a21 - a12, b02 = a02 - a20, b03 = a10 - a01;
  const Work b11 = a00 - a11 - a22, b12 = a01 + a10, b13 = a02 + a20;
  const Work b22 = a11 - a00 - a22, b23 = a12 + a21;
  const Work b33 = a22 - a00 - a11;

  // Phase 4: the largest root of p(l) = l^4 - 2 n l^2 - 8 d l + n^2 - 4 c, from an upper bound.
  const Work p2 = -2 * n, p1 = -8 * d, p0 = n * n - 4 * c;
  Work l = std::sqrt(n + 2 * std::sqrt(c + 2 * d * std::sqrt(3 * n)));
  bool rootFound = false;
  while (out.rootSteps < kMaxHalleySteps) {
    const Work l2 = l * l;
    const Work p = (l2 + p2) * l2 + p1 * l + p0;
    const Work dp = (4 * l2 + 2 * p2) * l + p1;
    const Work ddp = 12 * l2 + 2 * p2;
    const Work step = 2 * p * dp / (2 * dp * dp - p * ddp);  // Halley: cubic convergence
    l -= step;
    ++out.rootSteps;
    if (std::abs(step) <= rootStepTolerance<Scalar>() * l) {
      rootFound = true;
      break;
    }
  }
  if (!rootFound || !std::isfinite(l)) return out;

  // Phase 5: eigenvector = the column of adj(B - l I) with the largest diagonal entry. adj(N)(i, j) =
  // (-1)^(i+j) minor(j, i), and N is symmetric.
  const Work n00 = b00 - l, n11 = b11 - l, n22 = b22 - l, n33 = b33 - l;
  const Work d0 = det3(n11, b12, b13, b12, n22, b23, b13, b23, n33);
  const Work d1 = det3(n00, b02, b03, b02, n22, b23, b03, b23, n33);
  const Work d2 = det3(n00, b01, b03, b01, n11, b13, b03, b13, n33);
  const Work d3 = det3(n00, b01, b02, b01, n11, b12, b02, b12, n22);
  const Work e0 = std::abs(d0), e1 = std::abs(d1), e2 = std::abs(d2), e3 = std::abs(d3);
  Work w, qx, qy, qz;
  if (e0 >= e1 && e0 >= e2 && e0 >= e3) {
    w = d0;
    qx = -det3(b01, b02, b03, b12, n22, b23, b13, b23, n33);
    qy = det3(b01, b02, b03, n11, b12, b13, b13, b23, n33);
    qz = -det3(b01, b02, b03, n11, b12, b13, b12, n22, b23);
  } else if (e1 >= e2 && e1 >= e3) {
    w = -det3(b01, b12, b13, b02, n22, b23, b03, b23, n33);
    qx = d1;
    qy = -det3(n00, b02, b03, b01, b12, b13, b03, b23, n33);
    qz = det3(n00, b02, b03, b01, b12, b13, b02, n22, b23);
  } else if (e2 >= e3) {
    w = det3(b01, n11, b13, b02, b12, b23, b03, b13, n33);
    qx = -det3(n00, b01, b03, b02, b12, b23, b03, b13, n33);
    qy = d2;
    qz = -det3(n00, b01, b03, b01, n11, b13, b02, b12, b23);
  } else {
    w = -det3(b01, n11, b12, b02, b12, n22, b03, b13, b23);
    qx = det3(n00, b01, b02, b02, b12, n22, b03, b13, b23);
    qy = -det3(n00, b01, b02, b01, n11, b12, b03, b13, b23);
    qz = d3;
  }
  if (!(w * w + qx * qx + qy * qy + qz * qz > 0)) return out;
  QuaternionFit fit = fitQuaternion(xw, hand, w, qx, qy, qz, n);

  // Phase 6b (polish; double input): one linearised correction Q' = Q R(e) with
  // ((tr S) I - S) e = 2 axial(skew(Q^T X)), the first-order condition for Q'^T X symmetric (its
  // matrix has eigenvalues s_i + s_j >= s2 + s3, well conditioned exactly when the polar factor
  // is). The adjugate's rounding leaves Q off by ~eps ||X|| / (s2 + s3) in the plane of the two
  // small singular vectors, which the skew residual (relative to ||X||) hardly shows; one step
  // takes that to ~eps, as Newton's last step does. Float input, solved in double, needs none.
  if (!std::is_same_v<Scalar, float>) {
    const QuaternionFit polished = polish(xw, hand, fit, n);
    if (polished.skewResidual < fit.skewResidual) fit = polished;
  }
  out.skewResidual = fit.skewResidual;
  if (!(out.skewResidual <= acceptResidual<Scalar>())) return out;
  const auto& t = fit.t;
  const Mat3<Work>& q = fit.q;
  Mat3<Scalar> s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s[j][i] = Scalar((t[i][j] + t[j][i]) * Work(0.5));
  if (exponent != 0) s = scaledByPow2(s, exponent);
  const Mat3<Scalar> qs(q);
  // Float input cannot overflow here (|S| <= sqrt 3 ||X||_F in double); rescaled double input can.
  if (!std::is_same_v<Scalar, float> && (!allFinite(qs) || !allFinite(s))) return out;
  out.Q = qs;
  out.S = s;
  out.outcome = QuaternionPolarOutcome::accepted;
  return out;
}

template QuaternionPolarResult<float> quaternionPolar(const Mat3<float>&, bool);
template QuaternionPolarResult<double> quaternionPolar(const Mat3<double>&, bool);

}  // namespace skewlab
