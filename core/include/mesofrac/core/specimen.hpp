#pragma once
// Specimen geometry in the beam frame (doc/model.md): x along the span with x = 0 at mid-span, y up
// with y = 0 at the bottom face, z through the thickness, 0 <= z <= b. SI units (m).
//  - Prism: the box [-L/2, L/2] x [0, D] x [0, b], all of it discrete.
//  - Three-point-bend beam: span S, overhang beyond each support, supports at (+-S/2, 0), load at
//    (0, D), notch in the plane x = 0 for 0 <= y <= a0 (width w_n, 0 allowed); the discrete band
//    |x| <= w/2 is the meso-scale model, the rest becomes finite elements.
#include <string>

#include "mesofrac/core/box.hpp"

namespace mesofrac::core {

struct Specimen {
  enum class Kind { Prism, ThreePointBendBeam } kind = Kind::ThreePointBendBeam;
  double depth = 0.093;       // D
  double thickness = 0.040;   // b
  double span = 0.202368;     // S (beam; the Hoover series: 2.176 D)
  double overhang = 0.01;     // beyond each support (beam)
  double length = 0.1;        // L (prism)
  double notchDepth = 0;      // a0 (beam)
  double notchWidth = 0;      // w_n (beam)
  double bandWidth = 0.186;   // w of the discrete band (beam)

  /// Total length along x: S + 2 overhang (beam) or L (prism).
  double totalLength() const { return kind == Kind::Prism ? length : span + 2 * overhang; }
  /// The whole specimen.
  Box outerBox() const;
  /// The part modelled by the discrete model (the band, or the whole prism).
  Box discreteBox() const;
  bool hasNotch() const { return kind == Kind::ThreePointBendBeam && notchDepth > 0; }
  /// Nominal stress sigma_N = 3 P S / (2 b D^2) for a load P (beam).
  double nominalStress(double load) const { return 3 * load * span / (2 * thickness * depth * depth); }
};

/// A Hoover et al. (2013) beam of EVSB 2015 by its name, as examples/hoover (tools/make-hoover-examples.py):
/// size letter A-D (D = 500, 215, 93, 40 mm), notch letter a-e (a0 / D = 0.3, 0.15, 0.075, 0.025, 0);
/// b = 40 mm, S = 2.176 D, overhang 0.112 D, discrete band min(length, max(80 mm, D / 2)).
/// Throws std::invalid_argument for any other name.
Specimen hooverBeam(const std::string& name);

/// Checks sizes and their consistency; throws std::invalid_argument whose message starts with
/// the name of the offending quantity ("notch depth", "band width", ...).
void validateSpecimen(const Specimen& specimen);

}  // namespace mesofrac::core
