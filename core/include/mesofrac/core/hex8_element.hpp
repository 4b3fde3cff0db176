#pragma once
// The 8-node isoparametric (trilinear) hexahedron, linear elastic and isotropic, integrated with
// 2 x 2 x 2 Gauss points, standard or with incompatible modes (Wilson's bubbles 1 - xi_i^2 for each
// displacement component, condensed in the element, with Taylor's centroid Jacobian so that the
// patch test holds): the standard element locks in bending, elongated ones badly (measured: a
// graded far field 4 % too stiff); with the incompatible modes a rectangular element represents
// pure bending exactly. Node order: the standard one, (-1,-1,-1), (1,-1,-1), (1,1,-1), (-1,1,-1),
// then the same at +1 in the third coordinate. DOFs: u_x, u_y, u_z per node (24).
#include <Eigen/Core>
#include <array>

namespace mesofrac::core {

using Matrix24 = Eigen::Matrix<double, 24, 24>;
using Vector24 = Eigen::Matrix<double, 24, 1>;
using Matrix6x24 = Eigen::Matrix<double, 6, 24>;

class Hex8Element {
 public:
  /// Throws std::invalid_argument when the Jacobian is not positive at a Gauss point.
  explicit Hex8Element(const std::array<Eigen::Vector3d, 8>& nodes);

  /// Isotropic elasticity matrix (Voigt order xx, yy, zz, yz, xz, xy; engineering shear strains).
  static Eigen::Matrix<double, 6, 6> elasticity(double youngModulus, double poissonRatio);

  Matrix24 stiffness(const Eigen::Matrix<double, 6, 6>& elasticity) const;
  /// The stiffness with the 9 incompatible modes condensed out (what the coupled beam uses).
  Matrix24 incompatibleModeStiffness(const Eigen::Matrix<double, 6, 6>& elasticity) const;
  /// Strain at Gauss point g (0..7) for nodal displacements u.
  Eigen::Matrix<double, 6, 1> strain(int gaussPoint, const Vector24& u) const;
  double volume() const;
  /// Integral of each shape function over the element (consistent nodal share of a uniform body force).
  std::array<double, 8> nodalVolumes() const;

  static double shapeFunction(int node, const Eigen::Vector3d& xi);
  /// Local coordinates of node a (its corner of the reference cube).
  static Eigen::Vector3d nodeCoordinates(int node);

  /// The infinitesimal rotation 1/2 curl u at local coordinates xi as a linear map of the nodal
  /// displacements u (exact for a rigid rotation; zero for a symmetric displacement gradient). At a
  /// corner only the columns of that corner and its 3 edge neighbours are non-zero (exactly 0 else).
  Eigen::Matrix<double, 3, 24> rotation(const Eigen::Vector3d& xi) const;

 private:
  /// d N_a / d x at local coordinates xi (columns a = 0..7).
  Eigen::Matrix<double, 3, 8> shapeGradients(const Eigen::Vector3d& xi) const;

  std::array<Eigen::Vector3d, 8> nodes_;
  std::array<Matrix6x24, 8> b_;
  std::array<double, 8> weight_;  // Gauss weight x det J
  std::array<Eigen::Vector3d, 8> gaussPoints_;
};

}  // namespace mesofrac::core
