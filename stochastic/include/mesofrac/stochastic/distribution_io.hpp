#pragma once
// Saving and restoring a marginal distribution (its type and defining parameters) in HDF5.
#include <memory>
#include <string>

#include "mesofrac/stochastic/distribution.hpp"

namespace mesofrac::io {
class Hdf5File;
}

namespace mesofrac::stochastic {

void saveDistribution(io::Hdf5File& file, const std::string& group, const Distribution& distribution);
std::unique_ptr<Distribution> loadDistribution(const io::Hdf5File& file, const std::string& group);

}  // namespace mesofrac::stochastic
