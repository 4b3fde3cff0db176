#pragma once
// A regular 3-D grid of nodes: origin, spacing and node count per axis (x fastest in storage).
#include <array>
#include <cstddef>

namespace mesofrac::stochastic {

struct RegularGrid {
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<int, 3> counts{1, 1, 1};

  std::size_t nodeCount() const {
    return static_cast<std::size_t>(counts[0]) * static_cast<std::size_t>(counts[1]) *
           static_cast<std::size_t>(counts[2]);
  }
  double coordinate(int axis, int index) const { return origin[static_cast<std::size_t>(axis)] + index * spacing[static_cast<std::size_t>(axis)]; }
  /// Coordinates of node n (n = i + nx (j + ny k)).
  std::array<double, 3> node(std::size_t n) const {
    const std::size_t nx = static_cast<std::size_t>(counts[0]), ny = static_cast<std::size_t>(counts[1]);
    return {coordinate(0, static_cast<int>(n % nx)), coordinate(1, static_cast<int>((n / nx) % ny)),
            coordinate(2, static_cast<int>(n / (nx * ny)))};
  }
};

}  // namespace mesofrac::stochastic
