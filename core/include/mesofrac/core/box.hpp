#pragma once
// An axis-aligned box [lo, hi] in the beam frame (m).
#include <array>

namespace mesofrac::core {

using Vec3 = std::array<double, 3>;

struct Box {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0, 0, 0};

  double extent(int d) const { return hi[static_cast<std::size_t>(d)] - lo[static_cast<std::size_t>(d)]; }
  double volume() const { return extent(0) * extent(1) * extent(2); }
  bool contains(const Vec3& p, double margin = 0) const {
    for (std::size_t d = 0; d < 3; ++d)
      if (p[d] < lo[d] + margin || p[d] > hi[d] - margin) return false;
    return true;
  }
};

}  // namespace mesofrac::core
