// Givens QR of a 3x3 matrix (Golub & Van Loan, 4th ed., Algorithm 5.2.4 for a 3x3).
#include "detail/qr.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>

namespace skewlab {

namespace {

// Phase: one Givens rotation of rows i and j (i < j) of both a and w = Q^T so far, chosen to zero
// a's entry (row j, column col) and leave r = hypot(a_i, a_j) >= 0 in (row i, column col)
// (Golub & Van Loan, Algorithm 5.1.3, with the sign fixed so that r >= 0). The zeroed entry is set
// to exactly 0: it is the rotation's purpose, and what rounding leaves there is not part of A.
template <class Scalar> void givensZero(Mat3<Scalar>& a, Mat3<Scalar>& w, int i, int j, int col) {
  const Scalar x = a[col][i], y = a[col][j];
  const Scalar r = std::hypot(x, y);  // no overflow or underflow for any finite x, y
  if (!(r > Scalar(0))) return;       // both 0 already (or NaN: left for the caller's checks)
  Scalar c = x / r, s = y / r;
  // Renormalised in the subnormal range: for subnormal x, y (entries ~1e-318 beside ~1 in a graded
  // S) r has only their few significant bits, so c^2 + s^2 may be off 1 by ~1e-3 and the "rotation"
  // would scale the large entries in rows i and j. The angle may be rough then, which is harmless:
  // the entry set to 0 below is itself ~1e-318. Above r = min / eps the larger of x, y is normal and
  // a subnormal partner moves c or s by <= denorm_min / r, far below eps, so the extra hypot is skipped.
  if (r < std::numeric_limits<Scalar>::min() / std::numeric_limits<Scalar>::epsilon()) {
    const Scalar n = std::hypot(c, s);
    c /= n;
    s /= n;
  }
  for (Mat3<Scalar>* m : {&a, &w})
    for (int k = 0; k < 3; ++k) {
      const Scalar mi = (*m)[k][i], mj = (*m)[k][j];
      (*m)[k][i] = c * mi + s * mj;
      (*m)[k][j] = -s * mi + c * mj;
    }
  a[col][i] = r;
  a[col][j] = Scalar(0);
}

}  // namespace

template <class Scalar> QrResult<Scalar> qrDecompose(const Mat3<Scalar>& a) {
  Mat3<Scalar> r = a;
  Mat3<Scalar> qt(Scalar(1));  // accumulates the rotations: qt A = R, so Q = qt^T
  // Phase 1: column 0 below the diagonal, rows (0, 2) then (0, 1): r00 = |a0| >= 0.
  givensZero(r, qt, 0, 2, 0);
  givensZero(r, qt, 0, 1, 0);
  // Phase 2: column 1 below the diagonal, rows (1, 2): r11 >= 0; r22 is whatever is left.
  givensZero(r, qt, 1, 2, 1);
  return {glm::transpose(qt), r};
}

template QrResult<float> qrDecompose(const Mat3<float>&);
template QrResult<double> qrDecompose(const Mat3<double>&);

}  // namespace skewlab
