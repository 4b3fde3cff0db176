#include <gtest/gtest.h>

#include <cmath>

#include "mesofrac/core/csl_law.hpp"

using namespace mesofrac::core;

namespace {
constexpr double kPi = 3.14159265358979323846;
const double kE0 = 60e9, kLength = 0.005;

CslParameters evsb() {
  CslParameters p;  // f_s = 3 f_t, G_s = 16 G_t, f_c = 16 f_t, K_c = 0.26 E_c, mu 0.2, n_c 2, beta 1
  p.alpha = 0.29;  // EVSB 2015 (the run default is the calibrated 0.266)
  p.ft = 2.5e6;
  p.fs = 3 * p.ft;
  p.gt = 30;
  p.gs = 16 * p.gt;
  p.fc = 16 * p.ft;
  p.kc = 0.26 * 25e9;
  return p;
}

// Drives the law along e(t) = t * direction in `steps` increments from 0 to tMax; returns the
// final state and the largest equivalent stress seen.
CslState drive(const CslContactLaw& law, const Eigen::Vector3d& direction, double tMax, int steps, double* peak,
               CslState start = {}, double tStart = 0) {
  CslState state = start, trial;
  Eigen::Vector3d previous = tStart * direction;
  double best = 0;
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector3d e = (tStart + (tMax - tStart) * i / steps) * direction;
    const Eigen::Vector3d s = law.stress(e, state, previous, trial);
    best = std::max(best, std::sqrt(s[0] * s[0] + (s[1] * s[1] + s[2] * s[2]) / law.alpha()));
    state = trial;
    previous = e;
  }
  if (peak) *peak = best;
  return state;
}
}  // namespace

TEST(CslLaw, StrengthBoundaryAtTheKeyAngles) {
  const CslContactLaw law(evsb(), kLength, kE0);
  EXPECT_NEAR(law.strength(kPi / 2), 2.5e6, 1e-6);
  EXPECT_NEAR(law.strength(0) * std::sqrt(0.29), 7.5e6, 1e-6);  // s_T = f_s at omega = 0
  EXPECT_NEAR(law.transitionAngle(), -0.5209, 1e-4);            // doc/model.md 3.1 for the EVSB ratios
  // Continuity at omega_0, and the 0/0 angle of the hyperbola (tan omega = sqrt(alpha)/mu) is finite.
  EXPECT_NEAR(law.strength(law.transitionAngle() + 1e-12), law.strength(law.transitionAngle() - 1e-12), 1e-2);
  const double special = std::atan(std::sqrt(0.29) / 0.2);
  EXPECT_TRUE(std::isfinite(law.strength(special)));
  EXPECT_NEAR(law.strength(special), 0.5 * (law.strength(special - 1e-7) + law.strength(special + 1e-7)), 1e-3);
}

TEST(CslLaw, PureTensionPeaksAtFtAndDissipatesGt) {
  const CslContactLaw law(evsb(), kLength, kE0);
  double peak = 0;
  const CslState s = drive(law, Eigen::Vector3d(1, 0, 0), 0.05, 200000, &peak);
  EXPECT_NEAR(peak / 2.5e6, 1.0, 1e-3);
  EXPECT_GT(s.damage, 0.999999);
  EXPECT_NEAR(s.dissipated / 30.0, 1.0, 1e-4);  // exactly G_t per facet area (doc/model.md 3.4)
}

TEST(CslLaw, PureShearPeaksAtFs) {
  const CslContactLaw law(evsb(), kLength, kE0);
  double peak = 0;
  drive(law, Eigen::Vector3d(0, 0.6, 0.8), 0.01, 100000, &peak);
  EXPECT_NEAR(peak * std::sqrt(0.29) / 7.5e6, 1.0, 1e-3);  // s_T at the peak is f_s
}

TEST(CslLaw, CompressionFollowsTheEllipseAndHardens) {
  const CslContactLaw law(evsb(), kLength, kE0);
  // Below the compressive strength the contact is elastic; past it, the stress follows
  // sigma_0c exp(K chi) with hardening (K_c > 0), and damage grows.
  CslState trial;
  const Eigen::Vector3d elastic(-0.5 * 40e6 / kE0, 0, 0);
  const Eigen::Vector3d s = law.stress(elastic, CslState(), Eigen::Vector3d::Zero(), trial);
  EXPECT_EQ(trial.damage, 0.0);
  EXPECT_NEAR(s[0], -0.5 * 40e6, 1e-3);
  double peak = 0;
  const CslState state = drive(law, Eigen::Vector3d(-1, 0, 0), 3 * 40e6 / kE0, 3000, &peak);
  EXPECT_GT(state.damage, 0);
  EXPECT_GT(peak, 40e6);  // hardening above f_c
  EXPECT_NEAR(law.strength(-kPi / 2), 40e6, 1e-6);
}

TEST(CslLaw, UnloadingGoesToTheOrigin) {
  const CslContactLaw law(evsb(), kLength, kE0);
  const CslState loaded = drive(law, Eigen::Vector3d(1, 0, 0), 1e-4, 2000, nullptr);
  ASSERT_GT(loaded.damage, 0.1);
  CslState trial;
  for (double f : {0.75, 0.5, 0.25, 0.0}) {
    const Eigen::Vector3d e(f * 1e-4, 0, 0);
    const Eigen::Vector3d s = law.stress(e, loaded, Eigen::Vector3d(1e-4, 0, 0), trial);
    EXPECT_EQ(trial.damage, loaded.damage);  // no damage growth on unloading
    EXPECT_NEAR(s[0], (1 - loaded.damage) * kE0 * e[0], 1e-6);  // the secant to the origin
    EXPECT_EQ(trial.dissipated, loaded.dissipated);
  }
}

TEST(CslLaw, NoNaNAtZeroStrainOrSpecialAngles) {
  const CslContactLaw law(evsb(), kLength, kE0);
  CslState trial;
  const Eigen::Vector3d s = law.stress(Eigen::Vector3d::Zero(), CslState(), Eigen::Vector3d::Zero(), trial);
  EXPECT_EQ(s, Eigen::Vector3d::Zero());
  EXPECT_EQ(trial.damage, 0.0);
  const double special = std::atan(std::sqrt(0.29) / 0.2);
  // A strain at the hyperbola's special angle, far past the peak.
  const Eigen::Vector3d e(std::sin(special), std::cos(special) / std::sqrt(0.29), 0);
  const Eigen::Vector3d t = law.stress(1e-2 * e, CslState(), Eigen::Vector3d::Zero(), trial);
  EXPECT_TRUE(t.allFinite());
  EXPECT_TRUE(std::isfinite(trial.damage));
  EXPECT_LE(trial.damage, 1.0);
}

TEST(CslLaw, MultiplierScalesStrengthAndEnergy) {
  const CslContactLaw law(evsb(), kLength, kE0, 1.3);
  EXPECT_NEAR(law.strength(kPi / 2), 1.3 * 2.5e6, 1e-6);
  const CslState s = drive(law, Eigen::Vector3d(1, 0, 0), 0.06, 200000, nullptr);
  EXPECT_NEAR(s.dissipated / (1.3 * 30.0), 1.0, 1e-4);
}

TEST(CslLaw, RejectsSnapBackAtTheContact) {
  CslParameters p = evsb();
  p.gt = 0.01;  // l_t = 2 E_0 G_t / f_t^2 = 0.19 mm < l
  try {
    CslContactLaw law(p, kLength, kE0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("snap-back at the contact"), std::string::npos) << e.what();
  }
}

// The consistent tangent against central differences of stress() itself (with its sub-stepped
// damage), at loading states in tension, tension-shear, shear and compression, past the peak;
// and on unloading it is the secant.
TEST(CslLaw, TangentIsTheDerivativeOfTheStress) {
  const CslContactLaw law(evsb(), kLength, kE0);
  const Eigen::Vector3d directions[] = {{1, 0, 0}, {1, 0.8, 0.3}, {0.05, 1, -0.4}, {-1, 0.2, 0.1}};
  const double reach[] = {1e-4, 8e-5, 7e-4, 1.5e-3};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d dir = directions[k].normalized();
    // Committed just before the end point, so that the end point is on the loading branch.
    const CslState committed = drive(law, dir, 0.9 * reach[k], 2000, nullptr);
    const Eigen::Vector3d previous = 0.9 * reach[k] * dir, e = reach[k] * dir;
    CslState trial;
    law.stress(e, committed, previous, trial);
    ASSERT_GT(trial.damage, committed.damage) << "direction " << k;
    const Eigen::Matrix3d tangent = law.tangentMatrix(e, committed);
    Eigen::Matrix3d numeric;
    const double h = 1e-6 * e.norm();
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d up = e, down = e;
      up[j] += h;
      down[j] -= h;
      CslState a, b;
      numeric.col(j) = (law.stress(up, committed, previous, a) - law.stress(down, committed, previous, b)) / (2 * h);
    }
    EXPECT_LT((tangent - numeric).norm(), 1e-5 * numeric.norm()) << "direction " << k << "\n" << tangent << "\n" << numeric;
    // The damage term matters: the tangent is far from the secant when cracking.
    EXPECT_GT((tangent - law.secantMatrix(trial)).norm(), 1e-2 * numeric.norm()) << "direction " << k;
    // Unloading from the trial state: the secant.
    CslState unloaded;
    law.stress(0.5 * e, trial, e, unloaded);
    EXPECT_EQ(law.tangentMatrix(0.5 * e, trial), law.secantMatrix(trial));
  }
}

// The strength index says where damage starts: in every direction (tension, shear, mixed, the
// compression cap), the strain scaled to an index of 0.999 leaves the contact undamaged and 1.001
// damages it. Pure tension at f_t / E_0 has index 1 by definition.
TEST(CslLaw, StrengthIndexMarksTheOnsetOfDamage) {
  const CslContactLaw law(evsb(), kLength, kE0);
  EXPECT_NEAR(law.strengthIndex(Eigen::Vector3d(2.5e6 / kE0, 0, 0)), 1.0, 1e-12);
  EXPECT_EQ(law.strengthIndex(Eigen::Vector3d::Zero()), 0.0);
  const Eigen::Vector3d directions[] = {{1, 0, 0}, {0, 1, 0}, {0, 0.6, -0.8}, {1, 1, 0}, {0.3, -1, 0.5}, {-0.2, 1, 0}, {-1, 0.3, 0}, {-1, 0, 0}};
  for (const Eigen::Vector3d& d : directions) {
    const Eigen::Vector3d unit = 1e-4 * d;
    const double index = law.strengthIndex(unit);
    ASSERT_GT(index, 0) << d.transpose();
    for (double scale : {0.999, 1.001}) {
      const Eigen::Vector3d e = unit * (scale / index);
      EXPECT_NEAR(law.strengthIndex(e), scale, 1e-12) << d.transpose();
      CslState trial;
      law.stress(e, CslState{}, Eigen::Vector3d::Zero(), trial);
      if (scale < 1) EXPECT_EQ(trial.damage, 0.0) << d.transpose();
      else EXPECT_GT(trial.damage, 0.0) << d.transpose();
    }
  }
}
