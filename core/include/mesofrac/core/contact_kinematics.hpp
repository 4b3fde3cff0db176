#pragma once
// Kinematics of a rigid-body contact (doc/model.md 2): two particles i, j with 6 DOFs each,
// q = [u_i, theta_i, u_j, theta_j], meeting at a facet with centroid c, normal n = (x_j - x_i)/l and
// tangents m, l. Strain e = (1/l) R [u_j(c) - u_i(c)], R = [n; m; l], u_k(c) = u_k + theta_k x (c - x_k).
#include <Eigen/Core>
#include <array>

namespace mesofrac::core {

using Matrix3x12 = Eigen::Matrix<double, 3, 12>;
using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

class ContactKinematics {
 public:
  /// xi, xj: particle centres; c: facet centroid; area: facet area. Tangents are built from n by a
  /// fixed rule (m from the coordinate axis least aligned with n, l = n x m).
  ContactKinematics(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, const Eigen::Vector3d& c, double area);

  const Eigen::Matrix3d& rotation() const { return r_; }  // rows n, m, l
  double length() const { return length_; }
  double area() const { return area_; }
  /// B (3 x 12) with e = B q.
  const Matrix3x12& b() const { return b_; }
  Eigen::Vector3d strain(const Vector12& q) const { return b_ * q; }
  /// Internal forces A l B^T s for the contact stress s = (s_N, s_M, s_L).
  Vector12 internalForces(const Eigen::Vector3d& stress) const { return area_ * length_ * b_.transpose() * stress; }
  /// Stiffness A l B^T D B for a 3 x 3 material matrix D (e.g. (1 - damage) E_0 diag(1, alpha, alpha)).
  Matrix12 stiffness(const Eigen::Matrix3d& d) const { return area_ * length_ * b_.transpose() * d * b_; }

 private:
  Eigen::Matrix3d r_;
  Matrix3x12 b_;
  double length_, area_;
};

/// E_0 of a contact with the aggregate and the matrix in series along the strut (doc/model.md 2):
/// E_0 = l / ((r_i + r_j)/E_a + (l - r_i - r_j)/E_c).
double seriesModulus(double length, double radiusI, double radiusJ, double aggregateModulus, double matrixModulus);

}  // namespace mesofrac::core
