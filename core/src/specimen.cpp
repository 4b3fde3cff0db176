#include "mesofrac/core/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mesofrac::core {

Box Specimen::outerBox() const {
  const double half = 0.5 * totalLength();
  return Box{{-half, 0, 0}, {half, depth, thickness}};
}

Box Specimen::discreteBox() const {
  if (kind == Kind::Prism) return outerBox();
  return Box{{-0.5 * bandWidth, 0, 0}, {0.5 * bandWidth, depth, thickness}};
}

Specimen hooverBeam(const std::string& name) {
  const std::string sizes = "ABCD", notches = "abcde";
  const double depths[] = {0.500, 0.215, 0.093, 0.040}, relativeNotches[] = {0.3, 0.15, 0.075, 0.025, 0.0};
  if (name.size() != 2 || sizes.find(name[0]) == std::string::npos || notches.find(name[1]) == std::string::npos)
    throw std::invalid_argument("Hoover beam '" + name + "': the name is a size letter A-D and a notch letter a-e, such as Ba");
  Specimen s;
  s.kind = Specimen::Kind::ThreePointBendBeam;
  s.depth = depths[sizes.find(name[0])];
  s.thickness = 0.04;
  s.span = 2.176 * s.depth;
  s.overhang = 0.112 * s.depth;
  s.notchDepth = relativeNotches[notches.find(name[1])] * s.depth;
  s.notchWidth = 0;
  s.bandWidth = std::min(s.totalLength(), std::max(0.08, s.depth / 2));
  return s;
}

namespace {
void require(bool ok, const std::string& what, double value, const std::string& rule) {
  if (ok) return;
  std::ostringstream s;
  s.precision(12);
  s << what << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}
bool positive(double x) { return x > 0 && std::isfinite(x); }
std::string text(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}
}  // namespace

void validateSpecimen(const Specimen& s) {
  require(positive(s.depth), "depth", s.depth, "must be > 0");
  require(positive(s.thickness), "thickness", s.thickness, "must be > 0");
  if (s.kind == Specimen::Kind::Prism) {
    require(positive(s.length), "length", s.length, "must be > 0");
    return;
  }
  require(positive(s.span), "span", s.span, "must be > 0");
  require(s.overhang >= 0 && std::isfinite(s.overhang), "overhang", s.overhang,
          "must be >= 0 (the supports at x = +-S/2 must lie on the beam)");
  require(s.notchDepth >= 0 && s.notchDepth < s.depth, "notch depth", s.notchDepth,
          "must be >= 0 and smaller than the depth " + text(s.depth));
  require(s.notchWidth >= 0 && std::isfinite(s.notchWidth), "notch width", s.notchWidth, "must be >= 0");
  require(positive(s.bandWidth), "band width", s.bandWidth, "must be > 0");
  require(s.bandWidth <= s.totalLength(), "band width", s.bandWidth,
          "must not exceed the beam length S + 2 overhang = " + text(s.totalLength()));
  require(s.notchWidth < s.bandWidth, "notch width", s.notchWidth,
          "must be smaller than the band width " + text(s.bandWidth));
}

}  // namespace mesofrac::core
