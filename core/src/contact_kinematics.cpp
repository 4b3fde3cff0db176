#include "mesofrac/core/contact_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace mesofrac::core {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}
}  // namespace

ContactKinematics::ContactKinematics(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, const Eigen::Vector3d& c,
                                     double area)
    : area_(area) {
  const Eigen::Vector3d d = xj - xi;
  length_ = d.norm();
  if (!(length_ > 0)) throw std::invalid_argument("contact: the two particles coincide");
  const Eigen::Vector3d n = d / length_;
  Eigen::Index axis;
  n.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d m = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  const Eigen::Vector3d l = n.cross(m);
  r_.row(0) = n.transpose();
  r_.row(1) = m.transpose();
  r_.row(2) = l.transpose();
  // u_k(c) = [I | -[c - x_k]_x] q_k; e = (1/l) R [-A_i, A_j] q.
  Eigen::Matrix<double, 3, 12> a;
  a.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  a.block<3, 3>(0, 3) = skew(c - xi);
  a.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  a.block<3, 3>(0, 9) = -skew(c - xj);
  b_ = r_ * a / length_;
}

double seriesModulus(double length, double radiusI, double radiusJ, double aggregateModulus, double matrixModulus) {
  const double aggregate = radiusI + radiusJ;
  if (!(aggregate < length))
    throw std::invalid_argument("contact: the grains overlap along the strut (r_i + r_j >= l)");
  return length / (aggregate / aggregateModulus + (length - aggregate) / matrixModulus);
}

}  // namespace mesofrac::core
