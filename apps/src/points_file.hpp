#pragma once
// Evaluation points from a file: text ("x y z" or "x,y,z" per line, '#' comments) or HDF5
// (a dataset of shape (n, 3)). Coordinates in m.
#include <array>
#include <string>
#include <vector>

namespace mesofrac::app {

/// Throws input::InputError naming `keyPath` when the file cannot be read or holds bad data.
std::vector<std::array<double, 3>> readPointsFile(const std::string& fileName, const std::string& dataset,
                                                  const std::string& keyPath);

}  // namespace mesofrac::app
