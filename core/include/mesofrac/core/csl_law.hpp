#pragma once
// The CSL 2007 facet law in the static, secant form of Elias's group (doc/model.md 3): one
// irreversible damage variable D, stress s = (1 - D) E_0 diag(1, alpha, alpha) e, a tension-shear
// hyperbola and a compression ellipse as strength boundary, exponential softening (tension-shear)
// or hardening (compression) with the history variable chi. Stateless: the committed state is
// passed in and a trial state comes out (committed by the caller when the global step converges).
#include <Eigen/Core>
#include <string>

namespace mesofrac::core {

// The defaults are those of `mesofrac run` (Material/...), derived from its defaults of f_t, G_t
// and E_c = 29.1 GPa by the EVSB 2015 ratios; f_t and G_t are placeholders (EVSB 2015 identifies
// them from experiments).
struct CslParameters {
  double alpha = 0.266; // E_T / E_N (the calibrated value of the run's discrete model; EVSB 2015: 0.29)
  double ft = 2.5e6;    // tensile strength, Pa
  double fs = 7.5e6;    // shear strength (EVSB 2015: 3 f_t), Pa
  double gt = 30.0;     // tensile fracture energy, J/m^2
  double gs = 480.0;    // shear "fracture energy" (EVSB: 16 G_t), J/m^2
  double fc = 40e6;     // compressive strength (EVSB: 16 f_t), Pa
  double kc = 7.566e9;  // compressive hardening modulus (EVSB: 0.26 E_c), Pa
  double nc = 2.0;      // compressive hardening exponent
  double beta = 1.0;    // compression ellipse shape
  double mu = 0.2;      // asymptotic slope of the tension-shear hyperbola
};

struct CslState {
  double damage = 0;     // D in [0, 1]
  double maxNormal = 0;  // running maximum of e_N (signed, starts at 0)
  double maxShear = 0;   // running maximum of |e_T|
  double dissipated = 0; // energy dissipated per facet area, J/m^2
};

class CslContactLaw {
 public:
  /// One contact: its length l (m), modulus E_0 (Pa) and random-field multiplier H, which scales
  /// f_t, f_s, G_t and G_s (and f_c). Throws std::invalid_argument on snap-back at the contact
  /// (l >= l_t or l >= l_s), K_t <= K_s, or parameters out of range.
  CslContactLaw(const CslParameters& parameters, double length, double e0, double multiplier = 1.0);

  /// Stress for the strain e given the committed state; fills the trial state (D, maxima and the
  /// dissipated energy, integrated from the committed strain `previousStrain`).
  Eigen::Vector3d stress(const Eigen::Vector3d& strain, const CslState& committed, const Eigen::Vector3d& previousStrain,
                         CslState& trial) const;
  /// Secant material matrix (1 - D) E_0 diag(1, alpha, alpha), with 1 - D kept >= residual.
  Eigen::Matrix3d secantMatrix(const CslState& state, double residual = 1e-6) const;
  /// Consistent tangent d stress / d strain at `strain` from `committed`: the secant matrix minus
  /// (D_0 e) x grad D where the damage grows (grad D by central differences of the damage
  /// function; exact up to O(h^2) away from the kinks of the strength boundary). Not symmetric.
  Eigen::Matrix3d tangentMatrix(const Eigen::Vector3d& strain, const CslState& committed, double residual = 1e-6) const;

  /// Strength boundary sigma_0(omega) in the equivalent-stress plane.
  double strength(double omega) const;
  double transitionAngle() const { return omega0_; }
  double tensileSofteningModulus() const { return kt_; }
  double shearSofteningModulus() const { return ks_; }
  double softeningExponent() const { return nt_; }
  double modulus() const { return e0_; }
  double alpha() const { return p_.alpha; }
  double tensileStrength() const { return p_.ft; }
  double shearStrength() const { return p_.fs; }
  double tensileFractureEnergy() const { return p_.gt; }

  /// Direction angle omega of a strain (doc/model.md 3).
  double angle(const Eigen::Vector3d& strain) const;
  /// Strength index E_0 eps / sigma_0(omega) of the undamaged contact at `strain` (doc/model.md
  /// 3.1-3.2): the strain scaled by 1 / index lies on the strength boundary, so under proportional
  /// loading damage starts where the index passes 1 (0 for a zero strain).
  double strengthIndex(const Eigen::Vector3d& strain) const;

 private:
  /// The damage and history of the trial state for strain e from `committed` (no dissipation).
  void advanceDamage(const Eigen::Vector3d& e, const CslState& committed, CslState& trial) const;
  double tensionStrength(double omega) const;
  double compressionStrength(double omega) const;
  double softening(double omega) const;  // K(omega)

  CslParameters p_;
  double length_, e0_;
  double sigmaA_ = 0, omega0_ = 0, kt_ = 0, ks_ = 0, nt_ = 1;
};

}  // namespace mesofrac::core
