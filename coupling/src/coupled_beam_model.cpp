#include "mesofrac/coupling/coupled_beam_model.hpp"

#include <stdexcept>

#include "mesofrac/core/hex8_element.hpp"

namespace mesofrac::coupling {

CoupledBeamModel::CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh,
                                   const ElasticConstants& discrete, double feE, double feNu)
    : discrete_(band, discrete), positions_(discrete_.positions()), generatorCount_(band.generators.size()) {
  // The interface particles in placement order: side x = -w/2 first, grid order j + (ny+1) k.
  std::vector<int> interfaceParticles;
  for (std::size_t i = 0; i < band.generators.size(); ++i)
    if (band.generators.kinds[i] == core::GeneratorKind::InterfaceNode) interfaceParticles.push_back(static_cast<int>(i));
  if (interfaceParticles.size() != mesh.interfaceNodes[0].size() + mesh.interfaceNodes[1].size())
    throw std::invalid_argument("coupled beam: the FE interface grid does not match the band's interface nodes");
  meshToModel_.assign(mesh.nodes.size(), -1);
  std::size_t k = 0;
  for (int side = 0; side < 2; ++side)
    for (int node : mesh.interfaceNodes[static_cast<std::size_t>(side)]) meshToModel_[static_cast<std::size_t>(node)] = interfaceParticles[k++];
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    if (meshToModel_[n] < 0) {
      meshToModel_[n] = static_cast<int>(positions_.size());
      positions_.emplace_back(mesh.nodes[n][0], mesh.nodes[n][1], mesh.nodes[n][2]);
    }
  volumes_ = discrete_.nodeVolumes();
  volumes_.resize(positions_.size(), 0.0);
  const auto d = core::Hex8Element::elasticity(feE, feNu);
  for (const auto& e : mesh.elements) {
    std::array<Eigen::Vector3d, 8> x;
    std::array<int, 8> nodes{};
    for (int a = 0; a < 8; ++a) {
      const auto& p = mesh.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])];
      x[static_cast<std::size_t>(a)] = Eigen::Vector3d(p[0], p[1], p[2]);
      nodes[static_cast<std::size_t>(a)] = meshToModel_[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])];
    }
    hexes_.push_back(nodes);
    const core::Hex8Element hex(x);
    hexStiffness_.push_back(hex.stiffness(d));
    const auto shares = hex.nodalVolumes();
    for (int a = 0; a < 8; ++a) volumes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])] += shares[static_cast<std::size_t>(a)];
  }
}

std::vector<int> CoupledBeamModel::elementNodes(std::size_t e) const {
  if (e < discrete_.elementCount()) return discrete_.elementNodes(e);
  const auto& h = hexes_[e - discrete_.elementCount()];
  return std::vector<int>(h.begin(), h.end());
}

Eigen::MatrixXd CoupledBeamModel::elementStiffness(std::size_t e) const {
  if (e < discrete_.elementCount()) return discrete_.elementStiffness(e);
  // The 24 translational DOFs of the hex8 into 6 DOFs per node (rotations untouched).
  const auto& kh = hexStiffness_[e - discrete_.elementCount()];
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(48, 48);
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) k.block<3, 3>(6 * a, 6 * b) = kh.block<3, 3>(3 * a, 3 * b);
  return k;
}

std::vector<int> CoupledBeamModel::nodesWithoutRotations() const {
  std::vector<int> nodes;
  for (std::size_t n = generatorCount_; n < positions_.size(); ++n) nodes.push_back(static_cast<int>(n));
  return nodes;
}

}  // namespace mesofrac::coupling
