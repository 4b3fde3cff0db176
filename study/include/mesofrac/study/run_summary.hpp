#pragma once
// What a study keeps of one fracture run (a few kB): strength, nominal strength, the area under
// load-opening, energies, the macro-crack's position, the dissipation profile g(y) at the peak
// and at the end, the energy inside and outside the crack band at the bottom (EVSB 2015 Figs. 6-11)
// and the sigma_N-opening curve downsampled. Computed from a run's result and its band.
#include <string>
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/fracture_history.hpp"
#include "mesofrac/coupling/fracture_run_settings.hpp"

namespace mesofrac::study {

/// How the summary measures (study settings).
struct SummaryOptions {
  double profileBinHeight = 0.01;     // m (EVSB 2015: strips of 2 tau = 10 mm)
  double areaOpening = 0.15e-3;       // m
  double crackBandHalfWidth = 0.015;  // m
  double bottomHeight = 0.02;         // m
  std::size_t curvePoints = 100;      // of the downsampled curve (the peak is always among them)
};

struct RunSummary {
  // Which run.
  std::string item, geometry;
  int seed = 0, library = -1, realization = -1;
  // How it went.
  std::string status;   // "completed", "stopped" or "failed" (the run could not start: bad input, an exception)
  std::string reason;
  int steps = 0;
  double seconds = 0;
  long long dofs = 0;
  // The specimen (m).
  double depth = 0, thickness = 0, span = 0, notchDepth = 0;
  // Strength.
  int peakStep = -1;
  double peakLoad = 0;         // N
  double endLoad = 0;          // the load of the last step, N
  double nominalStrength = 0;  // sigma_N = 3 P_max S / (2 b D^2), Pa
  double peakOpening = 0;      // the opening (CMOD, or the largest gauge under gauge control) at the peak, m
  double area = 0;             // under load-opening from 0 to areaOpening (or to the run's largest opening), N m
  double areaEnd = 0;          // the opening the area reached: areaOpening, or less when the run ended before
  double dissipatedEnergy = 0; // at the end, J
  // The macro-crack.
  double crackPosition = 0;    // energy-weighted x of the contacts below a0 + 0.1 D at the end, m
  bool crackOutsideNotch = false;  // notched: |crackPosition| > d_max
  bool crackOutsideGauges = false; // gauge control: |crackPosition| beyond the gauges' span
  double energyInside = 0, energyOutside = 0;  // J, of the contacts below bottomHeight, |x - crack| <= or > the half width
  // g(y): dissipated energy per thickness and height, J/m^2, in strips of profileBinHeight upwards
  // from the notch tip (the bottom for unnotched beams); contacts beside the notch left out.
  std::vector<double> profileHeights;  // strip centres, as the distance from the notch tip, m
  std::vector<double> profileAtPeak;   // of the state saved at the peak step (empty if none was saved there)
  std::vector<double> profileAtEnd;
  int peakStateStep = -1;
  // sigma_N against the opening, downsampled.
  std::vector<double> curveOpening, curveNominalStress;
};

/// The summary of a run that ended (completed or stopped). `band`: the run's meso-structure.
RunSummary summarize(const coupling::FractureRunResult& result, const core::MesoStructure& band,
                     const coupling::FractureRunSettings& settings, const SummaryOptions& options);

/// Whether a run enters the statistics: completed, or stopped past its peak (its last load at most
/// 90 % of the largest: the peak, and what came before, are behind it).
bool entersStatistics(const RunSummary& summary);

/// The opening a history row reports: the largest gauge under gauge control, else the CMOD.
double openingOf(const coupling::HistoryRow& row);

}  // namespace mesofrac::study
