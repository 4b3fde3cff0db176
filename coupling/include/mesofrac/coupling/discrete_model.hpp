#pragma once
// The discrete model of a meso-structure: particles with 6 DOFs (every generator), contacts with
// their kinematics and elastic moduli (E_N = E_0 from the aggregate-matrix series, E_T = alpha E_0).
// Plain data and Eigen; no Trilinos type (the assembly is in elastic_solver).
#include <Eigen/Core>
#include <vector>

#include "mesofrac/core/contact_kinematics.hpp"
#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

// The defaults are those of `mesofrac run` (Material/...): E_c and alpha calibrated so that the
// discrete model of the Hoover grains has E = 36.5 GPa, nu = 0.19, the FE region's concrete
// (`mesofrac calibrate`; EVSB 2015 used E_c = 25 GPa, alpha = 0.29 on its own grains).
struct ElasticConstants {
  double matrixModulus = 29.1e9;     // E_c, Pa
  double aggregateModulus = 87.3e9;  // E_a = 3 E_c
  double alpha = 0.266;              // E_T / E_N
};

struct Contact {
  int first = 0, second = 0;  // particle indices
  core::ContactKinematics kinematics;
  double e0 = 0;              // E_0 of the contact, Pa
};

class DiscreteModel : public StiffnessModel {
 public:
  DiscreteModel(const core::MesoStructure& meso, const ElasticConstants& constants);

  std::size_t particleCount() const { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
  std::size_t nodeCount() const override { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return positions_; }
  std::size_t elementCount() const override { return contacts_.size(); }
  std::vector<int> elementNodes(std::size_t k) const override { return {contacts_[k].first, contacts_[k].second}; }
  Eigen::MatrixXd elementStiffness(std::size_t k) const override { return contactStiffness(k); }
  std::vector<double> nodeVolumes() const override { return cellVolumes_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const ElasticConstants& constants() const { return constants_; }
  /// Elastic 12 x 12 stiffness of contact k (unscaled DOFs).
  core::Matrix12 contactStiffness(std::size_t k) const;
  /// The mean contact length.
  double rotationScale() const override { return rotationScale_; }

 private:
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Contact> contacts_;
  std::vector<double> cellVolumes_;
  ElasticConstants constants_;
  double rotationScale_ = 1;
};

}  // namespace mesofrac::coupling
