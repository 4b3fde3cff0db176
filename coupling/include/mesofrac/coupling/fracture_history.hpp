#pragma once
// What a fracture run produces: the history of every accepted step, the saved states (damage and
// dissipated energy per contact, displacements per particle), the status and solver statistics;
// and what it needs to continue after a stop (FractureCheckpoint). Plain data: the result file
// (mesofrac/run/result_file.hpp) and checkpoint file write and read them.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"
#include "mesofrac/coupling/step_size_rule.hpp"

namespace mesofrac::coupling {

struct HistoryRow {
  int step = 0;
  double control = 0, load = 0, cmod = 0, deflection = 0;  // control in m or N, load N, openings m
  int iterations = 0, linearIterations = 0, cutbacks = 0;
  int factorizations = 0;  // numeric factorizations in the step, failed attempts included
  double residual = 0, externalWork = 0, elasticEnergy = 0, dissipatedEnergy = 0, seconds = 0;
  std::vector<double> gauges;  // Gauge control: the opening of every gauge, m (empty otherwise)
  int activeGauge = -1;        // Gauge control: the gauge that controlled the step
  bool dissipationControl = false;  // the step prescribed its dissipated energy
};

struct SavedState {
  int step = 0;
  double load = 0, cmod = 0;
  std::vector<double> displacements;  // 6 per particle of the band
  std::vector<double> damage;         // per contact
  std::vector<double> dissipated;     // per contact, J (area x energy per area)
  // Interface Contacts: Elastic: the contacts strained past a damage of 0.9 under their law, and the
  // share of the energy they would have dissipated under it (of that plus the dissipated energy);
  // -1 for a state restored from a checkpoint written before they were evaluated.
  std::int64_t heldInterfaceContacts = 0;
  double heldInterfaceShare = 0;
  double bandEdgeShare = 0;  // of the dissipated energy, within d_max/2 of the band's edges
};

/// Work of the linear solvers over a run (this process's run: a resumed run counts from its resumption).
struct SolverStatistics {
  long long factorizations = 0, krylovIterations = 0;
  double factorizationSeconds = 0, krylovSeconds = 0;
  double factorizationCost = 0;      // a factorization weighed as this many Krylov iterations (Factor Reuse: Cost)
  long long unloadingResolves = 0;   // Newton directions solved again for the contacts they unload
  long long heldMechanisms = 0;      // nodes held along a local mechanism
};

enum class RunStatus { Running, Completed, Stopped };

struct FractureRunResult {
  std::vector<HistoryRow> history;  // step 0: the self-weight (or the unloaded beam)
  std::vector<SavedState> states;
  RunStatus status = RunStatus::Running;
  std::string reason;  // why it completed ("the load fell below 30 % of its maximum") or stopped
  double peakLoad = 0, peakSeconds = 0;
  double setupSeconds = 0, runSeconds = 0;
  long long dofs = 0;
  std::size_t particles = 0, contacts = 0, feNodes = 0, feElements = 0;
  std::vector<double> multipliers;  // H per contact (empty: 1)
  SolverStatistics solver;
  /// "completed: ...", "stopped: ..." or "running: ..." (the result file's status).
  std::string statusText() const;
};

/// Everything the path following needs to continue a run as if it had never stopped.
struct FractureCheckpoint {
  int step = 0;
  double peak = 0, peakSeconds = 0;
  StepSizeState stepSize;
  StepState state;
  Eigen::VectorXd displacements;               // system vector
  std::vector<Eigen::VectorXd> lastSolutions;  // K^-1 f_ref of the last iteration
  StepIncrement lastIncrement;                 // the energy release predictor
  std::vector<double> contactStates;           // FractureModel::packCommittedStates of every contact
  LinearSystem::ReusedFactors factors;         // CG+Cholesky, GMRES+Cholesky: the factors in use
};

}  // namespace mesofrac::coupling
