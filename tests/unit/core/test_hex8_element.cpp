#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <map>

#include "mesofrac/core/hex8_element.hpp"

using namespace mesofrac::core;

namespace {
// A 2 x 2 x 2 patch of distorted hexahedra on [0, 2]^3 with its centre node moved.
struct Patch {
  std::vector<Eigen::Vector3d> nodes;  // 27
  std::vector<std::array<int, 8>> elements;
};
Patch patch() {
  Patch p;
  auto id = [](int i, int j, int k) { return i + 3 * (j + 3 * k); };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) p.nodes.emplace_back(i, j, k);
  p.nodes[static_cast<std::size_t>(id(1, 1, 1))] += Eigen::Vector3d(0.17, -0.11, 0.08);
  p.nodes[static_cast<std::size_t>(id(1, 0, 1))] += Eigen::Vector3d(0.05, 0.0, -0.07);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        p.elements.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                              id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return p;
}
std::array<Eigen::Vector3d, 8> coordinates(const Patch& p, const std::array<int, 8>& e) {
  std::array<Eigen::Vector3d, 8> x;
  for (int a = 0; a < 8; ++a) x[static_cast<std::size_t>(a)] = p.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])];
  return x;
}
// The linear field u = G x on every node of the patch.
Vector24 linearField(const Patch& p, const std::array<int, 8>& e, const Eigen::Matrix3d& g) {
  Vector24 u;
  for (int a = 0; a < 8; ++a) u.segment<3>(3 * a) = g * p.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])];
  return u;
}
Eigen::Matrix3d someGradient() {
  Eigen::Matrix3d g;
  g << 1e-4, 3e-5, -2e-5, 1e-5, -6e-5, 4e-5, 2e-5, -1e-5, 8e-5;
  return g;
}
}  // namespace

TEST(Hex8Element, PatchTestReproducesALinearField) {
  const Patch p = patch();
  const auto d = Hex8Element::elasticity(36.5e9, 0.19);
  const Eigen::Matrix3d g = someGradient();
  // Assemble and apply the linear field u = G x to all nodes: the interior node feels no force and
  // every Gauss point sees the constant strain.
  Eigen::VectorXd force = Eigen::VectorXd::Zero(81);
  Eigen::Matrix<double, 6, 1> expected;
  const Eigen::Matrix3d eps = 0.5 * (g + g.transpose());
  expected << eps(0, 0), eps(1, 1), eps(2, 2), 2 * eps(1, 2), 2 * eps(0, 2), 2 * eps(0, 1);
  double volume = 0;
  for (const auto& e : p.elements) {
    const Hex8Element h(coordinates(p, e));
    volume += h.volume();
    const Vector24 u = linearField(p, e, g);
    for (int gp = 0; gp < 8; ++gp) EXPECT_LT((h.strain(gp, u) - expected).norm(), 1e-16);
    const Vector24 f = h.stiffness(d) * u;
    for (int a = 0; a < 8; ++a) force.segment<3>(3 * e[static_cast<std::size_t>(a)]) += f.segment<3>(3 * a);
  }
  EXPECT_NEAR(volume, 8.0, 1e-12);
  EXPECT_LT(force.segment<3>(3 * 13).norm(), 1e-9 * force.norm());  // centre node 13
}

TEST(Hex8Element, StiffnessHasSixRigidModes) {
  const Patch p = patch();
  const Hex8Element h(coordinates(p, p.elements[0]));
  const Matrix24 k = h.stiffness(Hex8Element::elasticity(36.5e9, 0.19));
  EXPECT_LT((k - k.transpose()).norm(), 1e-6 * k.norm());
  Eigen::SelfAdjointEigenSolver<Matrix24> eig(k);
  int zero = 0;
  for (int i = 0; i < 24; ++i) zero += std::fabs(eig.eigenvalues()[i]) < 1e-10 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(zero, 6);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().maxCoeff());
}

TEST(Hex8Element, RejectsInvertedElements) {
  std::array<Eigen::Vector3d, 8> x = coordinates(patch(), patch().elements[0]);
  std::swap(x[0], x[1]);
  EXPECT_THROW(Hex8Element{x}, std::invalid_argument);
  EXPECT_THROW(Hex8Element::elasticity(1e9, 0.5), std::invalid_argument);
}

// The rotation 1/2 curl u of the element: exact for a rigid rotation plus any linear field with a
// symmetric gradient (pure strain), at the corners and inside, on distorted elements.
TEST(Hex8Element, RotationIsTheSkewPartOfALinearDisplacementGradient) {
  const Patch p = patch();
  const Eigen::Vector3d omega(2e-4, -3e-4, 5e-4);
  Eigen::Matrix3d strain;
  strain << 1e-4, 2e-5, -3e-5, 2e-5, -5e-5, 4e-5, -3e-5, 4e-5, 7e-5;  // symmetric
  const Eigen::Vector3d shift(1e-3, -2e-3, 0.5e-3);
  for (const auto& e : p.elements) {
    const auto x = coordinates(p, e);
    const Hex8Element h(x);
    Vector24 u, pureStrain;
    for (int a = 0; a < 8; ++a) {
      const Eigen::Vector3d& xa = x[static_cast<std::size_t>(a)];
      u.segment<3>(3 * a) = shift + omega.cross(xa) + strain * xa;
      pureStrain.segment<3>(3 * a) = strain * xa;
    }
    for (int a = 0; a < 8; ++a) {
      EXPECT_LT((h.rotation(Hex8Element::nodeCoordinates(a)) * u - omega).norm(), 1e-12 * omega.norm());
      EXPECT_LT((h.rotation(Hex8Element::nodeCoordinates(a)) * pureStrain).norm(), 1e-12 * omega.norm());
    }
    EXPECT_LT((h.rotation(Eigen::Vector3d(0.3, -0.2, 0.7)) * u - omega).norm(), 1e-12 * omega.norm());
    // At a corner only that corner and its 3 edge neighbours enter (the slave relation of an
    // interface particle stays small).
    for (int a = 0; a < 8; ++a) {
      const Eigen::Matrix<double, 3, 24> r = h.rotation(Hex8Element::nodeCoordinates(a));
      int used = 0;
      for (int b = 0; b < 8; ++b) used += !r.middleCols<3>(3 * b).isZero(0.0);
      EXPECT_EQ(used, 4);
    }
  }
}

// With incompatible modes: the patch test on the distorted patch (a linear field loads no interior
// node), six rigid modes, and pure bending of an elongated rectangular element represented exactly
// (the energy of the exact field u_x = k x y, u_y = -k (x^2 + nu (y^2 - z^2)) / 2, u_z = -nu k y z at
// the nodes equals its exact energy E k^2 I_z L / 2), while the standard element locks.
TEST(Hex8Element, IncompatibleModesPassThePatchTestAndBendWithoutLocking) {
  const Patch p = patch();
  const auto d = Hex8Element::elasticity(36.5e9, 0.19);
  Eigen::VectorXd force = Eigen::VectorXd::Zero(81);
  for (const auto& e : p.elements) {
    const Hex8Element h(coordinates(p, e));
    const Vector24 f = h.incompatibleModeStiffness(d) * linearField(p, e, someGradient());
    for (int a = 0; a < 8; ++a) force.segment<3>(3 * e[static_cast<std::size_t>(a)]) += f.segment<3>(3 * a);
  }
  EXPECT_LT(force.segment<3>(3 * 13).norm(), 1e-9 * force.norm());

  const Matrix24 k0 = Hex8Element(coordinates(p, p.elements[0])).incompatibleModeStiffness(d);
  Eigen::SelfAdjointEigenSolver<Matrix24> eig(k0);
  int zero = 0;
  for (int i = 0; i < 24; ++i) zero += std::fabs(eig.eigenvalues()[i]) < 1e-10 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(zero, 6);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().maxCoeff());

  const double length = 0.02, height = 0.005, width = 0.005, curvature = 1e-2, e = 36.5e9, nu = 0.19;
  std::array<Eigen::Vector3d, 8> x;
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector3d c = Hex8Element::nodeCoordinates(a);
    x[static_cast<std::size_t>(a)] = Eigen::Vector3d(0.5 * length * c[0], 0.5 * height * c[1], 0.5 * width * c[2]);
  }
  const Hex8Element bar(x);
  Vector24 u;
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector3d& q = x[static_cast<std::size_t>(a)];
    u.segment<3>(3 * a) << curvature * q[0] * q[1], -0.5 * curvature * (q[0] * q[0] + nu * (q[1] * q[1] - q[2] * q[2])),
        -nu * curvature * q[1] * q[2];
  }
  const auto de = Hex8Element::elasticity(e, nu);
  const double exact = 0.5 * e * curvature * curvature * (width * std::pow(height, 3) / 12) * length;
  const double incompatible = 0.5 * u.dot(bar.incompatibleModeStiffness(de) * u), standard = 0.5 * u.dot(bar.stiffness(de) * u);
  EXPECT_NEAR(incompatible / exact, 1.0, 1e-9);
  EXPECT_GT(standard / exact, 2.0);  // aspect 4: the standard element is several times too stiff in bending
}
