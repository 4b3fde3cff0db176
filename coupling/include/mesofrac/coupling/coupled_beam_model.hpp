#pragma once
// A three-point-bend beam as one linear model: the discrete band (particles, contacts) and the
// elastic hex8 region outside it, joined through the auxiliary particles (model.md 5, option a):
// each interface FE node is the band's interface particle at that place, so its translations are
// shared and its rotations remain the particle's own DOFs. Nodes 0..G-1 are the band's generators;
// the FE nodes off the interface follow (their rotations carry no stiffness and are fixed).
#include <vector>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/coupling/discrete_model.hpp"

namespace mesofrac::coupling {

class CoupledBeamModel : public StiffnessModel {
 public:
  CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh, const ElasticConstants& discrete,
                   double feYoungModulus, double fePoissonRatio);

  std::size_t nodeCount() const override { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return positions_; }
  std::size_t elementCount() const override { return discrete_.elementCount() + hexes_.size(); }
  std::vector<int> elementNodes(std::size_t e) const override;
  Eigen::MatrixXd elementStiffness(std::size_t e) const override;
  double rotationScale() const override { return discrete_.rotationScale(); }
  std::vector<int> nodesWithoutRotations() const override;
  /// Particle cell volumes plus the hex8 elements' consistent nodal shares.
  std::vector<double> nodeVolumes() const override { return volumes_; }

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
};

}  // namespace mesofrac::coupling
