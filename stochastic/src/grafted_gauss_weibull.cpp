#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mesofrac/stochastic/standard_normal.hpp"

namespace mesofrac::stochastic {

namespace sn = standard_normal;

double lowerIncompleteGamma(double a, double x) {
  if (x <= 0) return 0;
  const double logPrefix = a * std::log(x) - x;
  if (x < a + 1) {
    // Series: gamma(a,x) = x^a e^-x sum x^n / (a (a+1) ... (a+n)).
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (term < sum * 1e-17) break;
    }
    return std::exp(logPrefix) * sum;
  }
  // Continued fraction for Gamma(a,x) (modified Lentz), then gamma = Gamma(a) - Gamma(a,x).
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < 1e-16) break;
  }
  return std::tgamma(a) - std::exp(logPrefix) * h;
}

namespace {
void requirePositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << "grafted Gauss-Weibull: " << what << " must be a positive finite number, got " << value;
    throw std::invalid_argument(s.str());
  }
}

// Weibull density (m/s1) (h/s1)^(m-1) exp(-(h/s1)^m).
double weibullDensity(double m, double s1, double h) {
  if (h <= 0) return 0;
  const double x = std::pow(h / s1, m);
  return m / h * x * std::exp(-x);
}
}  // namespace

GraftedGaussWeibull::GraftedGaussWeibull(double m, double s1, double hGraft, double muG, double deltaG)
    : m_(m), s1_(s1), hGraft_(hGraft), muG_(muG), deltaG_(deltaG) {
  zGraft_ = (hGraft_ - muG_) / deltaG_;
  gaussianCdfAtGraft_ = sn::cdf(zGraft_);
  gaussianSurvivalAtGraft_ = sn::survival(zGraft_);
  const double weibullCdfAtGraft = -std::expm1(-std::pow(hGraft_ / s1_, m_));
  rf_ = 1.0 / (weibullCdfAtGraft + gaussianSurvivalAtGraft_);
  pGraft_ = rf_ * weibullCdfAtGraft;
  computeMoments();
}

GraftedGaussWeibull GraftedGaussWeibull::fromWeibullTail(double m, double s1, double hGraft, double deltaG) {
  requirePositive(m, "the Weibull modulus m");
  requirePositive(s1, "the Weibull scale s1");
  requirePositive(hGraft, "the graft point h_gr");
  requirePositive(deltaG, "the Gaussian standard deviation delta_G");
  // Density continuity: phi(z_gr)/delta_G = f_W(h_gr)  =>  z_gr^2 = -2 ln(sqrt(2 pi) delta_G f_W(h_gr)).
  const double fw = weibullDensity(m, s1, hGraft);
  const double arg = std::sqrt(2 * std::acos(-1.0)) * deltaG * fw;
  if (!(arg > 0) || arg > 1) {
    std::ostringstream s;
    s << "grafted Gauss-Weibull: no Gaussian core of standard deviation " << deltaG
      << " can meet the Weibull density " << fw << " at h_gr = " << hGraft
      << " (needs sqrt(2 pi) delta_G f_W(h_gr) in (0, 1], got " << arg
      << "); lower delta_G or move h_gr into the Weibull tail";
    throw std::invalid_argument(s.str());
  }
  const double zGraft = -std::sqrt(-2 * std::log(arg));  // graft below the Gaussian mean
  return GraftedGaussWeibull(m, s1, hGraft, hGraft - deltaG * zGraft, deltaG);
}

GraftedGaussWeibull GraftedGaussWeibull::fromGaussianCore(double muG, double deltaG, double m,
                                                          double graftProbability) {
  requirePositive(muG, "the Gaussian mean mu_G");
  requirePositive(deltaG, "the Gaussian standard deviation delta_G");
  requirePositive(m, "the Weibull modulus m");
  if (!(graftProbability > 0 && graftProbability < 0.5))
    throw std::invalid_argument("grafted Gauss-Weibull: the graft probability P_gr must lie in (0, 0.5), got " +
                                std::to_string(graftProbability));
  // For a trial z_gr: r_f from normalisation, x = (h_gr/s1)^m from P_gr, then density continuity
  // (m/h_gr) x e^-x r_f = r_f phi(z)/delta_G gives h_gr, to be compared with mu_G + delta_G z.
  auto residual = [&](double z) {
    const double rf = (1 - graftProbability) / sn::survival(z);
    const double x = -std::log1p(-graftProbability / rf);
    const double hFromDensity = m * x * std::exp(-x) * deltaG / sn::pdf(z);
    return muG + deltaG * z - hFromDensity;
  };
  double lo = -muG / deltaG * (1 - 1e-12), hi = -0.5;
  double fLo = residual(lo), fHi = residual(hi);
  if (!(fLo * fHi < 0)) {
    std::ostringstream s;
    s << "grafted Gauss-Weibull: no graft point with F(h_gr) = " << graftProbability << " for mu_G = " << muG
      << ", delta_G = " << deltaG << ", m = " << m << " (no root of the density-continuity condition in z_gr in ("
      << lo << ", -0.5))";
    throw std::invalid_argument(s.str());
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::fabs(lo); ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fMid = residual(mid);
    if ((fMid < 0) == (fLo < 0)) {
      lo = mid;
      fLo = fMid;
    } else {
      hi = mid;
    }
  }
  const double z = 0.5 * (lo + hi);
  const double rf = (1 - graftProbability) / sn::survival(z);
  const double x = -std::log1p(-graftProbability / rf);
  const double hGraft = muG + deltaG * z;
  const double s1 = hGraft / std::pow(x, 1 / m);
  return GraftedGaussWeibull(m, s1, hGraft, muG, deltaG);
}

void GraftedGaussWeibull::computeMoments() {
  // Weibull branch: integral_0^h_gr h^k dF_W = s1^k gamma(1 + k/m, (h_gr/s1)^m).
  const double x = std::pow(hGraft_ / s1_, m_);
  const double w1 = s1_ * lowerIncompleteGamma(1 + 1 / m_, x);
  const double w2 = s1_ * s1_ * lowerIncompleteGamma(1 + 2 / m_, x);
  // Gaussian branch above h_gr, in closed form.
  const double phi = sn::pdf(zGraft_), q = gaussianSurvivalAtGraft_;
  const double g1 = muG_ * q + deltaG_ * phi;
  const double g2 = (muG_ * muG_ + deltaG_ * deltaG_) * q + deltaG_ * phi * (muG_ + hGraft_);
  mean_ = rf_ * (w1 + g1);
  variance_ = rf_ * (w2 + g2) - mean_ * mean_;
}

double GraftedGaussWeibull::pdf(double h) const {
  if (h <= 0) return 0;
  if (h <= hGraft_) return rf_ * weibullDensity(m_, s1_, h);
  return rf_ * sn::pdf((h - muG_) / deltaG_) / deltaG_;
}

double GraftedGaussWeibull::cdf(double h) const {
  if (h <= 0) return 0;
  if (h <= hGraft_) return -rf_ * std::expm1(-std::pow(h / s1_, m_));
  const double z = (h - muG_) / deltaG_;
  if (z < 0) return pGraft_ + rf_ * (sn::cdf(z) - gaussianCdfAtGraft_);
  return 1 - rf_ * sn::survival(z);
}

double GraftedGaussWeibull::survival(double h) const {
  if (h <= hGraft_) return 1 - cdf(h);
  const double z = (h - muG_) / deltaG_;
  if (z < 0) return 1 - cdf(h);
  return rf_ * sn::survival(z);
}

double GraftedGaussWeibull::quantile(double u) const {
  if (u <= 0) return 0;
  if (u >= 1) return std::numeric_limits<double>::infinity();
  if (u <= pGraft_) return s1_ * std::pow(-std::log1p(-u / rf_), 1 / m_);
  // Gaussian branch: use the lower or the upper tail of Phi, whichever keeps precision.
  const double lower = gaussianCdfAtGraft_ + (u - pGraft_) / rf_;
  const double z = lower < 0.5 ? sn::quantile(lower) : -sn::quantile((1 - u) / rf_);
  return muG_ + deltaG_ * z;
}

double GraftedGaussWeibull::quantileFromSurvival(double q) const {
  if (q >= 1) return 0;
  if (q <= 0) return std::numeric_limits<double>::infinity();
  if (q >= 1 - pGraft_) return quantile(1 - q);
  const double upper = q / rf_;
  const double z = upper < 0.5 ? -sn::quantile(upper) : sn::quantile(gaussianCdfAtGraft_ + (1 - q - pGraft_) / rf_);
  return muG_ + deltaG_ * z;
}

std::vector<double> GraftedGaussWeibull::standardNormalKinks() const { return {sn::quantile(pGraft_)}; }

double GraftedGaussWeibull::weibullDensityAtGraft() const { return rf_ * weibullDensity(m_, s1_, hGraft_); }
double GraftedGaussWeibull::gaussianDensityAtGraft() const { return rf_ * sn::pdf(zGraft_) / deltaG_; }

}  // namespace mesofrac::stochastic
