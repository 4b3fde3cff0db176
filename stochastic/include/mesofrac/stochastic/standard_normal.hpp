#pragma once
// The standard normal distribution: density, distribution function and its inverse, accurate to
// a few ulp over the whole range (the inverse after Wichura's AS 241, PPND16).
namespace mesofrac::stochastic::standard_normal {

double pdf(double z);
/// Phi(z), computed from erfc so that the lower tail keeps full relative accuracy.
double cdf(double z);
/// 1 - Phi(z) = Phi(-z), accurate in the upper tail.
double survival(double z);
/// Phi^{-1}(p) for p in (0, 1); returns -inf / +inf at p = 0 / 1.
double quantile(double p);

}  // namespace mesofrac::stochastic::standard_normal
