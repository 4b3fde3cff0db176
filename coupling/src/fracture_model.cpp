#include "mesofrac/coupling/fracture_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

FractureModel::FractureModel(const CoupledBeamModel& elastic, const core::CslParameters& csl, const std::vector<double>& h,
                             InterfaceContacts interfaceContacts)
    : elastic_(elastic) {
  const auto& contacts = elastic.discrete().contacts();
  if (!h.empty() && h.size() != contacts.size())
    throw std::invalid_argument("fracture model: " + std::to_string(h.size()) + " multipliers for " + std::to_string(contacts.size()) + " contacts");
  laws_.reserve(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const double multiplier = h.empty() ? 1.0 : h[k];
    try {
      laws_.emplace_back(csl, contacts[k].kinematics.length(), contacts[k].e0, multiplier);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("contact " + std::to_string(k) + " (length " + std::to_string(contacts[k].kinematics.length()) +
                                  " m): " + e.what());
    }
  }
  elasticOnly_.assign(contacts.size(), 0);
  if (interfaceContacts == InterfaceContacts::Elastic)
    for (std::size_t k = 0; k < contacts.size(); ++k) elasticOnly_[k] = elastic.touchesInterface(k) ? 1 : 0;
  committed_.assign(contacts.size(), core::CslState{});
  trial_ = committed_;
  committedStrain_.assign(contacts.size(), Eigen::Vector3d::Zero());
  trialStrain_ = committedStrain_;
}

Eigen::MatrixXd FractureModel::elementStiffness(std::size_t e) const {
  if (!isContact(e)) return elastic_.elementStiffness(e);
  const bool unloading = e < unloading_.size() && unloading_[e];
  if (kind_ == StiffnessKind::Tangent && !unloading && !elasticOnly_[e]) return elastic_.contactStiffness(e, laws_[e].tangentMatrix(trialStrain_[e], committed_[e]));
  return elastic_.contactStiffness(e, laws_[e].secantMatrix(trial_[e]));
}

Eigen::MatrixXd FractureModel::elementRestStiffness(std::size_t e) const {
  if (!isContact(e)) return elastic_.elementStiffness(e);
  return elastic_.contactStiffness(e, laws_[e].secantMatrix(core::CslState{}));
}

void FractureModel::updateTrial(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements) {
  for (std::size_t e : elements) {
    if (!isContact(e)) continue;
    const Eigen::Vector3d strain = elastic_.contactStrainAt(e, q);
    if (!elasticOnly_[e]) laws_[e].stress(strain, committed_[e], committedStrain_[e], trial_[e]);
    trialStrain_[e] = strain;
  }
}

void FractureModel::commit(const std::vector<std::size_t>& elements) {
  for (std::size_t e : elements)
    if (isContact(e)) {
      committed_[e] = trial_[e];
      committedStrain_[e] = trialStrain_[e];
    }
}

void FractureModel::revert(const std::vector<std::size_t>& elements) {
  for (std::size_t e : elements)
    if (isContact(e)) {
      trial_[e] = committed_[e];
      trialStrain_[e] = committedStrain_[e];
    }
}

Eigen::VectorXd FractureModel::internalForces(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * nodeCount()));
  for (std::size_t e : elements) {
    const std::vector<int> nodes = elementNodes(e);
    const Eigen::VectorXd qe = elementDofs(q, nodes);
    Eigen::VectorXd fe;
    if (isContact(e)) {
      // The law's stress at the trial state: (1 - D) E_0 diag(1, alpha, alpha) e (no residual stiffness).
      const Eigen::Vector3d strain = elastic_.contactStrain(e, qe);
      const double scale = (1 - trial_[e].damage) * laws_[e].modulus();
      fe = elastic_.contactForces(e, Eigen::Vector3d(scale * strain[0], scale * laws_[e].alpha() * strain[1], scale * laws_[e].alpha() * strain[2]));
    } else {
      fe = elastic_.elementStiffness(e) * qe;
    }
    addElementForces(f, nodes, fe);
  }
  return f;
}

EnergySums FractureModel::energies(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements) const {
  EnergySums sums;
  for (std::size_t e : elements) {
    const EnergySums one = elementEnergies(q, e);
    sums.elastic += one.elastic;
    sums.dissipated += one.dissipated;
  }
  return sums;
}

EnergySums FractureModel::elementEnergies(const Eigen::VectorXd& q, std::size_t e) const {
  if (isContact(e)) {
    const auto& kin = elastic_.discrete().contacts()[e].kinematics;
    const Eigen::Vector3d s = elastic_.contactStrainAt(e, q);
    const double a = laws_[e].alpha();
    return {0.5 * kin.area() * kin.length() * (1 - trial_[e].damage) * laws_[e].modulus() * (s[0] * s[0] + a * (s[1] * s[1] + s[2] * s[2])),
            kin.area() * trial_[e].dissipated};
  }
  const Eigen::VectorXd qe = elementDofs(q, elementNodes(e));
  return {0.5 * qe.dot(elastic_.elementStiffness(e) * qe), 0.0};
}

double FractureModel::damageIncrement(const std::vector<std::size_t>& elements) const {
  double worst = 0;
  for (std::size_t e : elements)
    if (isContact(e)) worst = std::max(worst, trial_[e].damage - committed_[e].damage);
  return worst;
}

core::CslState FractureModel::stateUnderLaw(std::size_t contact, const Eigen::Vector3d& strain) const {
  const core::CslState virgin;
  core::CslState loaded;
  laws_[contact].stress(strain, virgin, Eigen::Vector3d::Zero(), loaded);
  return loaded;
}

void FractureModel::setCommitted(std::size_t k, const core::CslState& state, const Eigen::Vector3d& strain) {
  committed_.at(k) = state;
  trial_[k] = state;
  committedStrain_[k] = strain;
  trialStrain_[k] = strain;
}

std::vector<double> FractureModel::packCommittedStates(const std::vector<std::size_t>& elements) const {
  std::vector<double> v(kPackedStateSize * contactCount(), 0.0);
  for (std::size_t e : elements)
    if (isContact(e)) {
      const core::CslState& c = committed_[e];
      const Eigen::Vector3d& strain = committedStrain_[e];
      double* x = v.data() + kPackedStateSize * e;
      x[0] = c.damage;
      x[1] = c.maxNormal;
      x[2] = c.maxShear;
      x[3] = c.dissipated;
      x[4] = strain[0];
      x[5] = strain[1];
      x[6] = strain[2];
    }
  return v;
}

void FractureModel::unpackCommittedStates(const std::vector<double>& packed) {
  if (packed.size() != kPackedStateSize * contactCount())
    throw std::invalid_argument("the packed contact states hold " + std::to_string(packed.size() / kPackedStateSize) +
                                " contacts, the model has " + std::to_string(contactCount()));
  for (std::size_t k = 0; k < contactCount(); ++k) {
    const double* x = packed.data() + kPackedStateSize * k;
    core::CslState st;
    st.damage = x[0];
    st.maxNormal = x[1];
    st.maxShear = x[2];
    st.dissipated = x[3];
    setCommitted(k, st, Eigen::Vector3d(x[4], x[5], x[6]));
  }
}

}  // namespace mesofrac::coupling
