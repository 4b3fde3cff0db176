#pragma once
// A library of R realizations of a separable Gaussian field: the decomposition plus an (M x R)
// matrix of standard normal coefficients, drawn by LHS (with correlation control of the leading
// modes) or plain Monte Carlo. Stored in HDF5 with the grid, so the same realization can be
// evaluated later on any set of points (EVSB 2015 reuses 24 grid realizations for every beam).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "mesofrac/stochastic/correlation_annealing.hpp"
#include "mesofrac/stochastic/latin_hypercube.hpp"
#include "mesofrac/stochastic/separable_eole.hpp"

namespace mesofrac::io {
class Hdf5File;
}

namespace mesofrac::stochastic {

enum class CoefficientSampling { LatinHypercube, MonteCarlo };

struct FieldLibraryOptions {
  int realizations = 24;
  CoefficientSampling sampling = CoefficientSampling::LatinHypercube;
  StratumRule stratumRule = StratumRule::Mean;
  std::uint64_t seed = 1;
  /// How many leading modes (largest eigenvalues) get correlation control; -1 means
  /// min(M, R - 1): beyond R - 1 variables the spurious correlation has a floor
  /// (spuriousCorrelationFloor) that no reordering can beat. 0 disables annealing.
  int annealedModes = -1;
  AnnealingOptions annealing;
};

class FieldLibrary {
 public:
  /// Decomposes the field and draws the coefficients.
  static FieldLibrary generate(const SeparableFieldOptions& field, const FieldLibraryOptions& options);

  FieldLibrary(std::shared_ptr<const SeparableEoleDecomposition> decomposition, Eigen::MatrixXd coefficients,
               FieldLibraryOptions options, AnnealingReport annealing);

  const SeparableEoleDecomposition& decomposition() const { return *decomposition_; }
  std::shared_ptr<const SeparableEoleDecomposition> sharedDecomposition() const { return decomposition_; }
  /// M x R: column r holds the coefficients of realization r.
  const Eigen::MatrixXd& coefficients() const { return coefficients_; }
  int realizationCount() const { return static_cast<int>(coefficients_.cols()); }
  const FieldLibraryOptions& options() const { return options_; }
  const AnnealingReport& annealingReport() const { return annealing_; }
  int annealedModeCount() const;

  /// Writes the grid, the 1-D factors, the mode list and the coefficients under `group`.
  void save(io::Hdf5File& file, const std::string& group) const;
  /// Reads a library written by save(); evaluation afterwards is bit-identical.
  static FieldLibrary load(const io::Hdf5File& file, const std::string& group);

 private:
  std::shared_ptr<const SeparableEoleDecomposition> decomposition_;
  Eigen::MatrixXd coefficients_;
  FieldLibraryOptions options_;
  AnnealingReport annealing_;
};

}  // namespace mesofrac::stochastic
