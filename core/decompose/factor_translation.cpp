// factorTranslation: M = T X for an affine matrix (column vectors, translation in the last column).
#include "factor_translation.hpp"

#include "../transform.hpp"

namespace skewlab {

template <class Scalar> TranslationFactors<Scalar> factorTranslation(const Mat4<Scalar>& m) {
  const Vec3<Scalar> t = translationPart(m);
  return {t, translationMatrix(t), linearPart(m)};
}

template TranslationFactors<float> factorTranslation(const Mat4<float>&);
template TranslationFactors<double> factorTranslation(const Mat4<double>&);

}  // namespace skewlab
