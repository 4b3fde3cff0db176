#include "mesofrac/coupling/coupled_beam_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "mesofrac/core/hex8_element.hpp"

namespace mesofrac::coupling {

namespace {
// Snaps a local coordinate to the nearest multiple of 2/s in [-1, 1] (the interface grid points
// of a hex8 face; the particles sit 1e-6 of the band inside it), so that a particle at an FE node
// has exactly that node's shape values (1 there, 0 elsewhere) and corner rotation.
double snapToGrid(double xi, int s) {
  const double steps = std::round((xi + 1) * s / 2);
  const double snapped = -1 + 2 * steps / s;
  return std::fabs(snapped - xi) < 1e-3 ? snapped : xi;
}
}  // namespace

// The band's interface particles in placement order: side x = -w/2 first, fine grid order
// j + (nyf+1) k, with nyf = s ny for s particles per FE element edge; every s-th one is an FE node.
struct CoupledBeamModel::InterfaceGrid {
  std::vector<int> particles;
  int s = 0, ny = 0, nz = 0, nyf = 0, nzf = 0;
  std::map<int, std::array<int, 3>> cellOf;  // particle -> (side, fine j, fine k)

  InterfaceGrid(const core::MesoStructure& band, const core::BeamHexMesh& mesh) {
    for (std::size_t i = 0; i < band.generators.size(); ++i)
      if (band.generators.kinds[i] == core::GeneratorKind::InterfaceNode) particles.push_back(static_cast<int>(i));
    s = band.placement.interfaceSubdivision;
    ny = band.placement.interfaceGrid[0] - 1;
    nz = band.placement.interfaceGrid[1] - 1;
    nyf = s * ny;
    nzf = s * nz;
    if (s < 1 || ny < 1 || nz < 1 || particles.size() != 2 * static_cast<std::size_t>((nyf + 1) * (nzf + 1)) ||
        mesh.interfaceNodes[0].size() != static_cast<std::size_t>((ny + 1) * (nz + 1)) ||
        mesh.interfaceNodes[1].size() != mesh.interfaceNodes[0].size())
      throw std::invalid_argument("coupled beam: the FE interface grid does not match the band's interface nodes");
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k <= nzf; ++k)
        for (int j = 0; j <= nyf; ++j) cellOf[at(side, j, k)] = {side, j, k};
  }
  int at(int side, int j, int k) const {
    return particles[static_cast<std::size_t>(side * (nyf + 1) * (nzf + 1) + j + (nyf + 1) * k)];
  }
};

// Per interface particle, over the hex8 whose interface face holds it: sums of the translation
// shape values and of the rotation maps, per FE node, and the count of such hex8.
struct CoupledBeamModel::TieSums {
  std::map<int, double> weights;
  std::map<int, Eigen::Matrix3d> rotations;
  int count = 0;
};

CoupledBeamModel::CoupledBeamModel(const core::MesoStructure& band, const core::BeamHexMesh& mesh,
                                   const ElasticConstants& discrete, double feE, double feNu, InterfaceRotations rotations,
                                   bool incompatibleModes)
    : discrete_(band, discrete), positions_(discrete_.positions()), generatorCount_(band.generators.size()) {
  const InterfaceGrid grid(band, mesh);
  if (rotations == InterfaceRotations::Free && grid.s != 1)
    throw std::invalid_argument("coupled beam: free interface rotations need one interface particle per FE node "
                                "(interface subdivision 1)");
  mapMeshNodes(mesh, grid);
  volumes_ = discrete_.nodeVolumes();
  volumes_.resize(positions_.size(), 0.0);
  std::map<int, TieSums> tieSums;
  addHexElements(mesh, feE, feNu, incompatibleModes, rotations == InterfaceRotations::Slaved ? &grid : nullptr, tieSums);
  buildTies(tieSums);
  if (rotations == InterfaceRotations::Slaved && ties_.size() != grid.particles.size())
    throw std::invalid_argument("coupled beam: an interface particle lies on no hex8 face");
  tieInterfaceContacts();
  touchesInterface_.assign(discrete_.elementCount(), 0);
  for (std::size_t k = 0; k < discrete_.elementCount(); ++k) {
    const Contact& c = discrete_.contacts()[k];
    for (int end : {c.first, c.second})
      if (band.generators.kinds[static_cast<std::size_t>(end)] == core::GeneratorKind::InterfaceNode) touchesInterface_[k] = 1;
  }
}

void CoupledBeamModel::mapMeshNodes(const core::BeamHexMesh& mesh, const InterfaceGrid& grid) {
  // An FE node on an interface plane is the band's particle there; every other one is a new node.
  meshToModel_.assign(mesh.nodes.size(), -1);
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k <= grid.nz; ++k)
      for (int j = 0; j <= grid.ny; ++j) {
        const int node = mesh.interfaceNodes[static_cast<std::size_t>(side)][static_cast<std::size_t>(j + (grid.ny + 1) * k)];
        meshToModel_[static_cast<std::size_t>(node)] = grid.at(side, grid.s * j, grid.s * k);
      }
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    if (meshToModel_[n] < 0) {
      meshToModel_[n] = static_cast<int>(positions_.size());
      positions_.emplace_back(mesh.nodes[n][0], mesh.nodes[n][1], mesh.nodes[n][2]);
    }
}

void CoupledBeamModel::addHexElements(const core::BeamHexMesh& mesh, double feE, double feNu, bool incompatibleModes,
                                      const InterfaceGrid* slaved,
                                      std::map<int, TieSums>& tieSums) {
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
    hexStiffness_.push_back(incompatibleModes ? hex.incompatibleModeStiffness(d) : hex.stiffness(d));
    const auto shares = hex.nodalVolumes();
    for (int a = 0; a < 8; ++a) volumes_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])] += shares[static_cast<std::size_t>(a)];
    if (slaved) addTieSums(hex, x, nodes, *slaved, tieSums);
  }
}

void CoupledBeamModel::addTieSums(const core::Hex8Element& hex, const std::array<Eigen::Vector3d, 8>& x,
                                  const std::array<int, 8>& nodes, const InterfaceGrid& grid, std::map<int, TieSums>& tieSums) const {
  // The face on an interface plane: the 4 nodes that are interface particles.
  std::array<int, 2> jRange{grid.nyf, 0}, kRange{grid.nzf, 0};
  int side = -1, onFace = 0;
  for (int node : nodes) {
    if (static_cast<std::size_t>(node) >= generatorCount_) continue;
    const auto& g = grid.cellOf.at(node);
    side = g[0];
    ++onFace;
    jRange = {std::min(jRange[0], g[1]), std::max(jRange[1], g[1])};
    kRange = {std::min(kRange[0], g[2]), std::max(kRange[1], g[2])};
  }
  if (onFace == 0) return;
  if (onFace != 4) throw std::invalid_argument("coupled beam: a hex8 touches the interface other than by a face");
  // The hex8 is a brick: local coordinates are an affine function of position.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 8; ++a) {
    centre += x[static_cast<std::size_t>(a)] / 8;
    jacobian += x[static_cast<std::size_t>(a)] * core::Hex8Element::nodeCoordinates(a).transpose() / 8;
  }
  const Eigen::Matrix3d toLocal = jacobian.inverse();
  for (int k = kRange[0]; k <= kRange[1]; ++k)
    for (int j = jRange[0]; j <= jRange[1]; ++j) {
      const int particle = grid.at(side, j, k);
      Eigen::Vector3d xi = toLocal * (positions_[static_cast<std::size_t>(particle)] - centre);
      for (int c = 0; c < 3; ++c) xi[c] = snapToGrid(xi[c], grid.s);
      // At a node only that node and its 3 edge neighbours have non-zero rotation blocks; skipping
      // zero blocks keeps such a particle's relation to 6 FE nodes over its up to 4 hex8.
      const Eigen::Matrix<double, 3, 24> r = hex.rotation(xi);
      TieSums& sums = tieSums[particle];
      ++sums.count;
      for (int b = 0; b < 8; ++b) {
        const int node = nodes[static_cast<std::size_t>(b)];
        const double w = core::Hex8Element::shapeFunction(b, xi);
        if (w != 0) sums.weights[node] += w;
        if (r.block<3, 3>(0, 3 * b).isZero(0.0)) continue;
        auto [it, fresh] = sums.rotations.try_emplace(node, Eigen::Matrix3d::Zero());
        it->second += r.block<3, 3>(0, 3 * b);
      }
    }
}

void CoupledBeamModel::buildTies(const std::map<int, TieSums>& tieSums) {
  // Each tie is the mean over the hex8 faces that hold its particle.
  for (const auto& [particle, sums] : tieSums) {
    InterfaceTie tie;
    tie.particle = particle;
    std::map<int, std::size_t> column;
    const auto columnOf = [&](int node) {
      auto [it, fresh] = column.try_emplace(node, tie.nodes.size());
      if (fresh) tie.nodes.push_back(node);
      return it->second;
    };
    for (const auto& [node, w] : sums.weights) columnOf(node);
    for (const auto& [node, block] : sums.rotations) columnOf(node);
    tie.weights.assign(tie.nodes.size(), 0.0);
    tie.t = Eigen::MatrixXd::Zero(3, 3 * static_cast<Eigen::Index>(tie.nodes.size()));
    for (const auto& [node, w] : sums.weights) tie.weights[column.at(node)] = w / sums.count;
    for (const auto& [node, block] : sums.rotations)
      tie.t.block<3, 3>(0, 3 * static_cast<Eigen::Index>(column.at(node))) = block / sums.count;
    // A particle between FE nodes has no DOFs of its own: its cell's volume goes to the FE nodes
    // it follows, so that the self-weight keeps its total and its work.
    if (!sums.weights.count(particle)) {
      for (std::size_t m = 0; m < tie.nodes.size(); ++m)
        volumes_[static_cast<std::size_t>(tie.nodes[m])] += tie.weights[m] * volumes_[static_cast<std::size_t>(particle)];
      volumes_[static_cast<std::size_t>(particle)] = 0;
    }
    ties_.push_back(std::move(tie));
  }
}

void CoupledBeamModel::tieInterfaceContacts() {
  std::vector<int> tieOf(generatorCount_, -1);
  for (std::size_t r = 0; r < ties_.size(); ++r) tieOf[static_cast<std::size_t>(ties_[r].particle)] = static_cast<int>(r);
  tiedContactOf_.assign(discrete_.elementCount(), -1);
  for (std::size_t k = 0; k < discrete_.elementCount(); ++k) {
    const Contact& c = discrete_.contacts()[k];
    const int ends[2] = {c.first, c.second};
    if (tieOf[static_cast<std::size_t>(ends[0])] < 0 && tieOf[static_cast<std::size_t>(ends[1])] < 0) continue;
    TiedContact tc;
    const auto columnOf = [&](int node) {
      const auto at = std::find(tc.nodes.begin(), tc.nodes.end(), node);
      if (at != tc.nodes.end()) return static_cast<Eigen::Index>(at - tc.nodes.begin());
      tc.nodes.push_back(node);
      tc.b.conservativeResize(3, 6 * static_cast<Eigen::Index>(tc.nodes.size()));
      tc.b.rightCols<6>().setZero();
      return static_cast<Eigen::Index>(tc.nodes.size() - 1);
    };
    tc.b.resize(3, 0);
    const core::Matrix3x12& b = c.kinematics.b();
    for (int side = 0; side < 2; ++side) {
      const int r = tieOf[static_cast<std::size_t>(ends[side])];
      if (r < 0) {
        const Eigen::Index at = columnOf(ends[side]);
        tc.b.middleCols<6>(6 * at) += b.middleCols<6>(6 * side);
        continue;
      }
      // u_end = sum_m w_m u_m and theta_end = sum_m t_m u_m: both act on those nodes' translations.
      const InterfaceTie& tie = ties_[static_cast<std::size_t>(r)];
      for (std::size_t m = 0; m < tie.nodes.size(); ++m) {
        const Eigen::Index at = columnOf(tie.nodes[m]);
        tc.b.middleCols<3>(6 * at) += tie.weights[m] * b.middleCols<3>(6 * side) +
                                      b.middleCols<3>(6 * side + 3) * tie.t.middleCols<3>(3 * static_cast<Eigen::Index>(m));
      }
    }
    tiedContactOf_[k] = static_cast<int>(tiedContacts_.size());
    tiedContacts_.push_back(std::move(tc));
  }
}

Eigen::Vector3d CoupledBeamModel::contactStrain(std::size_t k, const Eigen::VectorXd& qe) const {
  const int s = tiedContactOf_[k];
  if (s < 0) return discrete_.contacts()[k].kinematics.strain(qe.head<12>());
  return tiedContacts_[static_cast<std::size_t>(s)].b * qe;
}

Eigen::Vector3d CoupledBeamModel::contactStrainAt(std::size_t k, const Eigen::VectorXd& q) const {
  const int s = tiedContactOf_[k];
  if (s < 0) {
    const Contact& c = discrete_.contacts()[k];
    core::Vector12 qe;
    qe << q.segment<6>(6 * c.first), q.segment<6>(6 * c.second);
    return c.kinematics.strain(qe);
  }
  const TiedContact& sc = tiedContacts_[static_cast<std::size_t>(s)];
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < sc.nodes.size(); ++n)
    e += sc.b.middleCols<6>(6 * static_cast<Eigen::Index>(n)) * q.segment<6>(6 * sc.nodes[n]);
  return e;
}

Eigen::MatrixXd CoupledBeamModel::contactStiffness(std::size_t k, const Eigen::Matrix3d& d) const {
  const auto& kin = discrete_.contacts()[k].kinematics;
  const int s = tiedContactOf_[k];
  if (s < 0) return kin.stiffness(d);
  const Eigen::MatrixXd& b = tiedContacts_[static_cast<std::size_t>(s)].b;
  return kin.area() * kin.length() * b.transpose() * d * b;
}

Eigen::VectorXd CoupledBeamModel::contactForces(std::size_t k, const Eigen::Vector3d& stress) const {
  const auto& kin = discrete_.contacts()[k].kinematics;
  const int s = tiedContactOf_[k];
  if (s < 0) return kin.internalForces(stress);
  return kin.area() * kin.length() * tiedContacts_[static_cast<std::size_t>(s)].b.transpose() * stress;
}

Eigen::VectorXd CoupledBeamModel::withInterfaceKinematics(const Eigen::VectorXd& q) const {
  Eigen::VectorXd out = q;
  for (const InterfaceTie& tie : ties_) {
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), theta = Eigen::Vector3d::Zero();
    for (std::size_t m = 0; m < tie.nodes.size(); ++m) {
      const auto node = q.segment<3>(6 * tie.nodes[m]);
      u += tie.weights[m] * node;
      theta += tie.t.middleCols<3>(3 * static_cast<Eigen::Index>(m)) * node;
    }
    out.segment<3>(6 * tie.particle) = u;
    out.segment<3>(6 * tie.particle + 3) = theta;
  }
  return out;
}

std::vector<int> CoupledBeamModel::elementNodes(std::size_t e) const {
  if (e < discrete_.elementCount()) {
    const int s = tiedContactOf_[e];
    return s < 0 ? discrete_.elementNodes(e) : tiedContacts_[static_cast<std::size_t>(s)].nodes;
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
  for (const InterfaceTie& tie : ties_) nodes.push_back(tie.particle);
  for (std::size_t n = generatorCount_; n < positions_.size(); ++n) nodes.push_back(static_cast<int>(n));
  return nodes;
}

}  // namespace mesofrac::coupling
