#include "mesofrac/study/run_summary.hpp"

#include <algorithm>
#include <cmath>

namespace mesofrac::study {

namespace {

// Dissipation profile (EVSB 2015 Eq. 10 as doc/model.md reads it): the dissipated energy of the
// contacts in strips of binHeight upwards from the notch tip y = a0, over b and the strip height
// (the contacts beside the notch, y < a0, are left out).
std::vector<double> profile(const std::vector<double>& dissipated, const core::MesoStructure& band, double thickness,
                            double notchDepth, double binHeight, std::size_t bins) {
  std::vector<double> g(bins, 0.0);
  for (std::size_t k = 0; k < band.facets.size() && k < dissipated.size(); ++k) {
    const double above = band.facets[k].centroid[1] - notchDepth;
    if (above < 0) continue;
    const auto bin = static_cast<std::size_t>(std::min(std::floor(above / binHeight), static_cast<double>(bins - 1)));
    g[bin] += dissipated[k];
  }
  for (double& v : g) v /= thickness * binHeight;
  return g;
}

// Energy-weighted x of the contacts below `height`; 0 when they dissipated nothing.
double crackPosition(const std::vector<double>& dissipated, const core::MesoStructure& band, double height) {
  double energy = 0, moment = 0;
  for (std::size_t k = 0; k < band.facets.size() && k < dissipated.size(); ++k) {
    if (band.facets[k].centroid[1] >= height) continue;
    energy += dissipated[k];
    moment += dissipated[k] * band.facets[k].centroid[0];
  }
  return energy > 0 ? moment / energy : 0.0;
}

// The path integral of the load over the opening, from the start until the opening first reaches
// `end` (the last segment cut there); the opening it reached.
std::pair<double, double> areaUnderCurve(const std::vector<coupling::HistoryRow>& history, double end) {
  double area = 0;
  for (std::size_t i = 1; i < history.size(); ++i) {
    const double w0 = openingOf(history[i - 1]), w1 = openingOf(history[i]);
    const double p0 = history[i - 1].load, p1 = history[i].load;
    if (w1 >= end && w0 < end) {
      const double t = (end - w0) / (w1 - w0);
      area += 0.5 * (p0 + (p0 + t * (p1 - p0))) * (end - w0);
      return {area, end};
    }
    area += 0.5 * (p0 + p1) * (w1 - w0);
  }
  return {area, history.empty() ? 0.0 : openingOf(history.back())};
}

}  // namespace

bool entersStatistics(const RunSummary& s) {
  return s.status == "completed" || (s.status == "stopped" && s.peakLoad > 0 && s.endLoad <= 0.9 * s.peakLoad);
}

double openingOf(const coupling::HistoryRow& row) {
  if (row.gauges.empty()) return row.cmod;
  return *std::max_element(row.gauges.begin(), row.gauges.end());
}

RunSummary summarize(const coupling::FractureRunResult& result, const core::MesoStructure& band,
                     const coupling::FractureRunSettings& settings, const SummaryOptions& options) {
  const core::Specimen& sp = settings.specimen;
  RunSummary s;
  s.status = result.status == coupling::RunStatus::Completed ? "completed" : "stopped";
  s.reason = result.reason;
  s.steps = result.history.empty() ? 0 : result.history.back().step;
  // A resumed run's history carries on the clock of its checkpoint: the time of the whole run (less the
  // steps redone after the checkpoint), not of its last part only.
  s.seconds = result.setupSeconds + result.runSeconds;
  if (!result.history.empty()) s.seconds = std::max(s.seconds, result.history.back().seconds);
  s.dofs = result.dofs;
  s.depth = sp.depth;
  s.thickness = sp.thickness;
  s.span = sp.span;
  s.notchDepth = sp.notchDepth;

  const auto& h = result.history;
  std::size_t peak = 0;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i].load > h[peak].load) peak = i;
  if (!h.empty()) {
    s.peakStep = h[peak].step;
    s.peakLoad = h[peak].load;
    s.peakOpening = openingOf(h[peak]);
    s.dissipatedEnergy = h.back().dissipatedEnergy;
    s.endLoad = h.back().load;
  }
  s.nominalStrength = sp.nominalStress(s.peakLoad);
  std::tie(s.area, s.areaEnd) = areaUnderCurve(h, options.areaOpening);

  const std::size_t bins = static_cast<std::size_t>(std::max(1.0, std::ceil((sp.depth - sp.notchDepth) / options.profileBinHeight - 1e-9)));
  for (std::size_t b = 0; b < bins; ++b) s.profileHeights.push_back((b + 0.5) * options.profileBinHeight);
  if (!result.states.empty()) {
    const coupling::SavedState& last = result.states.back();
    s.profileAtEnd = profile(last.dissipated, band, sp.thickness, sp.notchDepth, options.profileBinHeight, bins);
    s.crackPosition = crackPosition(last.dissipated, band, sp.notchDepth + 0.1 * sp.depth);
    for (std::size_t k = 0; k < band.facets.size() && k < last.dissipated.size(); ++k) {
      if (band.facets[k].centroid[1] >= options.bottomHeight) continue;
      const bool inside = std::fabs(band.facets[k].centroid[0] - s.crackPosition) <= options.crackBandHalfWidth;
      (inside ? s.energyInside : s.energyOutside) += last.dissipated[k];
    }
    if (!h.empty())
      for (const auto& state : result.states)
        if (state.step == h[peak].step) {
          s.profileAtPeak = profile(state.dissipated, band, sp.thickness, sp.notchDepth, options.profileBinHeight, bins);
          s.peakStateStep = state.step;
        }
  }
  s.crackOutsideNotch = sp.notchDepth > 0 && std::fabs(s.crackPosition) > settings.mesoStructure.dMax;
  s.crackOutsideGauges = settings.loading.control == coupling::RunControl::Gauge &&
                         std::fabs(s.crackPosition) > 0.5 * settings.loading.gaugeCount * settings.loading.gaugeLength;

  // Evenly spaced rows and the peak's.
  std::vector<std::size_t> rows;
  const std::size_t n = h.size();
  const std::size_t want = std::max<std::size_t>(2, options.curvePoints);
  if (n <= want) {
    for (std::size_t i = 0; i < n; ++i) rows.push_back(i);
  } else {
    for (std::size_t j = 0; j < want; ++j) rows.push_back(static_cast<std::size_t>(std::llround(double(j) * (n - 1) / (want - 1))));
    rows.push_back(peak);
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  }
  for (std::size_t i : rows) {
    s.curveOpening.push_back(openingOf(h[i]));
    s.curveNominalStress.push_back(sp.nominalStress(h[i].load));
  }
  return s;
}

}  // namespace mesofrac::study
