// Polar decomposition X = Q S: plain / scaled Newton iteration and a rank-deficient fallback.
#include "polar.hpp"

#include "polar_quaternion.hpp"
#include "detail/decompose_rules.hpp"
#include "detail/matrix_util.hpp"
#include "detail/rank_deficient_polar.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace skewlab {

std::string_view toString(PolarMethod method) {
  switch (method) {
    case PolarMethod::newton: return "newton";
    case PolarMethod::scaled: return "scaled";
    case PolarMethod::quaternion: return "quaternion";
  }
  return "unknown";
}

std::optional<PolarMethod> parsePolarMethod(std::string_view name) {
  if (name == "newton") return PolarMethod::newton;
  if (name == "scaled") return PolarMethod::scaled;
  if (name == "quaternion") return PolarMethod::quaternion;
  return std::nullopt;
}

namespace {

using namespace detail;

static_assert(PolarOptions{}.maxIterations == kDefaultMaxIterations);

// Phase 1 result: X normalised by a power of two, its inverse transposed and the two norms.
template <class Scalar> struct Conditioning {
  Mat3<Scalar> xn;      // X 2^-e, largest entry in [0.5, 1)
  Mat3<Scalar> xnInvT;  // xn^-T; meaningful only when rcond > 0
  Scalar xnNorm;        // ||xn||_F
  Scalar xnInvNorm;     // ||xn^-1||_F
  Scalar rcond;         // 1 / (||xn||_F ||xn^-1||_F); 0 when xn is singular to working precision
  int exponent;         // e
};

// Phase 1: conditioning test on the normalised matrix.
template <class Scalar> Conditioning<Scalar> conditioning(const Mat3<Scalar>& x) {
  Conditioning<Scalar> c{x, Mat3<Scalar>(Scalar(0)), Scalar(0), Scalar(0), Scalar(0), 0};
  const Scalar big = maxAbs(x);
  if (!(big > Scalar(0))) return c;
  c.exponent = binaryExponent(big);
  c.xn = scaledByPow2(x, -c.exponent);
  // Entries of xn are below 1 in magnitude with the largest >= 0.5: ||xn||_F^2 is in [0.25, 9) and
  // no cofactor or determinant can overflow (an underflowing one fails the trust test below).
  const Scalar normSq = sumOfSquares(c.xn);
  c.xnNorm = std::sqrt(normSq);
  const Mat3<Scalar> cof = cofactorMatrix(c.xn);
  const Scalar det = glm::dot(c.xn[0], cof[0]);
  const Scalar cofNorm = frobeniusNorm(cof);
  // Phase 1 takes the cofactor inverse when both ||cof X|| >= 2^-10 ||X||^2 and rcond >= 2^-10
  // (decompose_rules.inl): then cofactors and det carry <= ~2^10 * 6 eps relative error, like any
  // stable inverse at that condition; otherwise pivoted elimination decides.
  if (cofactorInverseTrusted(normSq, c.xnNorm, cofNorm, std::abs(det))) {
    c.xnInvT = cof * (Scalar(1) / det);  // xn^-T = cof(xn) / det xn
    c.xnInvNorm = cofNorm / std::abs(det);
    c.rcond = std::abs(det) / (c.xnNorm * cofNorm);
    return c;
  }
  // Nearly rank-1 or poorly conditioned: the adjugate may cancel (see matrix_util.hpp), so the
  // inverse that decides the hand comes from pivoted elimination.
  Mat3<Scalar> inverse;
  if (tryInversePivoted(c.xn, inverse)) {
    c.xnInvT = glm::transpose(inverse);
    c.xnInvNorm = frobeniusNorm(inverse);
    c.rcond = Scalar(1) / (c.xnNorm * c.xnInvNorm);
  }
  return c;
}

// Phase 2 stopping test for a step ||Q_{i+1} - Q_i||_F = step with ||Q_{i+1}||_F = size.
template <class Scalar> bool newtonConverged(Scalar step, Scalar previousStep, Scalar size, bool unscaledStep) {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  if (step <= Scalar(kStepTolEps) * eps * size) return true;
  // Predictive: an unscaled step from a nearly orthogonal Q_i leaves Q_{i+1} off by ~step^2 / 2.
  if (unscaledStep && step <= std::sqrt(Scalar(kPredictEps) * eps)) return true;
  return step >= previousStep && previousStep <= std::sqrt(eps) * size;  // the rounding floor
}

// Phase 2, scaled Newton (Higham 1986) from the normalised xn, with cofactor inverses.
template <class Scalar>
PolarResult<Scalar> scaledNewton(const Mat3<Scalar>& x, const Conditioning<Scalar>& c, const PolarOptions& options) {
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, false, {}, {}, DecomposeStatus::ok};
  // Scaled Newton is scale-invariant (g Q and Q^-T / g do not change when Q is multiplied by a
  // constant), so it starts from xn: Q_1 is the same as from X, every iterate is well scaled, and
  // no inverse needs rescaling (for X near the float subnormal range, X^-1 itself would overflow).
  // Q_0 = X still: the first step is measured from X. Phase 1's inverse and norms feed the first
  // step; later steps reuse ||Q_i||_F from the previous stopping test.
  Mat3<Scalar> q = c.xn, qInvT = c.xnInvT;
  Scalar qNorm = c.xnNorm, qInvNorm = c.xnInvNorm;
  bool scaling = true;
  Scalar previousStep = std::numeric_limits<Scalar>::infinity();
  if (options.keepIterates) out.iterates.push_back(x);
  while (out.iterations < options.maxIterations) {
    if (out.iterations > 0) {
      const Mat3<Scalar> cof = cofactorMatrix(q);
      const Scalar det = glm::dot(q[0], cof[0]);
      if (!(det != Scalar(0)) || !std::isfinite(det)) return rankDeficientPolar(x);  // guard; see polar.hpp
      qInvT = cof * (Scalar(1) / det);
      if (scaling) qInvNorm = frobeniusNorm(cof) / std::abs(det);
    }
    const bool scaledStep = scaling;
    Mat3<Scalar> next;
    if (scaledStep) {
      // sqrt of each norm separately: their ratio under/overflows in float for |x| ~ 1e+-30.
      const Scalar g = std::sqrt(qInvNorm) / std::sqrt(qNorm);
      next = (q * g + qInvT * (Scalar(1) / g)) * Scalar(0.5);
    } else {
      next = (q + qInvT) * Scalar(0.5);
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
    if (newtonConverged(step, previousStep, size, !scaledStep)) {
      out.converged = true;
      break;
    }
    if (scaling && step <= Scalar(kScalingOff) * size) scaling = false;
    previousStep = step;
  }
  out.Q = q;
  return out;
}

// Phase 2, plain Newton (the source text's iteration) on X as given: not scale-invariant, so each
// inverse is taken on a power-of-two-rescaled copy and can neither under- nor overflow.
template <class Scalar>
PolarResult<Scalar> plainNewton(const Mat3<Scalar>& x, const Conditioning<Scalar>& c, const PolarOptions& options) {
  PolarResult<Scalar> out{identity3<Scalar>(), identity3<Scalar>(), 0, false, {}, {}, DecomposeStatus::ok};
  Mat3<Scalar> q = x;
  // The first inverse still comes from Phase 1 (X^-T = 2^-e xn^-T, exact rescaling): it decides the hand.
  Mat3<Scalar> qInvT = scaledByPow2(c.xnInvT, -c.exponent);
  bool haveInverse = allFinite(qInvT);
  Scalar previousStep = std::numeric_limits<Scalar>::infinity();
  if (options.keepIterates) out.iterates.push_back(x);
  while (out.iterations < options.maxIterations) {
    if (!haveInverse) {
      // Pivoted elimination on the normalised iterate: for a huge ill-conditioned X, Q_1 = X / 2 to
      // working precision and its adjugate determinant can cancel to exactly 0.
      const int e = binaryExponent(maxAbs(q));
      Mat3<Scalar> inverse;
      if (!tryInversePivoted(scaledByPow2(q, -e), inverse)) return rankDeficientPolar(x);  // guard; see polar.hpp
      qInvT = scaledByPow2(glm::transpose(inverse), -e);  // (2^e N)^-T = 2^-e N^-T
    }
    haveInverse = false;
    const Mat3<Scalar> next = (q + qInvT) * Scalar(0.5);
    const Scalar step = frobeniusNorm(next - q);
    const Scalar size = frobeniusNorm(next);
    q = next;
    ++out.iterations;
    if (options.keepIterates) {
      out.iterates.push_back(q);
      out.stepNorms.push_back(step);
    }
    if (newtonConverged(step, previousStep, size, true)) {
      out.converged = true;
      break;
    }
    previousStep = step;
  }
  out.Q = q;
  return out;
}

}  // namespace

template <class Scalar> PolarResult<Scalar> polarDecompose(const Mat3<Scalar>& x, PolarOptions options) {
  if (!allFinite(x))
    return {identity3<Scalar>(), identity3<Scalar>(), 0, false, {}, {}, DecomposeStatus::not_finite};
  if (options.rankDeficientPath) return rankDeficientPolar(x);

  // Phase 1 and 2 for the quaternion method: float input is judged (and solved) in double by
  // quaternionPolar itself; double input gets Phase 1 here first. A rejected result goes on to
  // scaled Newton.
  const bool quaternion = options.method == PolarMethod::quaternion && !options.keepIterates;
  if (quaternion && std::is_same_v<Scalar, float>) {
    const QuaternionPolarResult<Scalar> qp = quaternionPolar(x, true);
    if (qp.outcome == QuaternionPolarOutcome::rankDeficient) return rankDeficientPolar(x);
    if (qp.outcome == QuaternionPolarOutcome::accepted)
      return {qp.Q, qp.S, qp.rootSteps, true, {}, {}, DecomposeStatus::ok, PolarMethod::quaternion};
  }

  // Phase 1: conditioning test on the normalised matrix.
  const Conditioning<Scalar> c = conditioning(x);
  if (!rcondAbove(c.rcond, kSingularRcondEps)) return rankDeficientPolar(x);

  if (quaternion && !std::is_same_v<Scalar, float>) {
    const QuaternionPolarResult<Scalar> qp = quaternionPolar(x);
    if (qp.outcome == QuaternionPolarOutcome::accepted)
      return {qp.Q, qp.S, qp.rootSteps, true, {}, {}, DecomposeStatus::ok, PolarMethod::quaternion};
  }
  // Phase 2: Newton iteration, scaled (Higham 1986) or plain.
  PolarResult<Scalar> out = options.method == PolarMethod::newton ? plainNewton(x, c, options) : scaledNewton(x, c, options);
  out.methodUsed = options.method == PolarMethod::newton ? PolarMethod::newton : PolarMethod::scaled;
  if (out.status != DecomposeStatus::ok) return out;  // the rank-deficient guard fired
  out.S = symmetricPart(glm::transpose(out.Q) * x);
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
