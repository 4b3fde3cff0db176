#include "mesofrac/core/hex8_element.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace mesofrac::core {

namespace {
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
}

double Hex8Element::shapeFunction(int a, const Eigen::Vector3d& xi) {
  return 0.125 * (1 + kSign[a][0] * xi[0]) * (1 + kSign[a][1] * xi[1]) * (1 + kSign[a][2] * xi[2]);
}

Eigen::Vector3d Hex8Element::nodeCoordinates(int a) { return Eigen::Vector3d(kSign[a][0], kSign[a][1], kSign[a][2]); }

namespace {
// d N_a / d xi at xi (columns a = 0..7).
Eigen::Matrix<double, 3, 8> referenceGradients(const Eigen::Vector3d& xi) {
  Eigen::Matrix<double, 3, 8> dN;
  for (int a = 0; a < 8; ++a)
    for (int d = 0; d < 3; ++d) {
      double v = 0.125 * kSign[a][d];
      for (int e = 0; e < 3; ++e)
        if (e != d) v *= 1 + kSign[a][e] * xi[e];
      dN(d, a) = v;
    }
  return dN;
}

// J_de = d x_e / d xi_d.
Eigen::Matrix3d jacobian(const Eigen::Matrix<double, 3, 8>& dN, const std::array<Eigen::Vector3d, 8>& nodes) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 8; ++a) j += dN.col(a) * nodes[static_cast<std::size_t>(a)].transpose();
  return j;
}
}  // namespace

Eigen::Matrix<double, 3, 8> Hex8Element::shapeGradients(const Eigen::Vector3d& xi) const {
  const Eigen::Matrix<double, 3, 8> dN = referenceGradients(xi);
  const Eigen::Matrix3d j = jacobian(dN, nodes_);
  if (!(j.determinant() > 0)) throw std::invalid_argument("hex8: non-positive Jacobian (inverted or degenerate element)");
  return j.inverse() * dN;
}

Eigen::Matrix<double, 3, 24> Hex8Element::rotation(const Eigen::Vector3d& xi) const {
  const Eigen::Matrix<double, 3, 8> dx = shapeGradients(xi);
  Eigen::Matrix<double, 3, 24> r = Eigen::Matrix<double, 3, 24>::Zero();
  for (int a = 0; a < 8; ++a) {
    const int c = 3 * a;
    // theta_x = (du_z/dy - du_y/dz)/2, theta_y = (du_x/dz - du_z/dx)/2, theta_z = (du_y/dx - du_x/dy)/2
    r(0, c + 2) += 0.5 * dx(1, a);
    r(0, c + 1) -= 0.5 * dx(2, a);
    r(1, c) += 0.5 * dx(2, a);
    r(1, c + 2) -= 0.5 * dx(0, a);
    r(2, c + 1) += 0.5 * dx(0, a);
    r(2, c) -= 0.5 * dx(1, a);
  }
  return r;
}

Hex8Element::Hex8Element(const std::array<Eigen::Vector3d, 8>& nodes) : nodes_(nodes) {
  const double g = 1 / std::sqrt(3.0);
  for (int p = 0; p < 8; ++p) {
    const Eigen::Vector3d xi(kSign[p][0] * g, kSign[p][1] * g, kSign[p][2] * g);
    const Eigen::Matrix<double, 3, 8> dN = referenceGradients(xi);
    const Eigen::Matrix3d j = jacobian(dN, nodes);
    const double det = j.determinant();
    if (!(det > 0)) throw std::invalid_argument("hex8: non-positive Jacobian (inverted or degenerate element)");
    const Eigen::Matrix<double, 3, 8> dx = j.inverse() * dN;  // d N_a / d x
    Matrix6x24 b = Matrix6x24::Zero();
    for (int a = 0; a < 8; ++a) {
      const int c = 3 * a;
      b(0, c) = dx(0, a);
      b(1, c + 1) = dx(1, a);
      b(2, c + 2) = dx(2, a);
      b(3, c + 1) = dx(2, a);
      b(3, c + 2) = dx(1, a);
      b(4, c) = dx(2, a);
      b(4, c + 2) = dx(0, a);
      b(5, c) = dx(1, a);
      b(5, c + 1) = dx(0, a);
    }
    b_[static_cast<std::size_t>(p)] = b;
    weight_[static_cast<std::size_t>(p)] = det;  // Gauss weights are 1
    gaussPoints_[static_cast<std::size_t>(p)] = xi;
  }
}

Eigen::Matrix<double, 6, 6> Hex8Element::elasticity(double e, double nu) {
  if (!(e > 0) || !(nu > -1 && nu < 0.5)) throw std::invalid_argument("hex8: E must be > 0 and nu in (-1, 0.5)");
  const double lambda = e * nu / ((1 + nu) * (1 - 2 * nu)), mu = e / (2 * (1 + nu));
  Eigen::Matrix<double, 6, 6> d = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) d(i, j) = lambda;
    d(i, i) += 2 * mu;
    d(i + 3, i + 3) = mu;
  }
  return d;
}

Matrix24 Hex8Element::stiffness(const Eigen::Matrix<double, 6, 6>& d) const {
  Matrix24 k = Matrix24::Zero();
  for (int p = 0; p < 8; ++p) k += weight_[static_cast<std::size_t>(p)] * b_[static_cast<std::size_t>(p)].transpose() * d * b_[static_cast<std::size_t>(p)];
  return k;
}

Matrix24 Hex8Element::incompatibleModeStiffness(const Eigen::Matrix<double, 6, 6>& d) const {
  // Modes P_i = 1 - xi_i^2 for u_x, u_y, u_z (alpha: 3 i + component). Their x-derivatives use the
  // Jacobian at the centroid, scaled by det J0 / det J: then the integral of each mode's strain
  // over the element vanishes, and a constant strain state is not disturbed (the patch test).
  const Eigen::Matrix3d j0 = jacobian(referenceGradients(Eigen::Vector3d::Zero()), nodes_);
  const double det0 = j0.determinant();
  const Eigen::Matrix3d j0Inverse = j0.inverse();
  Eigen::Matrix<double, 24, 9> kua = Eigen::Matrix<double, 24, 9>::Zero();
  Eigen::Matrix<double, 9, 9> kaa = Eigen::Matrix<double, 9, 9>::Zero();
  for (std::size_t p = 0; p < 8; ++p) {
    const Eigen::Vector3d& xi = gaussPoints_[p];
    const double det = weight_[p];  // Gauss weights are 1
    Eigen::Matrix<double, 6, 9> ba = Eigen::Matrix<double, 6, 9>::Zero();
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d dxi = Eigen::Vector3d::Zero();
      dxi[i] = -2 * xi[i];
      const Eigen::Vector3d dx = (det0 / det) * (j0Inverse * dxi);  // d P_i / d x
      const int c = 3 * i;
      ba(0, c) = dx(0);
      ba(1, c + 1) = dx(1);
      ba(2, c + 2) = dx(2);
      ba(3, c + 1) = dx(2);
      ba(3, c + 2) = dx(1);
      ba(4, c) = dx(2);
      ba(4, c + 2) = dx(0);
      ba(5, c) = dx(1);
      ba(5, c + 1) = dx(0);
    }
    kua += det * b_[p].transpose() * d * ba;
    kaa += det * ba.transpose() * d * ba;
  }
  const Matrix24 k = stiffness(d) - kua * kaa.ldlt().solve(kua.transpose());
  return 0.5 * (k + k.transpose());  // symmetric to round-off
}

Eigen::Matrix<double, 6, 1> Hex8Element::strain(int p, const Vector24& u) const { return b_.at(static_cast<std::size_t>(p)) * u; }

double Hex8Element::volume() const {
  double v = 0;
  for (double w : weight_) v += w;
  return v;
}

std::array<double, 8> Hex8Element::nodalVolumes() const {
  std::array<double, 8> v{};
  for (std::size_t p = 0; p < 8; ++p)
    for (int a = 0; a < 8; ++a) v[static_cast<std::size_t>(a)] += weight_[p] * shapeFunction(a, gaussPoints_[p]);
  return v;
}

}  // namespace mesofrac::core
