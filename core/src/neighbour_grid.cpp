#include "mesofrac/core/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace mesofrac::core {

NeighbourGrid::NeighbourGrid(const Box& box, double cellSize) : box_(box), size_(cellSize) {
  // Cap the number of cells (a tiny cell size on a large box would waste memory).
  std::size_t total = 1;
  for (std::size_t d = 0; d < 3; ++d) {
    n_[d] = std::max(1, static_cast<int>(std::floor(box.extent(static_cast<int>(d)) / cellSize)));
    n_[d] = std::min(n_[d], 2048);
    total *= static_cast<std::size_t>(n_[d]);
  }
  cells_.resize(total);
}

std::array<int, 3> NeighbourGrid::cellOf(const Vec3& p) const {
  std::array<int, 3> c{};
  for (std::size_t d = 0; d < 3; ++d) {
    const double cell = box_.extent(static_cast<int>(d)) / n_[d];
    c[d] = std::min(n_[d] - 1, std::max(0, static_cast<int>(std::floor((p[d] - box_.lo[d]) / cell))));
  }
  return c;
}

void NeighbourGrid::insert(int index, const Vec3& p) {
  const auto c = cellOf(p);
  cells_[static_cast<std::size_t>(c[0] + n_[0] * (c[1] + n_[1] * c[2]))].push_back(index);
}

}  // namespace mesofrac::core
