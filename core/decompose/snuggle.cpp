// The 24 proper signed permutations and the closest-to-reference choice among them.
#include "snuggle.hpp"

#include <cmath>
#include <limits>

namespace skewlab {

namespace {

constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
constexpr bool kEvenPermutation[6] = {true, false, false, true, true, false};
constexpr int kEvenSigns[4][3] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};

bool validIndex(int index) { return index >= 0 && index < kSnuggleCandidateCount; }

}  // namespace

std::array<int, 3> snuggleCandidatePermutation(int index) {
  if (!validIndex(index)) return {0, 1, 2};
  const int* p = kPermutations[index / 4];
  return {p[0], p[1], p[2]};
}

template <class Scalar> Mat3<Scalar> snuggleCandidate(int index) {
  Mat3<Scalar> c(Scalar(0));
  if (!validIndex(index)) return Mat3<Scalar>(Scalar(1));
  const int order = index / 4;
  const int flip = kEvenPermutation[order] ? 1 : -1;  // an odd order needs an odd number of sign flips
  for (int j = 0; j < 3; ++j) c[j][kPermutations[order][j]] = Scalar(kEvenSigns[index % 4][j] * flip);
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
SnuggleResult<Scalar> snuggle(const Mat3<Scalar>& u, const Vec3<Scalar>& k, const Mat3<Scalar>& reference) {
  // 16 eps rad: the angle of a product of two rotations is computed to a few eps; differences below
  // that are ties (e.g. both in-plane choices at exactly 45 degrees) and go to the lowest index.
  const Scalar tieTol = Scalar(16) * std::numeric_limits<Scalar>::epsilon();
  SnuggleResult<Scalar> out{};
  const Mat3<Scalar> referenceT = glm::transpose(reference);
  int best = 0;
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    out.candidateAnglesRad[i] = rotationAngle(referenceT * (u * snuggleCandidate<Scalar>(i)));
    if (out.candidateAnglesRad[i] < out.candidateAnglesRad[best] - tieTol ||
        (std::isnan(out.candidateAnglesRad[best]) && !std::isnan(out.candidateAnglesRad[i])))
      best = i;
  }
  out.index = best;
  out.U = u * snuggleCandidate<Scalar>(best);
  const std::array<int, 3> perm = snuggleCandidatePermutation(best);
  out.k = Vec3<Scalar>(k[perm[0]], k[perm[1]], k[perm[2]]);
  return out;
}

template Mat3<float> snuggleCandidate<float>(int);
template Mat3<double> snuggleCandidate<double>(int);
template float rotationAngle(const Mat3<float>&);
template double rotationAngle(const Mat3<double>&);
template SnuggleResult<float> snuggle(const Mat3<float>&, const Vec3<float>&, const Mat3<float>&);
template SnuggleResult<double> snuggle(const Mat3<double>&, const Vec3<double>&, const Mat3<double>&);

}  // namespace skewlab
