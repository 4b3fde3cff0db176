#include "mesofrac/coupling/elastic_identification.hpp"

#include <Eigen/QR>
#include "mesofrac/core/stopwatch.hpp"
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mesofrac::coupling {

namespace {

constexpr double kAppliedStrain = -1e-4;

}  // namespace

std::vector<PrescribedDof> uniaxialCompression(const core::MesoStructure& m, double strain) {
  const core::Box box = m.specimen.discreteBox();
  std::vector<PrescribedDof> bc;
  const double tol = 1e-5 * box.extent(1);
  int corner = -1, other = -1;
  auto pos = [&](int i) { return m.generators.positions[static_cast<std::size_t>(i)]; };
  for (std::size_t i = 0; i < m.generators.size(); ++i) {
    if (m.generators.kinds[i] == core::GeneratorKind::Grain) continue;
    const auto& p = m.generators.positions[i];
    const int id = static_cast<int>(i);
    if (p[1] < box.lo[1] + tol) {
      bc.push_back({id, 1, 0.0});
      if (corner < 0 || p[0] + p[2] < pos(corner)[0] + pos(corner)[2]) corner = id;
      if (other < 0 || p[0] - p[2] > pos(other)[0] - pos(other)[2]) other = id;
    } else if (p[1] > box.hi[1] - tol) {
      bc.push_back({id, 1, strain * box.extent(1)});
    }
  }
  if (corner < 0) throw std::invalid_argument("identification: the prism has no nodes on its bottom face");
  bc.push_back({corner, 0, 0.0});
  bc.push_back({corner, 2, 0.0});
  bc.push_back({other, 2, 0.0});
  return bc;
}

ElasticIdentification identifyElasticConstants(const core::MesoStructure& m, const ElasticConstants& constants,
                                               MPI_Comm comm, LinearSolverChoice solver) {
  const core::Stopwatch start;
  if (m.specimen.kind != core::Specimen::Kind::Prism)
    throw std::invalid_argument("identification needs a prism specimen");
  const core::Box box = m.specimen.discreteBox();
  const DiscreteModel model(m, constants);
  const ElasticSolution s = solveElastic(model, uniaxialCompression(m, kAppliedStrain), solver, 1e-10, comm);
  if (!s.converged) throw std::runtime_error("identification: the elastic solve did not converge");
  // Affine fit u = u0 + G x over the grains in the middle half of each extent.
  std::vector<std::size_t> inner;
  for (std::size_t i = 0; i < m.generators.size(); ++i) {
    bool inside = m.generators.kinds[i] == core::GeneratorKind::Grain;
    for (std::size_t d = 0; d < 3; ++d) {
      const double t = (m.generators.positions[i][d] - box.lo[d]) / box.extent(static_cast<int>(d));
      inside = inside && t > 0.25 && t < 0.75;
    }
    if (inside) inner.push_back(i);
  }
  if (inner.size() < 20) throw std::invalid_argument("identification: fewer than 20 grains in the middle of the prism");
  Eigen::MatrixXd a(static_cast<Eigen::Index>(inner.size()), 4), u(static_cast<Eigen::Index>(inner.size()), 3);
  for (std::size_t r = 0; r < inner.size(); ++r) {
    const auto& p = m.generators.positions[inner[r]];
    a.row(static_cast<Eigen::Index>(r)) << 1, p[0], p[1], p[2];
    u.row(static_cast<Eigen::Index>(r)) = s.dofs.segment<3>(static_cast<Eigen::Index>(6 * inner[r])).transpose();
  }
  const Eigen::MatrixXd fit = a.colPivHouseholderQr().solve(u);  // rows: u0, d/dx, d/dy, d/dz
  const double exx = fit(1, 0), eyy = fit(2, 1), ezz = fit(3, 2);
  // Stress from the reaction on the top plate.
  const Eigen::VectorXd f = model.internalForces(s.dofs);
  double reaction = 0;
  for (std::size_t i = 0; i < m.generators.size(); ++i)
    if (m.generators.kinds[i] != core::GeneratorKind::Grain && m.generators.positions[i][1] > box.hi[1] - 1e-5 * box.extent(1))
      reaction += f[static_cast<Eigen::Index>(6 * i + 1)];
  ElasticIdentification out;
  out.youngModulus = reaction / (box.extent(0) * box.extent(2)) / eyy;
  out.poissonRatio = -0.5 * (exx + ezz) / eyy;
  out.innerStrainRatio = eyy / kAppliedStrain;
  out.fitResidual = (a * fit - u).norm() / u.norm();
  out.grainsFitted = static_cast<int>(inner.size());
  out.seconds = start.seconds();
  return out;
}

ElasticCalibration calibrateElasticConstants(const core::MesoStructure& m, double targetE, double targetNu,
                                             double aggregateRatio, MPI_Comm comm) {
  if (!(targetE > 0) || !(targetNu > -1 && targetNu < 0.5) || !(aggregateRatio > 0))
    throw std::invalid_argument("calibration: E > 0, nu in (-1, 0.5) and E_a/E_c > 0 are required");
  ElasticCalibration c;
  ElasticConstants k;
  k.matrixModulus = 25e9;
  k.aggregateModulus = aggregateRatio * k.matrixModulus;
  auto nuAt = [&](double alpha, ElasticIdentification* id) {
    k.alpha = alpha;
    const ElasticIdentification r = identifyElasticConstants(m, k, comm);
    ++c.evaluations;
    if (id) *id = r;
    return r.poissonRatio;
  };
  double lo = 0.02, hi = 1.5;
  const double nuLo = nuAt(lo, nullptr), nuHi = nuAt(hi, nullptr);  // nu decreases with alpha
  if (!(targetNu <= nuLo && targetNu >= nuHi)) {
    std::ostringstream s;
    s << "calibration: nu = " << targetNu << " is outside what alpha in [0.02, 1.5] gives on this prism (" << nuHi
      << " ... " << nuLo << ")";
    throw std::invalid_argument(s.str());
  }
  ElasticIdentification id;
  for (int i = 0; i < 40 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double nu = nuAt(mid, &id);
    if (std::fabs(nu - targetNu) <= 1e-4) {
      lo = hi = mid;
      break;
    }
    (nu > targetNu ? lo : hi) = mid;
  }
  const double alpha = 0.5 * (lo + hi);
  nuAt(alpha, &id);
  // E is proportional to E_c at fixed alpha and E_a / E_c.
  k.matrixModulus *= targetE / id.youngModulus;
  k.aggregateModulus = aggregateRatio * k.matrixModulus;
  c.constants = k;
  c.achieved = identifyElasticConstants(m, k, comm);
  ++c.evaluations;
  return c;
}

}  // namespace mesofrac::coupling
