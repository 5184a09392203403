// Polar decomposition X = Q S: plain / scaled Newton iteration and a rank-deficient fallback.
#include "polar.hpp"

#include "matrix_util.hpp"
#include "spectral.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace skewlab {

std::string_view toString(PolarMethod method) {
  switch (method) {
    case PolarMethod::newton: return "newton";
    case PolarMethod::scaled: return "scaled";
  }
  return "unknown";
}

std::optional<PolarMethod> parsePolarMethod(std::string_view name) {
  if (name == "newton") return PolarMethod::newton;
  if (name == "scaled") return PolarMethod::scaled;
  return std::nullopt;
}

namespace {

using namespace decompose_detail;

constexpr int kSingularRcondEps = 8;  // Phase 1 threshold, in units of eps (see polar.hpp)
constexpr int kStepTolEps = 64;       // Phase 2 stopping tolerance, in units of eps (see polar.hpp)
constexpr double kScalingOff = 1e-2;  // relative step below which scaling is switched off

// Phase 3: the rank-deficient path (see polar.hpp).
template <class Scalar> void rankDeficientPolar(const Mat3<Scalar>& x, PolarResult<Scalar>& out) {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  out.status = DecomposeStatus::singular;
  out.converged = true;
  const Scalar big = maxAbs(x);
  if (!(big > Scalar(0))) {
    out.Q = identity3<Scalar>();
    out.S = Mat3<Scalar>(Scalar(0));
    return;
  }
  const Mat3<Scalar> xn = scaledByPow2(x, -binaryExponent(big));
  const SpectralResult<Scalar> gram = spectralDecompose(glm::transpose(xn) * xn);
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return gram.k[a] > gram.k[b]; });
  const Vec3<Scalar> v0 = gram.U[order[0]], v1 = gram.U[order[1]], v2 = gram.U[order[2]];

  const Vec3<Scalar> w0 = xn * v0;
  const Scalar s0 = glm::length(w0);  // >= 0.5: the largest entry of xn is in [0.5, 1)
  const Vec3<Scalar> u0 = w0 / s0;
  Vec3<Scalar> w1 = xn * v1;
  w1 -= glm::dot(u0, w1) * u0;  // X v1 is orthogonal to u0 in exact arithmetic; remove the rounding
  const Scalar s1 = glm::length(w1);
  const Vec3<Scalar> u1 = s1 > Scalar(kSingularRcondEps) * eps * s0 ? w1 / s1 : anyPerpendicular(u0);
  Vec3<Scalar> u2 = glm::cross(u0, u1);
  const Mat3<Scalar> v(v0, v1, v2);
  if (glm::determinant(v) < Scalar(0)) u2 = -u2;  // det Q = det U det V = +1
  out.Q = Mat3<Scalar>(u0, u1, u2) * glm::transpose(v);
  out.S = symmetricPart(glm::transpose(out.Q) * x);
}

}  // namespace

template <class Scalar> PolarResult<Scalar> polarDecompose(const Mat3<Scalar>& x, PolarOptions options) {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, false, {}, {}, DecomposeStatus::ok};
  if (!allFinite(x)) {
    out.status = DecomposeStatus::not_finite;
    return out;
  }

  if (options.rankDeficientPath) {
    rankDeficientPolar(x, out);
    return out;
  }

  // Phase 1: conditioning test on the normalised matrix.
  const Scalar big = maxAbs(x);
  Scalar rcond(0);
  Mat3<Scalar> xn = x, xnInv;
  Scalar xnNorm(0), xnInvNorm(0);
  if (big > Scalar(0)) {
    xn = scaledByPow2(x, -binaryExponent(big));
    if (tryInversePivoted(xn, xnInv)) {  // pivoted: this inverse decides the hand (see matrix_util.hpp)
      xnNorm = frobeniusNorm(xn);
      xnInvNorm = frobeniusNorm(xnInv);
      rcond = Scalar(1) / (xnNorm * xnInvNorm);
    }
  }
  if (!(rcond > Scalar(kSingularRcondEps) * eps)) {
    rankDeficientPolar(x, out);
    return out;
  }

  // Phase 2: Newton iteration, plain or scaled (Higham 1986).
  // Scaled Newton is scale-invariant (g Q and Q^-T / g do not change when Q is multiplied by a
  // constant), so it starts from the normalised xn: Q_1 is the same as from X, every iterate is
  // well scaled, and no inverse needs rescaling (for X near the float subnormal range, X^-1 itself
  // would overflow). Q_0 = X still: the first step is measured from X. Plain Newton is not
  // scale-invariant and runs on X as given.
  // Phase 1 already inverted xn and took both norms: the scaled first step reuses them, and every
  // later step reuses ||Q_i||_F from the previous step's stopping test (same values, not recomputed).
  bool scaling = options.method == PolarMethod::scaled;
  Mat3<Scalar> q = scaling ? xn : x;
  Mat3<Scalar> qInv = xnInv;
  Scalar qNorm = xnNorm, qInvNorm = xnInvNorm;
  bool haveInverse = scaling;
  if (!scaling) {
    // Plain Newton runs on X as given, but its first inverse still comes from Phase 1's pivoted one
    // (X^-1 = 2^-e xn^-1, exact rescaling): the first step decides the hand.
    qInv = scaledByPow2(xnInv, -binaryExponent(big));
    haveInverse = allFinite(qInv);
  }
  if (options.keepIterates) out.iterates.push_back(x);
  Scalar previousStep = std::numeric_limits<Scalar>::infinity();
  while (out.iterations < options.maxIterations) {
    if (!haveInverse) {
      if (!tryInverse(q, qInv)) {  // cannot happen for an X that passed Phase 1; guard anyway
        out.iterates.clear();
        out.stepNorms.clear();
        out.iterations = 0;
        rankDeficientPolar(x, out);
        return out;
      }
      if (scaling) qInvNorm = frobeniusNorm(qInv);
    }
    haveInverse = false;
    Mat3<Scalar> next;
    if (scaling) {
      // sqrt of each norm separately: their ratio under/overflows in float for |x| ~ 1e+-30.
      const Scalar g = std::sqrt(qInvNorm) / std::sqrt(qNorm);
      next = (q * g + glm::transpose(qInv) / g) * Scalar(0.5);
    } else {
      next = (q + glm::transpose(qInv)) * Scalar(0.5);
    }
    const Scalar step = frobeniusNorm(next - (out.iterations == 0 ? x : q));  // ||Q_{i+1} - Q_i||
    const Scalar size = frobeniusNorm(next);
    q = next;
    qNorm = size;
    ++out.iterations;
    if (options.keepIterates) {
      out.iterates.push_back(q);
      out.stepNorms.push_back(step);
    }
    if (step <= Scalar(kStepTolEps) * eps * size ||
        (step >= previousStep && previousStep <= std::sqrt(eps) * size)) {
      out.converged = true;
      break;
    }
    if (scaling && step <= Scalar(kScalingOff) * size) scaling = false;
    previousStep = step;
  }
  out.Q = q;
  out.S = symmetricPart(glm::transpose(q) * x);
  if (!out.converged) out.status = DecomposeStatus::not_converged;
  if (!allFinite(out.Q) || !allFinite(out.S)) {  // only reachable through overflow in a capped run
    out.Q = out.S = identity3<Scalar>();
    out.converged = false;
    out.status = DecomposeStatus::not_converged;
  }
  return out;
}

template PolarResult<float> polarDecompose(const Mat3<float>&, PolarOptions);
template PolarResult<double> polarDecompose(const Mat3<double>&, PolarOptions);

}  // namespace skewlab
