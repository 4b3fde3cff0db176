#pragma once
// Where every DOF of a model lives in the global system: 6 equations per node (translations, then
// rotations), nodes ordered along x and cut into equal slabs, one per MPI rank (the spatial
// partition). Two kinds of constraint are folded in:
//  - prescribed DOFs (supports, imposed values): identity rows;
//  - rigid masters (a loading plate): the DOF `dof` of every slave node equals the DOF of one
//    extra master node, which carries the sum of the slaves' stiffness and load; a slave's own
//    row becomes an identity row. Masters are extra nodes after the model's, so every node keeps
//    its block of 6 (MueLu aggregates blocks of 6).
// "System vectors" are indexed 6 * node + dof over the model's nodes followed by the masters.
// Plain data; no Trilinos type.
#include <Eigen/Core>
#include <vector>

#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

struct PrescribedDof {
  int particle = 0;
  int dof = 0;  // 0..2 translation x, y, z; 3..5 rotation about x, y, z
  double value = 0;
};

/// A rigid body that moves only along `dof`: the slaves' DOF follows the master's.
struct RigidMaster {
  std::vector<int> slaves;
  int dof = 1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // where the master node sits (partition, rigid modes)
};

class DofLayout {
 public:
  /// Throws std::invalid_argument for DOFs or nodes out of range, a node slaved twice, or a
  /// prescribed DOF on a slave.
  DofLayout(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
            const std::vector<RigidMaster>& masters, int ranks);

  std::size_t nodeCount() const { return positions_.size(); }  // model nodes + masters
  std::size_t modelNodeCount() const { return modelNodes_; }
  int masterNode(std::size_t master) const { return static_cast<int>(modelNodes_ + master); }
  const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
  long long equationCount() const { return 6 * static_cast<long long>(positions_.size()); }

  /// The equation a DOF contributes to (the master's for a slave DOF).
  long long target(int node, int dof) const;
  /// The equation of a node's own row (identity for slaves and prescribed DOFs).
  long long row(int node, int dof) const { return 6 * order_[static_cast<std::size_t>(node)] + dof; }
  bool isIdentityRow(long long equation) const { return identity_[static_cast<std::size_t>(equation)] != 0; }
  /// Prescribed value of an identity row (0 for slaves and rotation-free nodes).
  double prescribedValue(long long equation) const { return values_[static_cast<std::size_t>(equation)]; }

  int rankOfNode(int node) const;
  long long firstRow(int rank) const { return 6 * slabBegin(rank); }
  long long endRow(int rank) const { return 6 * slabBegin(rank + 1); }
  int ranks() const { return ranks_; }
  /// Whether `rank` assembles element e (it touches a row the rank owns) and whether it is the one
  /// rank that counts it in sums (the owner of its first node).
  bool assembles(const std::vector<int>& elementNodes, int rank) const;
  bool counts(const std::vector<int>& elementNodes, int rank) const { return rankOfNode(elementNodes.front()) == rank; }

  /// Model nodal forces (6 per model node) into equation order, slave entries added to the master.
  Eigen::VectorXd toEquations(const Eigen::VectorXd& systemVector) const;
  /// Equation values back to a system vector; slaves take their master's value.
  Eigen::VectorXd toSystem(const Eigen::VectorXd& equations) const;
  /// A model vector (6 per model node) padded with zeros for the masters.
  Eigen::VectorXd pad(const Eigen::VectorXd& modelVector) const;
  /// Euclidean norm of a force system vector over the free (non-identity) equations.
  double freeNorm(const Eigen::VectorXd& systemForces) const;

 private:
  long long slabBegin(int rank) const {
    return static_cast<long long>(positions_.size()) * rank / ranks_;
  }

  std::size_t modelNodes_ = 0;
  int ranks_ = 1;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<long long> order_;       // node -> position in the x order
  std::vector<int> masterOf_;           // node -> master index or -1
  std::vector<int> masterDof_;          // master index -> dof
  std::vector<char> identity_;          // per equation
  std::vector<double> values_;          // per equation
};

}  // namespace mesofrac::coupling
