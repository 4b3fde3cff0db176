#include "mesofrac/core/csl_law.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mesofrac::core {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;

std::string text(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}
}  // namespace

CslContactLaw::CslContactLaw(const CslParameters& parameters, double length, double e0, double multiplier)
    : p_(parameters), length_(length), e0_(e0) {
  if (!(length > 0) || !(e0 > 0) || !(multiplier > 0))
    throw std::invalid_argument("CSL law: length, E_0 and the multiplier H must be > 0");
  if (!(p_.alpha > 0) || !(p_.ft > 0) || !(p_.fs > 0) || !(p_.gt > 0) || !(p_.gs > 0) || !(p_.fc > 0) || !(p_.mu > 0) ||
      !(p_.beta > 0) || !(p_.kc >= 0) || !(p_.nc > 0))
    throw std::invalid_argument("CSL law: alpha, f_t, f_s, G_t, G_s, f_c, mu, beta, n_c must be > 0 and K_c >= 0");
  p_.ft *= multiplier;
  p_.fs *= multiplier;
  p_.gt *= multiplier;
  p_.gs *= multiplier;
  p_.fc *= multiplier;
  sigmaA_ = 0.5 * p_.ft * (std::pow(p_.fs / (p_.mu * p_.ft), 2) - 1);
  // Transition angle: sigma_0t(omega_0) = sigma_0c(omega_0), bracketed on [-1, 0] (doc/model.md 3).
  double lo = -1.0, hi = 0.0;
  auto gap = [&](double w) { return tensionStrength(w) - compressionStrength(w); };
  if (!(gap(lo) * gap(hi) < 0))
    throw std::invalid_argument("CSL law: the tension-shear hyperbola and the compression ellipse do not meet in "
                                "[-1, 0] rad; check f_s/f_t, f_c/f_t, mu and beta");
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((gap(mid) < 0) == (gap(lo) < 0))
      lo = mid;
    else
      hi = mid;
  }
  omega0_ = 0.5 * (lo + hi);
  const double lt = 2 * e0_ * p_.gt / (p_.ft * p_.ft);
  const double ls = 2 * p_.alpha * e0_ * p_.gs / (p_.fs * p_.fs);
  if (!(length_ < lt) || !(length_ < ls)) {
    throw std::invalid_argument("CSL law: snap-back at the contact: the contact length " + text(length_) +
                                " m must be below l_t = 2 E_0 G_t / f_t^2 = " + text(lt) +
                                " m and l_s = 2 alpha E_0 G_s / f_s^2 = " + text(ls) +
                                " m; raise the fracture energies or lower the strengths");
  }
  kt_ = 2 * e0_ / (lt / length_ - 1);
  ks_ = 2 * p_.alpha * e0_ / (ls / length_ - 1);
  if (!(kt_ > ks_))
    throw std::invalid_argument("CSL law: K_t = " + text(kt_) + " must exceed K_s = " + text(ks_) +
                                " (the softening exponent n_t is undefined otherwise)");
  nt_ = std::log(kt_ / (kt_ - ks_)) / std::log(1 - 2 * omega0_ / (2 * kHalfPi));
}

double CslContactLaw::tensionStrength(double omega) const {
  const double b = (p_.ft + sigmaA_) * std::sin(omega);
  const double c = p_.ft * (p_.ft + 2 * sigmaA_);
  const double a = p_.alpha * std::cos(omega) * std::cos(omega) / (p_.mu * p_.mu) - std::sin(omega) * std::sin(omega);
  // Rationalised form for omega >= 0 (no 0/0 at tan(omega) = sqrt(alpha)/mu); the other for omega < 0.
  if (omega >= 0) return c / (b + std::sqrt(b * b + a * c));
  return (-b + std::sqrt(std::max(0.0, b * b + a * c))) / a;
}

double CslContactLaw::compressionStrength(double omega) const {
  const double s = std::sin(omega), c = std::cos(omega);
  return p_.fc / std::sqrt(s * s + p_.alpha * c * c / p_.beta);
}

double CslContactLaw::strength(double omega) const {
  return omega >= omega0_ ? tensionStrength(omega) : compressionStrength(omega);
}

double CslContactLaw::softening(double omega) const {
  if (omega >= omega0_) return -kt_ * (1 - std::pow((omega - kHalfPi) / (omega0_ - kHalfPi), nt_));
  return p_.kc * (1 - std::pow((omega + kHalfPi) / (omega0_ + kHalfPi), p_.nc));
}

double CslContactLaw::angle(const Eigen::Vector3d& e) const {
  const double eT = std::hypot(e[1], e[2]);
  if (eT == 0) return e[0] > 0 ? kHalfPi : e[0] < 0 ? -kHalfPi : kHalfPi;
  return std::atan(e[0] / (std::sqrt(p_.alpha) * eT));
}

double CslContactLaw::strengthIndex(const Eigen::Vector3d& e) const {
  const double eps = std::sqrt(e[0] * e[0] + p_.alpha * (e[1] * e[1] + e[2] * e[2]));
  return eps > 0 ? e0_ * eps / strength(angle(e)) : 0.0;
}

void CslContactLaw::advanceDamage(const Eigen::Vector3d& e, const CslState& committed, CslState& trial) const {
  trial = committed;
  const double eN = e[0], eT = std::hypot(e[1], e[2]);
  const double eps = std::sqrt(eN * eN + p_.alpha * eT * eT);
  if (!(eps > 0)) return;
  const double omega = angle(e);
  const double s0 = strength(omega);
  double chi;
  if (omega < omega0_) {
    chi = eps;
  } else {
    trial.maxNormal = std::max(committed.maxNormal, eN);
    trial.maxShear = std::max(committed.maxShear, eT);
    const double epsMax = std::sqrt(trial.maxNormal * trial.maxNormal + p_.alpha * trial.maxShear * trial.maxShear);
    chi = omega >= 0 ? epsMax : eps * omega / omega0_ + epsMax * (1 - omega / omega0_);
  }
  const double bound = s0 * std::exp(softening(omega) / s0 * std::max(0.0, chi - s0 / e0_));
  trial.damage = std::min(1.0, std::max(committed.damage, 1 - bound / (e0_ * eps)));
}

Eigen::Vector3d CslContactLaw::stress(const Eigen::Vector3d& e, const CslState& committed,
                                      const Eigen::Vector3d& previousStrain, CslState& trial) const {
  advanceDamage(e, committed, trial);
  // Dissipation per facet area: l * integral of Y dD, Y = e^T D_0 e / 2, along the straight strain
  // path from the committed strain. Damage that grows within the step is followed in sub-steps
  // (trapezoid on each): one trapezoid over a step in which a facet cracks is first-order wrong,
  // because D rises steeply just past the strength.
  auto release = [&](const Eigen::Vector3d& x) {
    return 0.5 * e0_ * (x[0] * x[0] + p_.alpha * (x[1] * x[1] + x[2] * x[2]));
  };
  if (trial.damage > committed.damage) {
    constexpr int kSubSteps = 32;
    CslState s = committed;
    double dissipated = committed.dissipated;
    Eigen::Vector3d before = previousStrain;
    for (int k = 1; k <= kSubSteps; ++k) {
      const Eigen::Vector3d after = previousStrain + (e - previousStrain) * (static_cast<double>(k) / kSubSteps);
      CslState next;
      advanceDamage(after, s, next);
      dissipated += length_ * 0.5 * (release(before) + release(after)) * (next.damage - s.damage);
      s = next;
      before = after;
    }
    trial = s;
    trial.dissipated = dissipated;
  } else {
    trial.dissipated = committed.dissipated;
  }
  const double scale = (1 - trial.damage) * e0_;
  return {scale * e[0], scale * p_.alpha * e[1], scale * p_.alpha * e[2]};
}

Eigen::Matrix3d CslContactLaw::secantMatrix(const CslState& state, double residual) const {
  const double scale = std::max(1 - state.damage, residual) * e0_;
  return Eigen::Vector3d(scale, scale * p_.alpha, scale * p_.alpha).asDiagonal();
}

Eigen::Matrix3d CslContactLaw::tangentMatrix(const Eigen::Vector3d& e, const CslState& committed, double residual) const {
  CslState trial;
  advanceDamage(e, committed, trial);
  Eigen::Matrix3d t = secantMatrix(trial, residual);
  // Unloading, or fully damaged (the secant floor keeps the matrix regular): the secant is exact.
  if (!(trial.damage > committed.damage) || 1 - trial.damage <= residual) return t;
  const double h = 1e-7 * e.norm();
  Eigen::Vector3d gradient;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d up = e, down = e;
    up[j] += h;
    down[j] -= h;
    CslState a, b;
    advanceDamage(up, committed, a);
    advanceDamage(down, committed, b);
    gradient[j] = (a.damage - b.damage) / (2 * h);
  }
  const Eigen::Vector3d elasticStress(e0_ * e[0], e0_ * p_.alpha * e[1], e0_ * p_.alpha * e[2]);
  t -= elasticStress * gradient.transpose();
  return t;
}

}  // namespace mesofrac::core
