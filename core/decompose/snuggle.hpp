#pragma once
// snuggle: picks, among the 24 rotational variants of an eigen-decomposition (U, k), the one whose
// U is closest to a reference rotation (Shoemake, Graphics Gems IV "Polar matrix decomposition").
// It does NOT compute eigenvectors (spectral.hpp) and does NOT look at S itself.
#include "../conventions.hpp"

#include <array>

namespace skewlab {

/// Number of proper signed permutation matrices in 3D: 6 axis orders x 4 sign patterns.
inline constexpr int kSnuggleCandidateCount = 24;

/// One snuggle candidate as data: column j of C_i is sign[j] * e_{axis[j]}, det C_i = +1.
/// U C_i has column j = sign[j] * U[axis[j]], and its eigenvalues are k'[j] = k[axis[j]].
struct SnuggleCandidateTerms {
  std::array<int, 3> axis;  // a permutation of {0, 1, 2}
  std::array<int, 3> sign;  // each +1 or -1; their product is the permutation's parity
};

namespace detail {
inline constexpr int kAxisOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
inline constexpr int kEvenSigns[4][3] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
// Parity of a permutation of {0, 1, 2}: +1 when it is a rotation of (0, 1, 2), else -1.
constexpr int parity(const int* p) { return (p[1] - p[0] + 3) % 3 == 1 ? 1 : -1; }
constexpr std::array<SnuggleCandidateTerms, 24> makeCandidates() {
  std::array<SnuggleCandidateTerms, 24> out{};
  for (int i = 0; i < 24; ++i) {
    const int* order = kAxisOrders[i / 4];
    for (int j = 0; j < 3; ++j) {
      out[i].axis[j] = order[j];
      out[i].sign[j] = kEvenSigns[i % 4][j] * parity(order);
    }
  }
  return out;
}
}  // namespace detail

/// The 24 candidates, the one home of their order and signs (snuggle, the SIMD kernels' tables,
/// the app's Snuggle panel and the tests all read this).
/// i / 4 selects the axis order, in the source text's order (x,y,z), (x,z,y), (y,x,z), (y,z,x),
/// (z,x,y), (z,y,x); i % 4 the sign pattern (+++, --+, -+-, +--) for even orders, and the negated
/// patterns (---, ++-, +-+, -++) for odd orders (x,z,y), (y,x,z), (z,y,x), so that det stays +1.
/// C_0 = I.
inline constexpr std::array<SnuggleCandidateTerms, kSnuggleCandidateCount> kSnuggleCandidates =
    detail::makeCandidates();

/// Candidate `index` as data. Precondition: 0 <= index < 24 (otherwise candidate 0, the identity).
constexpr const SnuggleCandidateTerms& snuggleCandidateTerms(int index) {
  return kSnuggleCandidates[index >= 0 && index < kSnuggleCandidateCount ? index : 0];
}

/// Candidate C_i as a matrix (from snuggleCandidateTerms). Out-of-range index gives the identity.
/// See also snuggle.
template <class Scalar> Mat3<Scalar> snuggleCandidate(int index);

/// The axis order of candidate `index` (snuggleCandidateTerms(index).axis). Out-of-range index
/// gives {0, 1, 2}.
std::array<int, 3> snuggleCandidatePermutation(int index);

/// Which candidate angles snuggle computes: only the chosen one (cheap: one atan2) or all 24
/// (the explorer's table; 24 atan2 and 24 matrix products).
enum class SnuggleAngles { chosen, all };

/// The chosen variant and its distance from the reference (and, when asked, every candidate's).
template <class Scalar> struct SnuggleResult {
  Mat3<Scalar> U;                                  // U C_index
  Vec3<Scalar> k;                                  // k permuted like U's columns
  int index;                                       // 0..23, the chosen candidate
  Scalar angleRad;                                 // angle(reference^T U C_index), in [0, pi]; always filled
  /// angle(reference^T U C_i), in [0, pi], filled only for SnuggleAngles::all; all NaN otherwise.
  std::array<Scalar, kSnuggleCandidateCount> candidateAnglesRad;
};

/// Chooses the eigen-decomposition variant whose U is closest to `reference`.
///   U_i = U C_i,  k_i = P_i^T k,  U_i diag(k_i) U_i^T = U diag(k) U^T for every i;
///   angle_i = rotation angle of D_i = reference^T U_i (the relative rotation taking reference to U_i,
///   expressed in reference's frame; same angle as U_i reference^T), computed as
///   atan2(|vee(D - D^T)| / 2, (trace D - 1) / 2), accurate near 0 and pi unlike acos.
///   The choice needs no angle: trace D_i = 1 + 2 cos(angle_i) decreases with the angle, and with
///   D = reference^T U it is the signed sum of three entries of D, sum_j sign_j D(row j, column
///   perm_i[j]). index = argmax trace D_i, ties within 8 eps in trace going to the lowest index (so
///   repeated eigenvalues and exact ties such as 45 degrees give the same, stable choice every call).
///   Only the winner's angle is computed, unless `angles` is SnuggleAngles::all.
/// reference = identity is Shoemake's snuggle; reference = the previous frame's U is the
/// frame-to-frame (temporal) variant.
/// Preconditions: U and reference are rotations (det +1). Degenerate input: NaN traces never win,
/// so NaN input gives index 0.
/// See also spectralDecompose, affineDecompose, snuggleCandidate.
template <class Scalar>
SnuggleResult<Scalar> snuggle(const Mat3<Scalar>& u, const Vec3<Scalar>& k,
                              const Mat3<Scalar>& reference = Mat3<Scalar>(Scalar(1)),
                              SnuggleAngles angles = SnuggleAngles::all);

/// Rotation angle in [0, pi] of a rotation matrix, atan2(|vee(D - D^T)| / 2, (trace D - 1) / 2).
/// Precondition: D orthogonal with det +1 (for others the value is only a similarity measure).
template <class Scalar> Scalar rotationAngle(const Mat3<Scalar>& d);

}  // namespace skewlab
