#pragma once
// A three-point-bend beam as one linear model: the discrete band (particles, contacts) and the
// elastic hex8 region outside it, joined through the auxiliary particles on the interface planes
// (doc/model.md 5). They lie on a grid s times finer than the FE nodes there: a particle at an FE node
// is that node (shared translations); one between FE nodes is a hanging node, u = sum N_a(xi) u_a
// over the hex8 face, with no DOFs of its own. Why the finer grid: with particles at the FE nodes
// only, grain cells reached about a third of the plane between them, uncoupled to the FE, and the
// unnotched Hoover Ce cracked along that weak plane. The rotations are, by default, slaved to the
// FE field, 1/2 curl u_h at the particle (of each adjacent hex8, averaged; doc/model.md 5, option b);
// as free DOFs (option a, s = 1 only) they are held only by the particle's facets on the band side,
// and in coarse models those facets took 2.5x the beam-theory stress. Nodes 0..G-1 are the band's
// generators; the FE nodes off the interface follow (their rotations carry no stiffness and are
// fixed). A contact with a tied particle acts on the FE nodes the particle follows: its element
// nodes are more than two.
#include <Eigen/Core>
#include <array>
#include <map>
#include <vector>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/coupling/discrete_model.hpp"

namespace mesofrac::core {
class Hex8Element;
}

namespace mesofrac::coupling {

/// How the rotations of the interface particles are found (doc/model.md 5).
enum class InterfaceRotations {
  Slaved,  // 1/2 curl u_h of the adjacent hex8, averaged (option b)
  Free     // independent DOFs held by the particle's own facets (option a, OAS / Chrono)
};

class CoupledBeamModel : public StiffnessModel {
 public:
  CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh, const ElasticConstants& discrete,
                   double feYoungModulus, double fePoissonRatio, InterfaceRotations rotations = InterfaceRotations::Slaved,
                   bool incompatibleModes = false);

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
  /// Whether contact k joins a grain to one of the band's interface particles (the FE side).
  bool touchesInterface(std::size_t k) const { return touchesInterface_[k] != 0; }

  /// q (6 per model node) with the translations and slaved rotations of the tied interface
  /// particles filled in (in q the rotations and a hanging particle's translations are fixed DOFs,
  /// 0): for output.
  Eigen::VectorXd withInterfaceKinematics(const Eigen::VectorXd& q) const;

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

  // An interface particle tied to the FE field: u = sum_m w_m u_m (at an FE node: w = 1 on that
  // node, the particle itself) and theta = sum_m t_m u_m (3 x 3 blocks side by side).
  struct InterfaceTie {
    int particle = -1;
    std::vector<int> nodes;
    std::vector<double> weights;
    Eigen::MatrixXd t;  // 3 x (3 nodes)
  };
  // A contact with a tied end: its element nodes and B over their 6 DOFs each.
  struct TiedContact {
    std::vector<int> nodes;
    Eigen::MatrixXd b;  // 3 x (6 nodes)
  };
  struct InterfaceGrid;  // the band's interface particles on their grid (coupled_beam_model.cpp)
  struct TieSums;        // one interface particle's sums over the hex8 faces that hold it
  void mapMeshNodes(const core::BeamHexMesh& mesh, const InterfaceGrid& grid);
  void addHexElements(const core::BeamHexMesh& mesh, double feE, double feNu, bool incompatibleModes, const InterfaceGrid* slaved,
                      std::map<int, TieSums>& tieSums);
  void addTieSums(const core::Hex8Element& hex, const std::array<Eigen::Vector3d, 8>& x, const std::array<int, 8>& nodes,
                  const InterfaceGrid& grid, std::map<int, TieSums>& tieSums) const;
  void buildTies(const std::map<int, TieSums>& tieSums);
  void tieInterfaceContacts();

  std::vector<InterfaceTie> ties_;  // empty with free interface rotations
  std::vector<TiedContact> tiedContacts_;
  std::vector<char> touchesInterface_;  // per contact
  std::vector<int> tiedContactOf_;  // per contact: index into tiedContacts_, or -1
};

}  // namespace mesofrac::coupling
