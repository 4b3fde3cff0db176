#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

Eigen::VectorXd StiffnessModel::internalForces(const Eigen::VectorXd& q) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nodeCount()));
  for (std::size_t e = 0; e < elementCount(); ++e) {
    const std::vector<int> nodes = elementNodes(e);
    addElementForces(f, nodes, elementStiffness(e) * elementDofs(q, nodes));
  }
  return f;
}

Eigen::VectorXd StiffnessModel::elementDofs(const Eigen::VectorXd& q, const std::vector<int>& nodes) const {
  Eigen::VectorXd qe(static_cast<Eigen::Index>(6 * nodes.size()));
  for (std::size_t a = 0; a < nodes.size(); ++a) qe.segment<6>(static_cast<Eigen::Index>(6 * a)) = q.segment<6>(6 * nodes[a]);
  return qe;
}

void StiffnessModel::addElementForces(Eigen::VectorXd& f, const std::vector<int>& nodes, const Eigen::VectorXd& fe) {
  for (std::size_t a = 0; a < nodes.size(); ++a) f.segment<6>(6 * nodes[a]) += fe.segment<6>(static_cast<Eigen::Index>(6 * a));
}

}  // namespace mesofrac::coupling
