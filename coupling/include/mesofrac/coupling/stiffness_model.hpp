#pragma once
// What the linear solver needs from a mechanical model: nodes with 6 DOFs each (translations,
// rotations), their positions (for the spatial partition and the rigid-body modes), and elements
// with their node lists and dense stiffness over those nodes' DOFs. Plain Eigen; no Trilinos.
#include <Eigen/Core>
#include <vector>

namespace mesofrac::coupling {

class StiffnessModel {
 public:
  virtual ~StiffnessModel() = default;
  virtual std::size_t nodeCount() const = 0;
  virtual const std::vector<Eigen::Vector3d>& nodePositions() const = 0;
  virtual std::size_t elementCount() const = 0;
  virtual std::vector<int> elementNodes(std::size_t element) const = 0;
  /// (6 n) x (6 n) for the n nodes of the element, unscaled DOFs.
  virtual Eigen::MatrixXd elementStiffness(std::size_t element) const = 0;
  /// Whether the element's stiffness never changes over the model's life (an elastic finite
  /// element): the linear system sums such elements once and reuses their sum at every assembly.
  virtual bool elementIsConstant(std::size_t element) const { return false; }
  /// An element whose stiffness changes with its state (a contact that damages) is at rest while
  /// its stiffness is its rest stiffness (an undamaged contact's elastic one). The linear system
  /// keeps the sum of the elements at rest in the committed state, renewed only when that set
  /// changes, and adds at each assembly only the elements that are not or no longer at rest.
  virtual bool elementCommittedAtRest(std::size_t element) const { return elementIsConstant(element); }
  virtual bool elementTrialAtRest(std::size_t element) const { return elementIsConstant(element); }
  /// The element's stiffness at rest; elementStiffness() while the element is at rest, bit for bit.
  virtual Eigen::MatrixXd elementRestStiffness(std::size_t element) const { return elementStiffness(element); }
  /// A length that makes rotations commensurate with translations.
  virtual double rotationScale() const = 0;
  /// Nodes whose rotations carry no stiffness (finite-element nodes): the solver fixes them at 0.
  virtual std::vector<int> nodesWithoutRotations() const { return {}; }

  /// Volume of material each node carries (for body forces such as self-weight); sums to the
  /// model's volume.
  virtual std::vector<double> nodeVolumes() const = 0;

  /// Internal forces K q (6 per node).
  Eigen::VectorXd internalForces(const Eigen::VectorXd& q) const;

  /// The element's DOFs (6 per node, in elementNodes order) taken from a vector of 6 per node.
  Eigen::VectorXd elementDofs(const Eigen::VectorXd& q, const std::vector<int>& nodes) const;
  /// Adds the element's forces fe (6 per node, in elementNodes order) into f (6 per node).
  static void addElementForces(Eigen::VectorXd& f, const std::vector<int>& nodes, const Eigen::VectorXd& fe);
};

}  // namespace mesofrac::coupling
