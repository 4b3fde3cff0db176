#include "progress_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "remaining_time.hpp"

namespace mesofrac::app {

namespace {

// How the step's tangent attempt ended, for the progress line ("" when it simply converged).
std::string stallNote(const coupling::StepOutcome& o) {
  if (o.secantFallback) return ", secant fallback";
  if (o.unloadingChecked) return ", stall rescue with unloading checks";
  if (o.stallRescued) return ", stall rescue";
  if (!o.stallAccepted) return "";
  char b[64];
  std::snprintf(b, sizeof b, ", stalled: accepted at %.3g", o.residual);
  return b;
}

const char* controlName(coupling::RunControl c) {
  using coupling::RunControl;
  return c == RunControl::Cmod ? "CMOD" : c == RunControl::Gauge ? "gauge" : c == RunControl::Load ? "load" : "displacement";
}

}  // namespace

std::string ProgressLog::duration(double seconds) {
  char b[32];
  if (seconds < 120) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(b, sizeof b, "%.1f min", seconds / 60);
  else std::snprintf(b, sizeof b, "%.1f h", seconds / 3600);
  return b;
}

void ProgressLog::started(const coupling::FractureRunResult& r) {
  if (!root_) return;
  const coupling::PathSettings& path = settings_.solver.path;
  out_ << "mesofrac run: " << r.particles << " particles, " << r.contacts << " contacts, " << r.feNodes << " FE nodes, "
       << r.feElements << " hex8, " << r.dofs << " DOFs on " << ranks_ << " rank(s); " << controlName(settings_.loading.control)
       << " control; NOX Newton, " << (path.stiffness == coupling::StiffnessKind::Tangent ? "tangent" : "secant")
       << (path.lineSearch == coupling::LineSearchKind::Backtrack ? ", backtracking line search" : ", full steps") << "; set-up "
       << duration(r.setupSeconds) << "\n";
  if (!r.multipliers.empty()) {
    double mean = 0;
    for (double h : r.multipliers) mean += h / static_cast<double>(r.multipliers.size());
    const auto [low, high] = std::minmax_element(r.multipliers.begin(), r.multipliers.end());
    out_ << "mesofrac run: random field: H mean " << mean << ", range [" << *low << ", " << *high << "]\n";
  }
  out_ << std::flush;
}

void ProgressLog::stepAccepted(const coupling::FractureRunResult& r, const coupling::StepReport& report) {
  const coupling::HistoryRow& h = r.history.back();
  if (!root_ || h.step == 0) return;
  std::string left = "left: ? (before the peak)";
  if (report.postPeak) {
    std::vector<LoadTime> loadTimes;
    loadTimes.reserve(r.history.size());
    for (const coupling::HistoryRow& row : r.history) loadTimes.push_back({row.seconds, row.load});
    const std::optional<double> seconds = remainingSeconds(loadTimes, r.peakLoad, r.peakSeconds, settings_.loading.stopFraction);
    left = seconds ? "left: ~" + duration(*seconds) : std::string("left: ? (just past the peak)");
  }
  const bool load = settings_.loading.control == coupling::RunControl::Load;
  char line[256];
  std::snprintf(line, sizeof line, "step %5d  %s %.5g mm  P %.5g N  its %d (lin %d%s%s%s)  %s  %s\n", h.step,
                load ? "CMOD" : controlName(settings_.loading.control), (load ? h.cmod : h.control) * 1e3, h.load, h.iterations,
                h.linearIterations, report.cutbacks ? (", " + std::to_string(report.cutbacks) + " cut-backs").c_str() : "",
                stallNote(report.outcome).c_str(), report.energyRelease ? ", energy release" : "", duration(h.seconds).c_str(),
                left.c_str());
  out_ << line << std::flush;
}

void ProgressLog::message(const std::string& line) {
  if (root_) out_ << "mesofrac run: " << line << "\n" << std::flush;
}

void ProgressLog::finished(const coupling::FractureRunResult& r) {
  if (!root_) return;
  const coupling::SolverStatistics& s = r.solver;
  out_ << "mesofrac run: " << r.statusText() << "; peak load " << r.peakLoad << " N; " << (r.history.empty() ? 0 : r.history.size() - 1)
       << " steps in " << duration(r.runSeconds) << "\n"
       << "mesofrac run: linear solver: " << s.factorizations << " factorizations in " << duration(s.factorizationSeconds) << ", "
       << s.krylovIterations << " Krylov iterations in " << duration(s.krylovSeconds);
  if (s.factorizationCost > 0) out_ << "; a factorization weighed as " << std::lround(s.factorizationCost) << " iterations";
  if (s.unloadingResolves > 0) out_ << "; " << s.unloadingResolves << " directions solved again for the contacts they unload";
  out_ << "\n" << std::flush;
}

}  // namespace mesofrac::app
