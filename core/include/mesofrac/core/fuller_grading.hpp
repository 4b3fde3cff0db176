#pragma once
// The Fuller grading curve F(d) = (d/d_max)^n (volume fraction passing, n = 1/2), truncated at
// d_min: only grains with d >= d_min are modelled, the finer material is matrix. Diameters are
// drawn from the number density that this volume grading implies (doc/model.md 1.1):
//   f(d) = q d_min^q / (d^(q+1) [1 - (d_min/d_max)^q]),  q = 3 - n.
#include <cstdint>
#include <vector>

namespace mesofrac::core {

class FullerGrading {
 public:
  /// Throws std::invalid_argument unless 0 < d_min < d_max and 0 < n < 3.
  FullerGrading(double dMin, double dMax, double exponent = 0.5);

  double dMin() const { return dMin_; }
  double dMax() const { return dMax_; }
  /// Volume fraction of all aggregate that the modelled range [d_min, d_max] holds: 1 - (d_min/d_max)^n.
  double modelledFraction() const;
  /// Number cdf of a modelled grain diameter, and its inverse.
  double numberCdf(double d) const;
  double diameterAtNumberProbability(double p) const;
  /// Volume cdf within [d_min, d_max]: the fraction of modelled grain volume in grains smaller than d.
  double volumeCdf(double d) const;
  /// Expected volume of one modelled grain.
  double meanGrainVolume() const;

  /// Diameters drawn (from the uniform numbers `uniforms` supplies) until their total volume
  /// reaches `targetVolume`; the last one is dropped if it overshoots. Sorted largest first.
  template <class UniformSource>
  std::vector<double> drawDiameters(double targetVolume, UniformSource&& uniforms) const {
    std::vector<double> d;
    double volume = 0;
    while (true) {
      const double x = diameterAtNumberProbability(uniforms());
      const double v = grainVolume(x);
      if (volume + v > targetVolume) break;
      volume += v;
      d.push_back(x);
    }
    sortLargestFirst(d);
    return d;
  }

  static double grainVolume(double d);

 private:
  static void sortLargestFirst(std::vector<double>& d);
  double dMin_, dMax_, n_, q_;
};

}  // namespace mesofrac::core
