// The 6-D tangent-normal encoding: a rotation comes back from its encoding, and a perturbed
// encoding (as a network would output) still decodes to a proper rotation near the original.
#include "math/rotation.h"

#include <gtest/gtest.h>

namespace csi::math {
namespace {

TEST(TangentNormal, EncodesTheFirstAndThirdColumnsAndDecodesBack) {
  const Eigen::Matrix3d r = RotationFromRpy(0.3, -0.7, 2.1);
  float v[6];
  EncodeTangentNormal(r, v);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(v[i], static_cast<float>(r(i, 0)));
    EXPECT_FLOAT_EQ(v[3 + i], static_cast<float>(r(i, 2)));
  }
  EXPECT_TRUE(DecodeTangentNormal(v).isApprox(r, 1e-6));
}

TEST(TangentNormal, ANoisyEncodingDecodesToAProperRotation) {
  const Eigen::Matrix3d r = RotationFromRpy(-1.2, 0.4, -0.5);
  float v[6];
  EncodeTangentNormal(r, v);
  const float noise[6] = {0.05f, -0.02f, 0.03f, -0.04f, 0.01f, 0.06f};
  for (int i = 0; i < 6; ++i) v[i] = 1.7f * (v[i] + noise[i]);  // off the unit sphere, not orthogonal
  const Eigen::Matrix3d back = DecodeTangentNormal(v);
  EXPECT_NEAR((back.transpose() * back - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(back.determinant(), 1.0, 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(back.transpose() * r).angle(), 0.15);
  // x keeps the first column's direction exactly.
  EXPECT_NEAR(back.col(0).dot(Eigen::Vector3d(v[0], v[1], v[2]).normalized()), 1.0, 1e-9);
}

}  // namespace
}  // namespace csi::math
