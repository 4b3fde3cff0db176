#include "mesofrac/coupling/coupled_beam_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <map>
#include <stdexcept>

#include "mesofrac/core/hex8_element.hpp"

namespace mesofrac::coupling {

CoupledBeamModel::CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh,
                                   const ElasticConstants& discrete, double feE, double feNu, InterfaceRotations rotations)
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
  // Per interface particle: sum over its hex8 of the corner rotation maps, per FE node, and their count.
  std::map<int, std::pair<std::map<int, Eigen::Matrix3d>, int>> rotationSums;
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
    for (int a = 0; a < 8; ++a) {
      const int node = nodes[static_cast<std::size_t>(a)];
      if (rotations != InterfaceRotations::Slaved || static_cast<std::size_t>(node) >= generatorCount_) continue;
      // At the corner only the node and its 3 edge neighbours have non-zero blocks: skipping the
      // others keeps the relation to 6 FE nodes over the up to 4 hex8 of an interface node (not 18),
      // so each contact of the particle is an element of at most 8 nodes.
      const Eigen::Matrix<double, 3, 24> r = hex.rotation(core::Hex8Element::nodeCoordinates(a));
      auto& [sums, count] = rotationSums[node];
      ++count;
      for (int b = 0; b < 8; ++b) {
        if (r.block<3, 3>(0, 3 * b).isZero(0.0)) continue;
        auto [it, fresh] = sums.try_emplace(nodes[static_cast<std::size_t>(b)], Eigen::Matrix3d::Zero());
        it->second += r.block<3, 3>(0, 3 * b);
      }
    }
    const auto shares = hex.nodalVolumes();
    for (int a = 0; a < 8; ++a) volumes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])] += shares[static_cast<std::size_t>(a)];
  }
  for (const auto& [particle, entry] : rotationSums) {
    const auto& [sums, count] = entry;
    SlavedRotation r;
    r.particle = particle;
    r.t = Eigen::MatrixXd::Zero(3, 3 * static_cast<Eigen::Index>(sums.size()));
    for (const auto& [node, block] : sums) {
      r.t.block<3, 3>(0, 3 * static_cast<Eigen::Index>(r.nodes.size())) = block / count;
      r.nodes.push_back(node);
    }
    slavedRotations_.push_back(std::move(r));
  }
  if (rotations == InterfaceRotations::Slaved && slavedRotations_.size() != interfaceParticles.size())
    throw std::invalid_argument("coupled beam: an interface particle is not a node of any hex8");
  slaveInterfaceRotations();
}

void CoupledBeamModel::slaveInterfaceRotations() {
  std::vector<int> rotationOf(generatorCount_, -1);
  for (std::size_t r = 0; r < slavedRotations_.size(); ++r) rotationOf[static_cast<std::size_t>(slavedRotations_[r].particle)] = static_cast<int>(r);
  slavedContactOf_.assign(discrete_.elementCount(), -1);
  for (std::size_t k = 0; k < discrete_.elementCount(); ++k) {
    const Contact& c = discrete_.contacts()[k];
    const int ends[2] = {c.first, c.second};
    if (rotationOf[static_cast<std::size_t>(ends[0])] < 0 && rotationOf[static_cast<std::size_t>(ends[1])] < 0) continue;
    SlavedContact sc;
    sc.nodes = {ends[0], ends[1]};
    for (int end : ends)
      if (rotationOf[static_cast<std::size_t>(end)] >= 0)
        for (int node : slavedRotations_[static_cast<std::size_t>(rotationOf[static_cast<std::size_t>(end)])].nodes)
          if (std::find(sc.nodes.begin(), sc.nodes.end(), node) == sc.nodes.end()) sc.nodes.push_back(node);
    const core::Matrix3x12& b = c.kinematics.b();
    sc.b = Eigen::MatrixXd::Zero(3, 6 * static_cast<Eigen::Index>(sc.nodes.size()));
    for (int side = 0; side < 2; ++side) {
      sc.b.block<3, 3>(0, 6 * side) = b.block<3, 3>(0, 6 * side);  // translations
      const int r = rotationOf[static_cast<std::size_t>(ends[side])];
      if (r < 0) {
        sc.b.block<3, 3>(0, 6 * side + 3) = b.block<3, 3>(0, 6 * side + 3);
        continue;
      }
      // theta_end = sum_m t_m u_m: the rotation columns act on those nodes' translations.
      const SlavedRotation& slave = slavedRotations_[static_cast<std::size_t>(r)];
      for (std::size_t m = 0; m < slave.nodes.size(); ++m) {
        const auto at = std::find(sc.nodes.begin(), sc.nodes.end(), slave.nodes[m]) - sc.nodes.begin();
        sc.b.block<3, 3>(0, 6 * at) += b.block<3, 3>(0, 6 * side + 3) * slave.t.block<3, 3>(0, 3 * static_cast<Eigen::Index>(m));
      }
    }
    slavedContactOf_[k] = static_cast<int>(slavedContacts_.size());
    slavedContacts_.push_back(std::move(sc));
  }
}

Eigen::Vector3d CoupledBeamModel::contactStrain(std::size_t k, const Eigen::VectorXd& qe) const {
  const int s = slavedContactOf_[k];
  if (s < 0) return discrete_.contacts()[k].kinematics.strain(qe.head<12>());
  return slavedContacts_[static_cast<std::size_t>(s)].b * qe;
}

Eigen::Vector3d CoupledBeamModel::contactStrainAt(std::size_t k, const Eigen::VectorXd& q) const {
  const int s = slavedContactOf_[k];
  if (s < 0) {
    const Contact& c = discrete_.contacts()[k];
    core::Vector12 qe;
    qe << q.segment<6>(6 * c.first), q.segment<6>(6 * c.second);
    return c.kinematics.strain(qe);
  }
  const SlavedContact& sc = slavedContacts_[static_cast<std::size_t>(s)];
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < sc.nodes.size(); ++n)
    e += sc.b.middleCols<6>(6 * static_cast<Eigen::Index>(n)) * q.segment<6>(6 * sc.nodes[n]);
  return e;
}

Eigen::MatrixXd CoupledBeamModel::contactStiffness(std::size_t k, const Eigen::Matrix3d& d) const {
  const auto& kin = discrete_.contacts()[k].kinematics;
  const int s = slavedContactOf_[k];
  if (s < 0) return kin.stiffness(d);
  const Eigen::MatrixXd& b = slavedContacts_[static_cast<std::size_t>(s)].b;
  return kin.area() * kin.length() * b.transpose() * d * b;
}

Eigen::VectorXd CoupledBeamModel::contactForces(std::size_t k, const Eigen::Vector3d& stress) const {
  const auto& kin = discrete_.contacts()[k].kinematics;
  const int s = slavedContactOf_[k];
  if (s < 0) return kin.internalForces(stress);
  return kin.area() * kin.length() * slavedContacts_[static_cast<std::size_t>(s)].b.transpose() * stress;
}

Eigen::VectorXd CoupledBeamModel::withInterfaceRotations(const Eigen::VectorXd& q) const {
  Eigen::VectorXd out = q;
  for (const SlavedRotation& r : slavedRotations_) {
    Eigen::Vector3d theta = Eigen::Vector3d::Zero();
    for (std::size_t m = 0; m < r.nodes.size(); ++m)
      theta += r.t.block<3, 3>(0, 3 * static_cast<Eigen::Index>(m)) * q.segment<3>(6 * r.nodes[m]);
    out.segment<3>(6 * r.particle + 3) = theta;
  }
  return out;
}

std::vector<int> CoupledBeamModel::elementNodes(std::size_t e) const {
  if (e < discrete_.elementCount()) {
    const int s = slavedContactOf_[e];
    return s < 0 ? discrete_.elementNodes(e) : slavedContacts_[static_cast<std::size_t>(s)].nodes;
  }
  const auto& h = hexes_[e - discrete_.elementCount()];
  return std::vector<int>(h.begin(), h.end());
}

Eigen::MatrixXd CoupledBeamModel::elementStiffness(std::size_t e) const {
  if (e < discrete_.elementCount()) {
    const Contact& c = discrete_.contacts()[e];
    const double alpha = discrete_.constants().alpha;
    return contactStiffness(e, Eigen::Vector3d(c.e0, alpha * c.e0, alpha * c.e0).asDiagonal());
  }
  // The 24 translational DOFs of the hex8 into 6 DOFs per node (rotations untouched).
  const auto& kh = hexStiffness_[e - discrete_.elementCount()];
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(48, 48);
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) k.block<3, 3>(6 * a, 6 * b) = kh.block<3, 3>(3 * a, 3 * b);
  return k;
}

std::vector<int> CoupledBeamModel::nodesWithoutRotations() const {
  std::vector<int> nodes;
  for (const SlavedRotation& r : slavedRotations_) nodes.push_back(r.particle);
  for (std::size_t n = generatorCount_; n < positions_.size(); ++n) nodes.push_back(static_cast<int>(n));
  return nodes;
}

}  // namespace mesofrac::coupling
