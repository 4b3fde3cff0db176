#include "mesofrac/identify/identification.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/fracture_analysis.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/run/fracture_run.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "mesofrac/study/root_input.hpp"
#include "mesofrac/study/run_summary.hpp"
#include "mesofrac/study/study_plan.hpp"

namespace mesofrac::identify {

namespace {

constexpr double kFailedRunObjective = 10;

nlopt::algorithm algorithmOf(Optimizer o) {
  switch (o) {
    case Optimizer::Subplex: return nlopt::LN_SBPLX;
    case Optimizer::Bobyqa: return nlopt::LN_BOBYQA;
    case Optimizer::Cobyla: return nlopt::LN_COBYLA;
    case Optimizer::NelderMead: break;
  }
  return nlopt::LN_NELDERMEAD;
}

std::string stopText(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "objective reached";
    case nlopt::FTOL_REACHED: return "the objective changed less than its tolerance";
    case nlopt::XTOL_REACHED: return "the parameters changed less than Relative Tolerance";
    case nlopt::MAXEVAL_REACHED: return "Maximum Evaluations reached";
    case nlopt::MAXTIME_REACHED: return "time limit";
    default: return "NLopt result " + std::to_string(static_cast<int>(r));
  }
}

bool isRoot(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r == 0;
}

// The evaluations so far as CSV (rank 0), rewritten whole after each.
void writeEvaluations(const std::string& file, const IdentificationResult& r) {
  io::AtomicOutput out({file});
  {
    std::ofstream csv(out.temporaryName(0));
    csv << "evaluation";
    for (const std::string& n : r.names) csv << "," << n;
    csv << ",objective";
    if (!r.evaluations.empty())
      for (const ModelledMean& m : r.evaluations.front().means)
        csv << "," << m.geometry << " mean_peak_load," << m.geometry << " mean_area," << m.geometry << " completed";
    csv << "\n";
    char b[40];
    for (std::size_t e = 0; e < r.evaluations.size(); ++e) {
      const Evaluation& ev = r.evaluations[e];
      csv << e;
      for (double x : ev.parameters) {
        std::snprintf(b, sizeof b, "%.10g", x);
        csv << "," << b;
      }
      std::snprintf(b, sizeof b, "%.8g", ev.objective);
      csv << "," << b;
      for (const ModelledMean& m : ev.means) {
        std::snprintf(b, sizeof b, "%.10g,%.10g", m.peakLoad, m.area);
        csv << "," << b << "," << m.completed;
      }
      csv << "\n";
    }
    io::closeChecked(csv, out.temporaryName(0));
  }
  out.commit();
}

}  // namespace

double largestRelativeDifference(const std::vector<ModelledMean>& modelled, const std::vector<MeasuredMean>& measured) {
  double worst = 0;
  for (const ModelledMean& m : modelled) {
    if (m.completed < m.runs || m.runs == 0) return kFailedRunObjective;
    const auto it = std::find_if(measured.begin(), measured.end(), [&](const MeasuredMean& x) { return x.geometry == m.geometry; });
    if (it == measured.end()) continue;
    worst = std::max({worst, std::fabs(m.peakLoad / it->peakLoad - 1), std::fabs(m.area / it->area - 1)});
  }
  return worst;
}

IdentificationResult identify(const IdentificationSpec& spec, const std::vector<std::string>& names, const std::vector<double>& start,
                              const std::vector<MeasuredMean>& measured, const EnsembleFunction& evaluate, std::ostream* log,
                              const EvaluationObserver& evaluated) {
  IdentificationResult result;
  result.names = names;
  result.start = start;
  const std::size_t n = start.size();
  // On log(x / x0): the parameters' scales differ by orders of magnitude (Pa against J/m^2).
  struct Context {
    std::function<double(const std::vector<double>&)> f;
  } context;
  context.f = [&](const std::vector<double>& z) {
    Evaluation e;
    for (std::size_t i = 0; i < n; ++i) e.parameters.push_back(start[i] * std::exp(z[i]));
    e.means = evaluate(e.parameters);
    e.objective = largestRelativeDifference(e.means, measured);
    result.evaluations.push_back(e);
    if (log) {
      std::ostringstream line;
      line.precision(6);
      line << "identify: evaluation " << result.evaluations.size() << ":";
      for (std::size_t i = 0; i < n; ++i) line << " " << names[i] << " " << e.parameters[i];
      line << "; largest relative difference " << e.objective;
      *log << line.str() << "\n" << std::flush;
    }
    if (evaluated) evaluated(result);
    return e.objective;
  };
  nlopt::opt opt(algorithmOf(spec.optimizer), static_cast<unsigned>(n));
  const double bound = std::log(spec.boundsFactor);
  opt.set_lower_bounds(std::vector<double>(n, -bound));
  opt.set_upper_bounds(std::vector<double>(n, bound));
  opt.set_initial_step(std::vector<double>(n, std::min(0.1, 0.5 * bound)));
  opt.set_xtol_rel(0);
  opt.set_xtol_abs(spec.relativeTolerance);  // on log x: a relative change of x
  opt.set_maxeval(spec.maximumEvaluations);
  opt.set_stopval(0);
  opt.set_min_objective(
      [](const std::vector<double>& z, std::vector<double>&, void* data) { return static_cast<Context*>(data)->f(z); }, &context);
  std::vector<double> z(n, 0.0);
  double best = 0;
  nlopt::result status = nlopt::FAILURE;
  try {
    status = opt.optimize(z, best);
    result.stopReason = stopText(status);
  } catch (const nlopt::roundoff_limited&) {
    result.stopReason = "roundoff-limited";
  }
  // The best evaluation (NLopt's final point is one of them).
  const auto it = std::min_element(result.evaluations.begin(), result.evaluations.end(),
                                   [](const Evaluation& a, const Evaluation& b) { return a.objective < b.objective; });
  if (it != result.evaluations.end()) {
    result.best = it->parameters;
    result.bestObjective = it->objective;
  }
  return result;
}

IdentificationResult runIdentification(const IdentificationSpec& spec, MPI_Comm comm, std::ostream& log) {
  const std::vector<MeasuredMean> measured =
      parseMeasuredMeans(study::readInputText(spec.measuredFile, "mesofrac/Identify/Measured File", comm), spec.measuredFile);
  for (const std::string& g : spec.ensemble.geometries)
    if (std::none_of(measured.begin(), measured.end(), [&](const MeasuredMean& m) { return m.geometry == g; }))
      throw input::InputError("mesofrac/Identify/Geometries", "'" + g + "'", "a geometry with a row in the measured file '" + spec.measuredFile + "'");
  const study::StudyPlan plan = study::planStudy(spec.ensemble, comm);
  std::vector<double> start;
  for (const std::string& name : spec.parameters) start.push_back(plan.items.front().input.sublist("Material").get<double>(name));
  for (const study::StudyItem& item : plan.items)
    for (std::size_t i = 0; i < spec.parameters.size(); ++i)
      if (item.input.sublist("Material").get<double>(spec.parameters[i]) != start[i])
        throw input::InputError("mesofrac/Identify/Geometries", "'" + item.geometry + "'",
                                "inputs that start from the same Material/" + spec.parameters[i] + " (the first has " +
                                    input::numberText(start[i]) + ")");
  const bool root = isRoot(comm);

  const EnsembleFunction evaluate = [&](const std::vector<double>& parameters) {
    std::vector<ModelledMean> means;
    for (const std::string& g : spec.ensemble.geometries) means.push_back({g, 0, 0, 0, 0});
    for (const study::StudyItem& item : plan.items) {
      Teuchos::ParameterList effective = item.input;
      for (std::size_t i = 0; i < parameters.size(); ++i) effective.sublist("Material").set(spec.parameters[i], parameters[i]);
      ModelledMean& m = *std::find_if(means.begin(), means.end(), [&](const ModelledMean& x) { return x.geometry == item.geometry; });
      ++m.runs;
      try {
        const run::RunInput input = run::runInputFromParameters(effective);
        core::MesoStructure band;
        run::RunOptions o;
        o.modelBuilt = [&band](const coupling::FractureAnalysis& a) { band = a.band(); };
        const coupling::FractureRunResult r = run::runFracture(effective, input, comm, o);
        if (r.status != coupling::RunStatus::Completed) continue;
        const study::RunSummary s = study::summarize(r, band, input.settings, spec.ensemble.summary);
        m.peakLoad += s.peakLoad;
        m.area += s.area;
        ++m.completed;
      } catch (const std::exception& e) {
        if (root) log << "identify: " << item.name << " failed: " << e.what() << "\n";
      }
    }
    for (ModelledMean& m : means)
      if (m.completed > 0) {
        m.peakLoad /= m.completed;
        m.area /= m.completed;
      }
    return means;
  };
  return identify(spec, spec.parameters, start, measured, evaluate, root ? &log : nullptr, [&](const IdentificationResult& soFar) {
    if (root) writeEvaluations(spec.outputFile, soFar);
  });
}

}  // namespace mesofrac::identify
