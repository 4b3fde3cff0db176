#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

Eigen::VectorXd StiffnessModel::internalForces(const Eigen::VectorXd& q) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nodeCount()));
  for (std::size_t e = 0; e < elementCount(); ++e) {
    const std::vector<int> nodes = elementNodes(e);
    Eigen::VectorXd qe(static_cast<Eigen::Index>(6 * nodes.size()));
    for (std::size_t a = 0; a < nodes.size(); ++a) qe.segment<6>(static_cast<Eigen::Index>(6 * a)) = q.segment<6>(6 * nodes[a]);
    const Eigen::VectorXd fe = elementStiffness(e) * qe;
    for (std::size_t a = 0; a < nodes.size(); ++a) f.segment<6>(6 * nodes[a]) += fe.segment<6>(static_cast<Eigen::Index>(6 * a));
  }
  return f;
}

}  // namespace mesofrac::coupling
