#include "mesofrac/coupling/discrete_model.hpp"

namespace mesofrac::coupling {

DiscreteModel::DiscreteModel(const core::MesoStructure& meso, const ElasticConstants& constants)
    : cellVolumes_(meso.cellVolumes), constants_(constants) {
  for (const auto& p : meso.generators.positions) positions_.emplace_back(p[0], p[1], p[2]);
  double lengthSum = 0;
  for (const auto& f : meso.facets) {
    const auto i = static_cast<std::size_t>(f.first), j = static_cast<std::size_t>(f.second);
    core::ContactKinematics k(positions_[i], positions_[j], Eigen::Vector3d(f.centroid[0], f.centroid[1], f.centroid[2]),
                              f.area);
    const double e0 = core::seriesModulus(k.length(), meso.generators.radii[i], meso.generators.radii[j],
                                          constants.aggregateModulus, constants.matrixModulus);
    lengthSum += k.length();
    contacts_.push_back({f.first, f.second, k, e0});
  }
  if (!contacts_.empty()) rotationScale_ = lengthSum / static_cast<double>(contacts_.size());
}

core::Matrix12 DiscreteModel::contactStiffness(std::size_t k) const {
  const Contact& c = contacts_[k];
  const Eigen::Matrix3d d = Eigen::Vector3d(c.e0, constants_.alpha * c.e0, constants_.alpha * c.e0).asDiagonal();
  return c.kinematics.stiffness(d);
}

}  // namespace mesofrac::coupling
