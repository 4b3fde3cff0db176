#pragma once
// A uniform background grid of point indices for fixed-radius neighbour queries: a query with
// radius <= the cell size only visits the 27 cells around the point.
#include <vector>

#include "mesofrac/core/box.hpp"

namespace mesofrac::core {

class NeighbourGrid {
 public:
  NeighbourGrid(const Box& box, double cellSize);

  void insert(int index, const Vec3& p);
  /// Calls visit(index) for every stored index whose cell neighbours the cell of p.
  template <class Visit>
  void forEachNear(const Vec3& p, Visit&& visit) const {
    const auto c = cellOf(p);
    for (int k = std::max(0, c[2] - 1); k <= std::min(n_[2] - 1, c[2] + 1); ++k)
      for (int j = std::max(0, c[1] - 1); j <= std::min(n_[1] - 1, c[1] + 1); ++j)
        for (int i = std::max(0, c[0] - 1); i <= std::min(n_[0] - 1, c[0] + 1); ++i)
          for (int index : cells_[static_cast<std::size_t>(i + n_[0] * (j + n_[1] * k))]) visit(index);
  }
  double cellSize() const { return size_; }

 private:
  std::array<int, 3> cellOf(const Vec3& p) const;
  Box box_;
  double size_;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::vector<int>> cells_;
};

}  // namespace mesofrac::core
