#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "mesofrac/core/contact_kinematics.hpp"

using namespace mesofrac::core;

namespace {
ContactKinematics contact() {
  return ContactKinematics(Eigen::Vector3d(0.001, 0.002, -0.001), Eigen::Vector3d(0.006, 0.004, 0.002),
                           Eigen::Vector3d(0.0037, 0.0026, 0.0004), 2.3e-5);
}
// q of a rigid motion u(x) = u0 + w x x for the two particles.
Vector12 rigid(const Eigen::Vector3d& u0, const Eigen::Vector3d& w, const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  Vector12 q;
  q << u0 + w.cross(xi), w, u0 + w.cross(xj), w;
  return q;
}
}  // namespace

TEST(ContactKinematics, FrameIsOrthonormalWithNormalAlongTheContact) {
  const ContactKinematics k = contact();
  const Eigen::Matrix3d r = k.rotation();
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  const Eigen::Vector3d d = Eigen::Vector3d(0.005, 0.002, 0.003);
  EXPECT_LT((r.row(0).transpose() - d.normalized()).norm(), 1e-15);
  EXPECT_NEAR(k.length(), d.norm(), 1e-18);
}

TEST(ContactKinematics, RigidBodyMotionGivesNoStrainAndNoForce) {
  const ContactKinematics k = contact();
  const Eigen::Vector3d xi(0.001, 0.002, -0.001), xj(0.006, 0.004, 0.002);
  for (const auto& w : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-3, -2e-3, 5e-4)}) {
    const Vector12 q = rigid(Eigen::Vector3d(1e-4, -3e-4, 2e-4), w, xi, xj);
    EXPECT_LT(k.strain(q).norm(), 1e-15);
    const Eigen::Matrix3d d = Eigen::Vector3d(3e10, 9e9, 9e9).asDiagonal();
    EXPECT_LT((k.stiffness(d) * q).norm(), 1e-6);  // forces of a 30 GPa contact: O(1e6) N for unit strain
  }
}

TEST(ContactKinematics, AffineFieldGivesTheExactFacetStrain) {
  // u(x) = G x for particle centres; particles translate with the field and rotate with its
  // skew part. The contact strain is R G d / l for the symmetric part (the skew part is rigid).
  const Eigen::Vector3d xi(0.001, 0.002, -0.001), xj(0.006, 0.004, 0.002);
  Eigen::Matrix3d g;
  g << 1e-4, 2e-5, -3e-5, 2e-5, -5e-5, 1e-5, -3e-5, 1e-5, 7e-5;  // symmetric strain
  Vector12 q;
  q << g * xi, Eigen::Vector3d::Zero(), g * xj, Eigen::Vector3d::Zero();
  const ContactKinematics k = contact();
  const Eigen::Vector3d expected = k.rotation() * g * (xj - xi) / k.length();
  EXPECT_LT((k.strain(q) - expected).norm(), 1e-18);
  // The normal strain is the projection n^T G n.
  const Eigen::Vector3d n = (xj - xi).normalized();
  EXPECT_NEAR(k.strain(q)[0], n.dot(g * n), 1e-18);
}

TEST(ContactKinematics, ForcesAreInEquilibrium) {
  const ContactKinematics k = contact();
  const Vector12 f = k.internalForces(Eigen::Vector3d(1e6, -3e5, 2e5));
  // Sum of forces and sum of moments about the origin vanish.
  const Eigen::Vector3d xi(0.001, 0.002, -0.001), xj(0.006, 0.004, 0.002);
  EXPECT_LT((f.segment<3>(0) + f.segment<3>(6)).norm(), 1e-9);
  const Eigen::Vector3d moment =
      f.segment<3>(3) + f.segment<3>(9) + xi.cross(Eigen::Vector3d(f.segment<3>(0))) + xj.cross(Eigen::Vector3d(f.segment<3>(6)));
  EXPECT_LT(moment.norm(), 1e-12);
  // The stiffness is symmetric and positive semi-definite with rank 3.
  const Matrix12 kk = k.stiffness(Eigen::Vector3d(3e10, 9e9, 9e9).asDiagonal());
  EXPECT_LT((kk - kk.transpose()).norm(), 1e-6 * kk.norm());
  Eigen::SelfAdjointEigenSolver<Matrix12> eig(kk);
  int positive = 0;
  for (int i = 0; i < 12; ++i) positive += eig.eigenvalues()[i] > 1e-10 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(positive, 3);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().maxCoeff());
}

TEST(ContactKinematics, SeriesModulusOfAggregateAndMatrix) {
  EXPECT_NEAR(seriesModulus(0.01, 0.0, 0.0, 75e9, 25e9), 25e9, 1e-3);
  // Half aggregate, half matrix: harmonic mean.
  EXPECT_NEAR(seriesModulus(0.01, 0.003, 0.002, 75e9, 25e9), 0.01 / (0.005 / 75e9 + 0.005 / 25e9), 1e-3);
  EXPECT_THROW(seriesModulus(0.01, 0.006, 0.005, 75e9, 25e9), std::invalid_argument);
}
