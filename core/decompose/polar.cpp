// Polar decomposition X = Q S: plain / scaled Newton iteration and a rank-deficient fallback.
#include "polar.hpp"

#include "matrix_util.hpp"
#include "rank_deficient_polar.hpp"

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

}  // namespace

template <class Scalar> PolarResult<Scalar> polarDecompose(const Mat3<Scalar>& x, PolarOptions options) {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, false, {}, {}, DecomposeStatus::ok};
  if (!allFinite(x)) {
    out.status = DecomposeStatus::not_finite;
    return out;
  }

  if (options.rankDeficientPath) {
    out = rankDeficientPolar(x);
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
    out = rankDeficientPolar(x);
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
        return rankDeficientPolar(x);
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
