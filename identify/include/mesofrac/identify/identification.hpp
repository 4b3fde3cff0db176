#pragma once
// Identification of material parameters from measured means (EVSB 2015 section 3.1): the parameters
// minimize the largest relative difference between the modelled and measured mean peak load and mean
// area under load-CMOD over the chosen geometries (Eq. 8), found by a derivative-free optimizer of
// NLopt on their logarithms. Each evaluation runs the ensemble (every geometry and grain seed)
// in-process through run::runFracture on all ranks.
#include <mpi.h>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "mesofrac/identify/identification_parameters.hpp"
#include "mesofrac/identify/measured_means.hpp"

namespace mesofrac::identify {

/// The modelled means of one geometry in one evaluation.
struct ModelledMean {
  std::string geometry;
  double peakLoad = 0, area = 0;
  int runs = 0, completed = 0;
};

/// Eq. 8: max over geometries of max(|P/P_m - 1|, |A/A_m - 1|); 10 when a run did not complete (the
/// optimizer is kept away from parameters the model cannot follow).
double largestRelativeDifference(const std::vector<ModelledMean>& modelled, const std::vector<MeasuredMean>& measured);

struct Evaluation {
  std::vector<double> parameters;
  double objective = 0;
  std::vector<ModelledMean> means;
};

struct IdentificationResult {
  std::vector<std::string> names;
  std::vector<double> start, best;
  double bestObjective = 0;
  std::vector<Evaluation> evaluations;
  std::string stopReason;  // NLopt's
};

/// Runs one ensemble for given parameter values (an evaluation).
using EnsembleFunction = std::function<std::vector<ModelledMean>(const std::vector<double>& parameters)>;

/// Told the result so far after each evaluation (its evaluations list ends with the new one).
using EvaluationObserver = std::function<void(const IdentificationResult& soFar)>;

/// The optimizer on `evaluate` from `start` (collective when evaluate is). Progress to `log`.
IdentificationResult identify(const IdentificationSpec& spec, const std::vector<std::string>& names, const std::vector<double>& start,
                              const std::vector<MeasuredMean>& measured, const EnsembleFunction& evaluate, std::ostream* log,
                              const EvaluationObserver& evaluated = {});

/// Plans the ensemble (study::planStudy: files read on rank 0, bad input refused before any run),
/// reads the measured file, checks that it names every geometry, and identifies; writes the CSV of
/// the evaluations (rank 0) after each one. input::InputError for bad input.
IdentificationResult runIdentification(const IdentificationSpec& spec, MPI_Comm comm, std::ostream& log);

}  // namespace mesofrac::identify
