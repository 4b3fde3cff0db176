#pragma once
// The grafted Gauss-Weibull distribution (Bazant & Pang 2007; EVSB 2015 Eq. 2): a Weibull lower
// tail grafted onto a Gaussian core at h_gr, with continuous density there.
//
//   F(h) = r_f [1 - exp(-(h/s1)^m)]                          0 <= h <= h_gr
//   F(h) = P_gr + r_f [Phi((h-mu_G)/delta_G) - Phi(z_gr)]    h > h_gr,  z_gr = (h_gr-mu_G)/delta_G
//
// P_gr = F(h_gr). Two parametrisations are offered; each derives the remaining constants from
// density continuity at h_gr and normalisation F(inf) = 1.
#include "mesofrac/stochastic/distribution.hpp"

namespace mesofrac::stochastic {

class GraftedGaussWeibull final : public Distribution {
 public:
  /// EVSB 2015 form: Weibull modulus m, Weibull scale s1, graft point h_gr and Gaussian standard
  /// deviation delta_G given; mu_G follows from density continuity (closed form, graft below the
  /// Gaussian mean) and r_f from normalisation. Throws std::invalid_argument when no graft exists.
  static GraftedGaussWeibull fromWeibullTail(double m, double s1, double hGraft, double deltaG);

  /// Bazant-Pang form: Gaussian core (mu_G, delta_G), Weibull modulus m and graft probability P_gr
  /// given; h_gr, s1 and r_f follow from a 1-D root find in z_gr in (-mu_G/delta_G, -0.5).
  static GraftedGaussWeibull fromGaussianCore(double muG, double deltaG, double m, double graftProbability);

  std::string name() const override { return "Grafted Gauss-Weibull"; }
  double pdf(double h) const override;
  double cdf(double h) const override;
  double survival(double h) const override;
  double quantile(double u) const override;
  double quantileFromSurvival(double q) const override;
  double mean() const override { return mean_; }
  double variance() const override { return variance_; }
  std::vector<double> standardNormalKinks() const override;

  double weibullModulus() const { return m_; }
  double weibullScale() const { return s1_; }
  double graftPoint() const { return hGraft_; }
  double gaussianMean() const { return muG_; }
  double gaussianStdDev() const { return deltaG_; }
  double normalization() const { return rf_; }       // r_f
  double graftProbability() const { return pGraft_; }  // P_gr = F(h_gr)

  /// Density of the Weibull and of the Gaussian branch at h_gr (equal by construction).
  double weibullDensityAtGraft() const;
  double gaussianDensityAtGraft() const;

 private:
  GraftedGaussWeibull(double m, double s1, double hGraft, double muG, double deltaG);
  void computeMoments();

  double m_, s1_, hGraft_, muG_, deltaG_;
  double zGraft_ = 0, rf_ = 1, pGraft_ = 0, gaussianCdfAtGraft_ = 0, gaussianSurvivalAtGraft_ = 0;
  double mean_ = 0, variance_ = 0;
};

/// The lower incomplete gamma function gamma(a, x) = integral_0^x t^(a-1) e^-t dt (not regularised).
double lowerIncompleteGamma(double a, double x);

}  // namespace mesofrac::stochastic
