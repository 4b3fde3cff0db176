#include "mesofrac/core/fuller_grading.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace mesofrac::core {

FullerGrading::FullerGrading(double dMin, double dMax, double exponent) : dMin_(dMin), dMax_(dMax), n_(exponent), q_(3 - exponent) {
  if (!(dMin > 0 && dMax > dMin && std::isfinite(dMax))) {
    std::ostringstream s;
    s << "minimum grain diameter " << dMin << " must be > 0 and below the maximum " << dMax;
    throw std::invalid_argument(s.str());
  }
  if (!(exponent > 0 && exponent < 3)) throw std::invalid_argument("Fuller exponent must lie in (0, 3)");
}

double FullerGrading::modelledFraction() const { return 1 - std::pow(dMin_ / dMax_, n_); }

double FullerGrading::numberCdf(double d) const {
  if (d <= dMin_) return 0;
  if (d >= dMax_) return 1;
  return (1 - std::pow(dMin_ / d, q_)) / (1 - std::pow(dMin_ / dMax_, q_));
}

double FullerGrading::diameterAtNumberProbability(double p) const {
  return dMin_ * std::pow(1 - p * (1 - std::pow(dMin_ / dMax_, q_)), -1 / q_);
}

double FullerGrading::volumeCdf(double d) const {
  if (d <= dMin_) return 0;
  if (d >= dMax_) return 1;
  return (std::pow(d / dMax_, n_) - std::pow(dMin_ / dMax_, n_)) / modelledFraction();
}

double FullerGrading::meanGrainVolume() const {
  // E[d^3] = q d_min^q (d_max^(3-q) - d_min^(3-q)) / ((3-q)(1 - (d_min/d_max)^q)).
  const double e3 = q_ * std::pow(dMin_, q_) * (std::pow(dMax_, 3 - q_) - std::pow(dMin_, 3 - q_)) /
                    ((3 - q_) * (1 - std::pow(dMin_ / dMax_, q_)));
  return std::acos(-1.0) / 6 * e3;
}

double FullerGrading::grainVolume(double d) { return std::acos(-1.0) / 6 * d * d * d; }

void FullerGrading::sortLargestFirst(std::vector<double>& d) { std::sort(d.begin(), d.end(), std::greater<double>()); }

}  // namespace mesofrac::core
