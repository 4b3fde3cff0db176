#pragma once
// A three-point-bend beam as one linear model: the discrete band (particles, contacts) and the
// elastic hex8 region outside it, joined through the auxiliary particles (model.md 5): each
// interface FE node is the band's interface particle at that place, so its translations are
// shared. Its rotation is, by default, slaved to the FE field, 1/2 curl u_h at that node (the trilinear
// gradient of each adjacent hex8 at that corner, averaged; model.md 5, option b); as a free DOF (option a) it is held only by the
// particle's facets on the band side, and in coarse models the facets of those half cells, long
// struts to the bottom surface nodes, took 2.5x the beam-theory stress. Nodes 0..G-1 are the band's
// generators; the FE nodes off the interface follow (their rotations carry no stiffness and are
// fixed). A contact with an interface particle then acts on that particle's translations and on
// the FE nodes its rotation is slaved to: its element nodes are more than two.
#include <Eigen/Core>
#include <vector>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/coupling/discrete_model.hpp"

namespace mesofrac::coupling {

/// How the rotations of the interface particles are found (model.md 5, item 4).
enum class InterfaceRotations {
  Slaved,  // 1/2 curl u_h of the adjacent hex8, averaged (option b)
  Free     // independent DOFs held by the particle's own facets (option a, OAS / Chrono)
};

class CoupledBeamModel : public StiffnessModel {
 public:
  CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh, const ElasticConstants& discrete,
                   double feYoungModulus, double fePoissonRatio, InterfaceRotations rotations = InterfaceRotations::Slaved);

  std::size_t nodeCount() const override { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return positions_; }
  std::size_t elementCount() const override { return discrete_.elementCount() + hexes_.size(); }
  std::vector<int> elementNodes(std::size_t e) const override;
  Eigen::MatrixXd elementStiffness(std::size_t e) const override;
  double rotationScale() const override { return discrete_.rotationScale(); }
  std::vector<int> nodesWithoutRotations() const override;
  /// Particle cell volumes plus the hex8 elements' consistent nodal shares.
  std::vector<double> nodeVolumes() const override { return volumes_; }

  /// Contact k (an element index below contactCount()): strain from the DOFs of its element nodes
  /// (elementNodes(k) order), stiffness A l B^T D B for a 3 x 3 material matrix D, and the internal
  /// forces A l B^T s of the contact stress s.
  std::size_t contactCount() const { return discrete_.elementCount(); }
  Eigen::Vector3d contactStrain(std::size_t k, const Eigen::VectorXd& elementDofs) const;
  /// The same from the displacements q of the whole model (6 per node), gathered without copies.
  Eigen::Vector3d contactStrainAt(std::size_t k, const Eigen::VectorXd& q) const;
  Eigen::MatrixXd contactStiffness(std::size_t k, const Eigen::Matrix3d& d) const;
  Eigen::VectorXd contactForces(std::size_t k, const Eigen::Vector3d& stress) const;

  /// q (6 per model node) with the slaved rotations of the interface particles filled in (in q
  /// they are fixed DOFs, 0): for output.
  Eigen::VectorXd withInterfaceRotations(const Eigen::VectorXd& q) const;

  /// The model node of FE mesh node `meshNode`.
  int modelNodeOfMeshNode(int meshNode) const { return meshToModel_[static_cast<std::size_t>(meshNode)]; }
  const DiscreteModel& discrete() const { return discrete_; }

 private:
  DiscreteModel discrete_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<int> meshToModel_;
  std::vector<std::array<int, 8>> hexes_;  // model node indices
  std::vector<Eigen::Matrix<double, 24, 24>> hexStiffness_;
  std::size_t generatorCount_ = 0;
  std::vector<double> volumes_;

  // theta = sum_m t_m u_m over FE nodes m (3 x 3 blocks side by side), per interface particle.
  struct SlavedRotation {
    int particle = -1;
    std::vector<int> nodes;
    Eigen::MatrixXd t;  // 3 x (3 nodes)
  };
  // A contact with a slaved end: its element nodes and B over their 6 DOFs each.
  struct SlavedContact {
    std::vector<int> nodes;
    Eigen::MatrixXd b;  // 3 x (6 nodes)
  };
  void slaveInterfaceRotations();

  std::vector<SlavedRotation> slavedRotations_;  // empty with free interface rotations
  std::vector<SlavedContact> slavedContacts_;
  std::vector<int> slavedContactOf_;  // per contact: index into slavedContacts_, or -1
};

}  // namespace mesofrac::coupling
