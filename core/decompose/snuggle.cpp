// The 24 proper signed permutations and the closest-to-reference choice among them.
#include "snuggle.hpp"

#include "detail/decompose_rules.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace skewlab {

namespace {

// The trace loop below writes the four sign patterns of each axis order as explicit sums; this ties
// them to the table: candidate 4 o + k has signs parity(o) * (+++, --+, -+-, +--)[k].
constexpr bool tracePatternsMatchTable() {
  constexpr int patterns[4][3] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    const SnuggleCandidateTerms& first = kSnuggleCandidates[i - i % 4];
    const int parity = first.sign[0] * first.sign[1] * first.sign[2];
    for (int j = 0; j < 3; ++j)
      if (kSnuggleCandidates[i].sign[j] != parity * patterns[i % 4][j] || kSnuggleCandidates[i].axis[j] != first.axis[j])
        return false;
  }
  return true;
}
static_assert(tracePatternsMatchTable());

bool validIndex(int index) { return index >= 0 && index < kSnuggleCandidateCount; }

// m C_i without a matrix product: column j of m C_i is sign_j * column axis[j] of m (exactly what
// the product computes, since every other term is a product with 0).
template <class Scalar> Mat3<Scalar> timesCandidate(const Mat3<Scalar>& m, int index) {
  const SnuggleCandidateTerms& t = snuggleCandidateTerms(index);
  Mat3<Scalar> out;
  for (int j = 0; j < 3; ++j) out[j] = m[t.axis[j]] * Scalar(t.sign[j]);
  return out;
}

}  // namespace

std::array<int, 3> snuggleCandidatePermutation(int index) { return snuggleCandidateTerms(index).axis; }

template <class Scalar> Mat3<Scalar> snuggleCandidate(int index) {
  if (!validIndex(index)) return Mat3<Scalar>(Scalar(1));
  const SnuggleCandidateTerms& t = snuggleCandidateTerms(index);
  Mat3<Scalar> c(Scalar(0));
  for (int j = 0; j < 3; ++j) c[j][t.axis[j]] = Scalar(t.sign[j]);
  return c;
}

template <class Scalar> Scalar rotationAngle(const Mat3<Scalar>& d) {
  // m[column][row]; vee(D - D^T) = (d21 - d12, d02 - d20, d10 - d01) in (row, column) terms.
  const Vec3<Scalar> twiceSinAxis(d[1][2] - d[2][1], d[2][0] - d[0][2], d[0][1] - d[1][0]);
  const Scalar sine = glm::length(twiceSinAxis) / Scalar(2);
  const Scalar cosine = (d[0][0] + d[1][1] + d[2][2] - Scalar(1)) / Scalar(2);
  return std::atan2(sine, cosine);
}

template <class Scalar>
SnuggleResult<Scalar> snuggle(const Mat3<Scalar>& u, const Vec3<Scalar>& k, const Mat3<Scalar>& reference,
                              SnuggleAngles angles) {
  // 8 eps in trace: each candidate trace is a sum of three entries of D (|sum| <= 3), rounded twice,
  // so two traces that are equal in exact arithmetic differ by <= 4 eps; 8 eps treats those as ties
  // (e.g. both in-plane choices at exactly 45 degrees) and gives them to the lowest index, while a
  // chosen trace is never more than 8 + 4 = 12 eps below the best one.
  const Scalar tieTol = detail::snuggleTieTolerance(Scalar(0));
  const Mat3<Scalar> d = glm::transpose(reference) * u;  // D C_i = reference^T U C_i
  // All 24 traces first (no branches), then the first best within the tie tolerance.
  // tr(D C_i) = sum_j sign_j D(j, axis_j) (glm is m[column][row]). Per axis order the three entries
  // are read once and the four sign patterns are sums of them: the same additions, in the same
  // order, as the signed sum, so the same bits.
  std::array<Scalar, kSnuggleCandidateCount> traces;
  for (int order = 0; order < kSnuggleCandidateCount / 4; ++order) {
    const SnuggleCandidateTerms& t = kSnuggleCandidates[order * 4];
    const Scalar parity = Scalar(t.sign[0] * t.sign[1] * t.sign[2]);
    const Scalar a = parity * d[t.axis[0]][0], b = parity * d[t.axis[1]][1], c = parity * d[t.axis[2]][2];
    traces[order * 4 + 0] = (a + b) + c;     // + + +
    traces[order * 4 + 1] = (-a - b) + c;    // - - +
    traces[order * 4 + 2] = (-a + b) - c;    // - + -
    traces[order * 4 + 3] = (a - b) - c;     // + - -
  }
  int best = 0;
  Scalar bestTrace = std::numeric_limits<Scalar>::quiet_NaN();
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    const Scalar trace = traces[i];
    if (detail::outranks(trace, bestTrace, tieTol) || (std::isnan(bestTrace) && !std::isnan(trace))) {
      best = i;
      bestTrace = trace;
    }
  }
  SnuggleResult<Scalar> out{};
  out.index = best;
  out.U = timesCandidate(u, best);
  const std::array<int, 3> perm = snuggleCandidatePermutation(best);
  out.k = Vec3<Scalar>(k[perm[0]], k[perm[1]], k[perm[2]]);
  out.angleRad = rotationAngle(timesCandidate(d, best));
  if (angles == SnuggleAngles::all)
    for (int i = 0; i < kSnuggleCandidateCount; ++i) out.candidateAnglesRad[i] = rotationAngle(timesCandidate(d, i));
  else
    out.candidateAnglesRad.fill(std::numeric_limits<Scalar>::quiet_NaN());
  return out;
}

template Mat3<float> snuggleCandidate<float>(int);
template Mat3<double> snuggleCandidate<double>(int);
template float rotationAngle(const Mat3<float>&);
template double rotationAngle(const Mat3<double>&);
template SnuggleResult<float> snuggle(const Mat3<float>&, const Vec3<float>&, const Mat3<float>&, SnuggleAngles);
template SnuggleResult<double> snuggle(const Mat3<double>&, const Vec3<double>&, const Mat3<double>&, SnuggleAngles);

}  // namespace skewlab
