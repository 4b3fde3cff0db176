#include "mesofrac/coupling/dof_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

DofLayout::DofLayout(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
                     const std::vector<RigidMaster>& masters, int ranks)
    : modelNodes_(model.nodeCount()), ranks_(std::max(1, ranks)), positions_(model.nodePositions()) {
  for (const auto& m : masters) positions_.push_back(m.position);
  const std::size_t n = positions_.size();
  // Spatial partition: nodes by x (ties by index); equations 6 per node in that order.
  std::vector<std::size_t> byX(n);
  std::iota(byX.begin(), byX.end(), std::size_t{0});
  std::stable_sort(byX.begin(), byX.end(), [&](std::size_t a, std::size_t b) { return positions_[a].x() < positions_[b].x(); });
  order_.resize(n);
  for (std::size_t k = 0; k < n; ++k) order_[byX[k]] = static_cast<long long>(k);

  identity_.assign(6 * n, 0);
  values_.assign(6 * n, 0.0);
  masterOf_.assign(n, -1);
  for (std::size_t m = 0; m < masters.size(); ++m) {
    const auto& master = masters[m];
    if (master.dof < 0 || master.dof > 5) throw std::invalid_argument("rigid master: DOF " + std::to_string(master.dof) + " is not in 0..5");
    if (master.slaves.empty()) throw std::invalid_argument("rigid master " + std::to_string(m) + " has no slave node");
    masterDof_.push_back(master.dof);
    for (int s : master.slaves) {
      if (s < 0 || static_cast<std::size_t>(s) >= modelNodes_) throw std::invalid_argument("rigid master: slave node out of range");
      if (masterOf_[static_cast<std::size_t>(s)] >= 0) throw std::invalid_argument("rigid master: node " + std::to_string(s) + " is slaved twice");
      masterOf_[static_cast<std::size_t>(s)] = static_cast<int>(m);
      identity_[static_cast<std::size_t>(row(s, master.dof))] = 1;
    }
    // The master moves only along its DOF.
    const int node = masterNode(m);
    for (int d = 0; d < 6; ++d)
      if (d != master.dof) identity_[static_cast<std::size_t>(row(node, d))] = 1;
  }
  // A node in no element (a generator hidden in the power diagram, a node whose contacts were all
  // removed) carries no stiffness: it is held in place.
  std::vector<char> used(modelNodes_, 0);
  for (std::size_t e = 0; e < model.elementCount(); ++e)
    for (int a : model.elementNodes(e)) used[static_cast<std::size_t>(a)] = 1;
  for (std::size_t node = 0; node < modelNodes_; ++node)
    if (!used[node])
      for (int d = 0; d < 6; ++d) identity_[static_cast<std::size_t>(row(static_cast<int>(node), d))] = 1;
  for (int node : model.nodesWithoutRotations())
    for (int d = 3; d < 6; ++d) identity_[static_cast<std::size_t>(row(node, d))] = 1;
  for (const auto& p : prescribed) {
    if (p.particle < 0 || static_cast<std::size_t>(p.particle) >= n || p.dof < 0 || p.dof > 5)
      throw std::invalid_argument("a prescribed DOF refers to no node or DOF");
    if (masterOf_[static_cast<std::size_t>(p.particle)] >= 0 && masterDof_[static_cast<std::size_t>(masterOf_[static_cast<std::size_t>(p.particle)])] == p.dof)
      throw std::invalid_argument("node " + std::to_string(p.particle) + ": a DOF follows a rigid master and cannot be prescribed");
    const auto eq = static_cast<std::size_t>(row(p.particle, p.dof));
    identity_[eq] = 1;
    values_[eq] = p.value;
  }
}

long long DofLayout::target(int node, int dof) const {
  const int m = masterOf_[static_cast<std::size_t>(node)];
  if (m >= 0 && masterDof_[static_cast<std::size_t>(m)] == dof) return row(masterNode(static_cast<std::size_t>(m)), dof);
  return row(node, dof);
}

int DofLayout::rankOfNode(int node) const {
  const long long k = order_[static_cast<std::size_t>(node)];
  // The slab r holds [n r / R, n (r+1) / R).
  int r = static_cast<int>((k * ranks_) / static_cast<long long>(positions_.size()));
  while (r > 0 && k < slabBegin(r)) --r;
  while (r + 1 < ranks_ && k >= slabBegin(r + 1)) ++r;
  return r;
}

bool DofLayout::assembles(const std::vector<int>& nodes, int rank) const {
  for (int a : nodes) {
    if (rankOfNode(a) == rank) return true;
    const int m = masterOf_[static_cast<std::size_t>(a)];
    if (m >= 0 && rankOfNode(masterNode(static_cast<std::size_t>(m))) == rank) return true;
  }
  return false;
}

Eigen::VectorXd DofLayout::toEquations(const Eigen::VectorXd& v) const {
  Eigen::VectorXd eq = Eigen::VectorXd::Zero(equationCount());
  for (std::size_t node = 0; node < positions_.size(); ++node)
    for (int d = 0; d < 6; ++d) eq[target(static_cast<int>(node), d)] += v[static_cast<Eigen::Index>(6 * node + static_cast<std::size_t>(d))];
  return eq;
}

Eigen::VectorXd DofLayout::toSystem(const Eigen::VectorXd& eq) const {
  Eigen::VectorXd v(equationCount());
  for (std::size_t node = 0; node < positions_.size(); ++node)
    for (int d = 0; d < 6; ++d) v[static_cast<Eigen::Index>(6 * node + static_cast<std::size_t>(d))] = eq[target(static_cast<int>(node), d)];
  return v;
}

Eigen::VectorXd DofLayout::pad(const Eigen::VectorXd& modelVector) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(equationCount());
  v.head(modelVector.size()) = modelVector;
  return v;
}

double DofLayout::freeNorm(const Eigen::VectorXd& forces) const {
  const Eigen::VectorXd eq = toEquations(forces);
  double sum = 0;
  for (Eigen::Index i = 0; i < eq.size(); ++i)
    if (!identity_[static_cast<std::size_t>(i)]) sum += eq[i] * eq[i];
  return std::sqrt(sum);
}

}  // namespace mesofrac::coupling
