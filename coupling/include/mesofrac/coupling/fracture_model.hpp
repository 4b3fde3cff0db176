#pragma once
// The coupled beam with the CSL damage law on every contact (doc/model.md 3): the elastic coupled
// model's nodes, hex8 elements and contact kinematics, plus per-contact laws (with the random
// multiplier H on strength and fracture energy) and damage states, committed and trial. As a
// StiffnessModel it gives the damaged secant stiffness of the trial state, so a LinearSystem
// built once refills its values from it in every iteration. All operations take the element
// list a rank works on (LinearSystem::localElements or countedElements): states of other
// elements are not touched.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "mesofrac/core/csl_law.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"

namespace mesofrac::coupling {

/// Which matrix elementStiffness gives for the contacts: the damaged secant (symmetric, positive
/// definite) or the consistent tangent of the trial state (not symmetric; needs GMRES).
enum class StiffnessKind { Secant, Tangent };

/// The contacts between grains and the band's interface particles: with the CSL law of every other
/// contact, or elastic (never damage). Their facets tile the interface plane, so with the law they
/// form a flat crack path of aligned facets, weaker than the tortuous bulk: unnotched beams with
/// D/2 bands cracked along the band edge. Kept elastic they cannot crack, but a crack that has to
/// cross them (a band too narrow for the process zone) is held by them: too strong a beam (doc/validation.md,
/// Limitations).
enum class InterfaceContacts { Elastic, Damaging };

struct EnergySums {
  double elastic = 0;     // J, 1/2 q^T f_int (secant unloading: the recoverable energy)
  double dissipated = 0;  // J, sum of facet area x dissipated energy per area
};

class FractureModel : public StiffnessModel {
 public:
  /// multipliers: H per contact (empty: 1 everywhere). Throws std::invalid_argument with the
  /// contact's index when the law rejects its parameters (snap-back at the contact).
  FractureModel(const CoupledBeamModel& elastic, const core::CslParameters& csl, const std::vector<double>& multipliers = {},
                InterfaceContacts interfaceContacts = InterfaceContacts::Damaging);

  std::size_t nodeCount() const override { return elastic_.nodeCount(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return elastic_.nodePositions(); }
  std::size_t elementCount() const override { return elastic_.elementCount(); }
  std::vector<int> elementNodes(std::size_t e) const override { return elastic_.elementNodes(e); }
  Eigen::MatrixXd elementStiffness(std::size_t e) const override;
  double rotationScale() const override { return elastic_.rotationScale(); }
  std::vector<int> nodesWithoutRotations() const override { return elastic_.nodesWithoutRotations(); }
  std::vector<double> nodeVolumes() const override { return elastic_.nodeVolumes(); }

  void setStiffnessKind(StiffnessKind kind) { kind_ = kind; }
  /// Contacts (flag per contact index, empty = none) that the tangent takes with their secant
  /// although their damage grows at the trial state: those a Newton direction unloads.
  void setUnloadingContacts(std::vector<char> unloading) { unloading_ = std::move(unloading); }
  /// Whether the contact's damage grows from the committed to the trial state.
  bool damageGrows(std::size_t contact) const { return trial_[contact].damage > committed_[contact].damage; }
  StiffnessKind stiffnessKind() const { return kind_; }

  std::size_t contactCount() const { return laws_.size(); }
  bool isContact(std::size_t e) const { return e < laws_.size(); }
  /// A contact that stays elastic whatever its strain (an interface contact under InterfaceContacts::Elastic).
  bool staysElastic(std::size_t contact) const { return elasticOnly_[contact] != 0; }
  /// The state the contact's law would reach, loaded from the virgin state straight to `strain`:
  /// for a contact that stays elastic, how far it is held past its strength (damage, and the energy
  /// per facet area it would have dissipated).
  core::CslState stateUnderLaw(std::size_t contact, const Eigen::Vector3d& strain) const;
  bool elementIsConstant(std::size_t e) const override { return !isContact(e); }  // the elastic hex8
  // A contact is at rest while undamaged (its secant and its tangent are then the elastic stiffness).
  bool elementCommittedAtRest(std::size_t e) const override { return !isContact(e) || elasticOnly_[e] || committed_[e].damage == 0; }
  bool elementTrialAtRest(std::size_t e) const override { return !isContact(e) || elasticOnly_[e] || trial_[e].damage == 0; }
  Eigen::MatrixXd elementRestStiffness(std::size_t e) const override;
  const CoupledBeamModel& elastic() const { return elastic_; }

  /// Trial states of the contacts among `elements` for the displacements q (6 per node).
  void updateTrial(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements);
  /// The trial states become the committed ones (the step converged).
  void commit(const std::vector<std::size_t>& elements);
  /// Back to the committed states (the step is retried).
  void revert(const std::vector<std::size_t>& elements);

  /// Internal forces of `elements` at q with the trial states, 6 per node.
  Eigen::VectorXd internalForces(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements) const;
  /// Energies of `elements` at q with the trial states, added in the order given.
  EnergySums energies(const Eigen::VectorXd& q, const std::vector<std::size_t>& elements) const;
  /// The energies of element e alone.
  EnergySums elementEnergies(const Eigen::VectorXd& q, std::size_t e) const;
  /// The largest damage change from the committed state among `elements`.
  double damageIncrement(const std::vector<std::size_t>& elements) const;

  const core::CslState& committed(std::size_t contact) const { return committed_[contact]; }
  const core::CslState& trial(std::size_t contact) const { return trial_[contact]; }
  /// Restart: the committed states and strains of every contact (e.g. read from a checkpoint).
  void setCommitted(std::size_t contact, const core::CslState& state, const Eigen::Vector3d& strain);

  /// The committed state of a contact as numbers, for checkpoints: damage, max e_N, max |e_T|,
  /// dissipated energy per area, strain (3). A new state variable is added here and in the two
  /// functions below, nowhere else.
  static constexpr int kPackedStateSize = 7;
  /// The packed committed states of the contacts among `elements`, at their place in a vector of
  /// kPackedStateSize x contactCount() numbers (zeros elsewhere: summed over the ranks, each
  /// contact counted on one, it holds every contact).
  std::vector<double> packCommittedStates(const std::vector<std::size_t>& elements) const;
  /// Restores every contact's committed (and trial) state from such a vector; std::invalid_argument
  /// when its size does not match the model.
  void unpackCommittedStates(const std::vector<double>& packed);
  const Eigen::Vector3d& committedStrain(std::size_t contact) const { return committedStrain_[contact]; }

 private:
  const CoupledBeamModel& elastic_;
  StiffnessKind kind_ = StiffnessKind::Secant;
  std::vector<core::CslContactLaw> laws_;
  std::vector<core::CslState> committed_, trial_;
  std::vector<Eigen::Vector3d> committedStrain_, trialStrain_;
  std::vector<char> unloading_;
  std::vector<char> elasticOnly_;  // per contact
};

}  // namespace mesofrac::coupling
