#include "mesofrac/stochastic/field_library.hpp"

#include <algorithm>
#include <stdexcept>

#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/stochastic/random_engine.hpp"

namespace mesofrac::stochastic {

namespace {
std::string axisGroup(const std::string& group, int d) { return group + "/axis_" + std::to_string(d); }

int resolvedAnnealedModes(const FieldLibraryOptions& o, std::size_t modes) {
  if (o.sampling != CoefficientSampling::LatinHypercube || o.realizations < 3) return 0;
  const int m = static_cast<int>(modes);
  const int wanted = o.annealedModes < 0 ? o.realizations - 1 : o.annealedModes;
  return std::min(wanted, m) >= 2 ? std::min(wanted, m) : 0;
}
}  // namespace

FieldLibrary::FieldLibrary(std::shared_ptr<const SeparableEoleDecomposition> decomposition, Eigen::MatrixXd coefficients,
                           FieldLibraryOptions options, AnnealingReport annealing)
    : decomposition_(std::move(decomposition)),
      coefficients_(std::move(coefficients)),
      options_(std::move(options)),
      annealing_(annealing) {
  if (static_cast<std::size_t>(coefficients_.rows()) != decomposition_->modeCount())
    throw std::invalid_argument("FieldLibrary: one coefficient row per mode is required");
}

int FieldLibrary::annealedModeCount() const { return resolvedAnnealedModes(options_, decomposition_->modeCount()); }

FieldLibrary FieldLibrary::generate(const SeparableFieldOptions& field, const FieldLibraryOptions& options) {
  if (options.realizations < 1)
    throw std::invalid_argument("field library: the number of realizations must be >= 1, got " +
                                std::to_string(options.realizations));
  auto decomposition = std::make_shared<const SeparableEoleDecomposition>(field);
  const auto modes = static_cast<int>(decomposition->modeCount());
  const int r = options.realizations;
  RandomEngine engine(RandomEngine::deriveSeed(options.seed, 0));
  const StandardNormalDistribution normal;

  // Design: one row per realization, one column per mode (mode order = decreasing eigenvalue).
  Eigen::MatrixXd design(r, modes);
  if (options.sampling == CoefficientSampling::MonteCarlo) {
    for (int k = 0; k < modes; ++k)
      for (int i = 0; i < r; ++i) design(i, k) = engine.standardNormal();
  } else {
    design = latinHypercubeSample({&normal}, r, modes, options.stratumRule, engine);
  }
  AnnealingReport report;
  const int annealed = resolvedAnnealedModes(options, decomposition->modeCount());
  if (annealed > 0) {
    AnnealingOptions a = options.annealing;
    a.seed = RandomEngine::deriveSeed(options.seed, 1);
    Eigen::MatrixXd leading = design.leftCols(annealed);
    report = annealCorrelation(leading, a);
    design.leftCols(annealed) = leading;
  }
  return FieldLibrary(std::move(decomposition), design.transpose(), options, report);
}

void FieldLibrary::save(io::Hdf5File& file, const std::string& group) const {
  const SeparableFieldOptions& o = decomposition_->options();
  file.writeDoubles(group + "/grid/origin", std::vector<double>(o.grid.origin.begin(), o.grid.origin.end()));
  file.writeDoubles(group + "/grid/spacing", std::vector<double>(o.grid.spacing.begin(), o.grid.spacing.end()));
  file.writeInt64s(group + "/grid/counts", std::vector<std::int64_t>(o.grid.counts.begin(), o.grid.counts.end()));
  file.writeDoubles(group + "/correlation_lengths",
                    std::vector<double>(o.correlationLengths.begin(), o.correlationLengths.end()));
  file.writeAttribute(group, "kernel", std::string("exp(-(dx/lx)^2 - (dy/ly)^2 - (dz/lz)^2)"));
  file.writeAttribute(group, "trace fraction requested", o.traceFraction);
  file.writeAttribute(group, "trace fraction retained", decomposition_->retainedTraceFraction());
  for (int d = 0; d < 3; ++d) {
    const AxisFactor& a = decomposition_->axis(d);
    file.writeDoubles(axisGroup(group, d) + "/eigenvalues",
                      std::vector<double>(a.eigenvalues.data(), a.eigenvalues.data() + a.eigenvalues.size()));
    // Row-major n_d x m_d.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> v = a.eigenvectors;
    file.writeDoubles(axisGroup(group, d) + "/eigenvectors", v.data(),
                      {static_cast<std::size_t>(v.rows()), static_cast<std::size_t>(v.cols())});
  }
  const auto& modes = decomposition_->modes();
  std::vector<std::int64_t> index;
  std::vector<double> eigenvalues;
  for (const auto& m : modes) {
    for (int t : m.axisIndex) index.push_back(t);
    eigenvalues.push_back(m.eigenvalue);
  }
  file.writeInt64s(group + "/modes/axis_index", index.data(), {modes.size(), 3});
  file.writeDoubles(group + "/modes/eigenvalues", eigenvalues);
  // Realization-major R x M, so a realization is one contiguous row.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xi = coefficients_.transpose();
  file.writeDoubles(group + "/coefficients", xi.data(),
                    {static_cast<std::size_t>(xi.rows()), static_cast<std::size_t>(xi.cols())});
  file.writeAttribute(group + "/coefficients", "sampling",
                      std::string(options_.sampling == CoefficientSampling::MonteCarlo
                                      ? "Monte Carlo"
                                      : "LHS-" + stratumRuleName(options_.stratumRule)));
  file.writeAttribute(group + "/coefficients", "seed", static_cast<std::int64_t>(options_.seed));
  file.writeAttribute(group + "/coefficients", "annealed modes", static_cast<std::int64_t>(annealedModeCount()));
  file.writeAttribute(group + "/coefficients", "annealing rms before", annealing_.before.rms);
  file.writeAttribute(group + "/coefficients", "annealing rms after", annealing_.after.rms);
  file.writeAttribute(group + "/coefficients", "annealing max after", annealing_.after.max);
}

FieldLibrary FieldLibrary::load(const io::Hdf5File& file, const std::string& group) {
  SeparableFieldOptions o;
  const auto origin = file.readDoubles(group + "/grid/origin");
  const auto spacing = file.readDoubles(group + "/grid/spacing");
  const auto counts = file.readInt64s(group + "/grid/counts");
  const auto lengths = file.readDoubles(group + "/correlation_lengths");
  if (origin.size() != 3 || spacing.size() != 3 || counts.size() != 3 || lengths.size() != 3)
    throw std::runtime_error("field library in '" + file.fileName() + "': grid datasets must have 3 entries");
  for (std::size_t d = 0; d < 3; ++d)
    if (counts[d] < 1 || counts[d] > 100000)
      throw std::runtime_error("field library in '" + file.fileName() + "': grid counts must be in [1, 100000]");
  for (std::size_t d = 0; d < 3; ++d) {
    o.grid.origin[d] = origin[d];
    o.grid.spacing[d] = spacing[d];
    o.grid.counts[d] = static_cast<int>(counts[d]);
    o.correlationLengths[d] = lengths[d];
  }
  o.traceFraction = file.readDoubleAttribute(group, "trace fraction requested");
  std::array<AxisFactor, 3> axes;
  for (int d = 0; d < 3; ++d) {
    AxisFactor& a = axes[static_cast<std::size_t>(d)];
    const auto lambda = file.readDoubles(axisGroup(group, d) + "/eigenvalues");
    std::vector<std::size_t> dims;
    const auto v = file.readDoubles(axisGroup(group, d) + "/eigenvectors", &dims);
    if (dims.size() != 2 || dims[0] != static_cast<std::size_t>(counts[static_cast<std::size_t>(d)]) || dims[1] != lambda.size())
      throw std::runtime_error("field library in '" + file.fileName() + "': the eigenvectors of axis " + std::to_string(d) +
                               " do not match its grid and eigenvalues");
    a.eigenvalues = Eigen::Map<const Eigen::VectorXd>(lambda.data(), static_cast<Eigen::Index>(lambda.size()));
    a.eigenvectors = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        v.data(), static_cast<Eigen::Index>(dims.at(0)), static_cast<Eigen::Index>(dims.at(1)));
    a.correlationLength = o.correlationLengths[static_cast<std::size_t>(d)];
    a.degenerate = o.grid.counts[static_cast<std::size_t>(d)] == 1;
    a.coordinates.resize(o.grid.counts[static_cast<std::size_t>(d)]);
    for (int i = 0; i < o.grid.counts[static_cast<std::size_t>(d)]; ++i) a.coordinates[i] = o.grid.coordinate(d, i);
  }
  const auto index = file.readInt64s(group + "/modes/axis_index");
  const auto eigenvalues = file.readDoubles(group + "/modes/eigenvalues");
  std::vector<FieldMode> modes(eigenvalues.size());
  for (std::size_t k = 0; k < modes.size(); ++k) {
    modes[k].eigenvalue = eigenvalues[k];
    for (std::size_t t = 0; t < 3; ++t) {
      modes[k].axisIndex[t] = static_cast<int>(index.at(3 * k + t));
      if (modes[k].axisIndex[t] < 0 || modes[k].axisIndex[t] >= axes[t].eigenvalues.size())
        throw std::runtime_error("field library in '" + file.fileName() + "': mode " + std::to_string(k) + " names an axis mode it lacks");
    }
  }
  auto decomposition = std::make_shared<const SeparableEoleDecomposition>(o, std::move(axes), std::move(modes));
  std::vector<std::size_t> dims;
  const auto xi = file.readDoubles(group + "/coefficients", &dims);
  if (dims.size() != 2) throw std::runtime_error("field library in '" + file.fileName() + "': the coefficients are not a matrix");
  Eigen::MatrixXd coefficients = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                                     xi.data(), static_cast<Eigen::Index>(dims.at(0)),
                                     static_cast<Eigen::Index>(dims.at(1)))
                                     .transpose();
  FieldLibraryOptions options;
  options.realizations = static_cast<int>(coefficients.cols());
  options.seed = static_cast<std::uint64_t>(file.readInt64Attribute(group + "/coefficients", "seed"));
  const std::string sampling = file.readStringAttribute(group + "/coefficients", "sampling");
  options.sampling = sampling == "Monte Carlo" ? CoefficientSampling::MonteCarlo : CoefficientSampling::LatinHypercube;
  if (options.sampling == CoefficientSampling::LatinHypercube) options.stratumRule = stratumRuleFromName(sampling.substr(4));
  options.annealedModes = static_cast<int>(file.readInt64Attribute(group + "/coefficients", "annealed modes"));
  AnnealingReport report;
  report.after.rms = file.readDoubleAttribute(group + "/coefficients", "annealing rms after");
  report.after.max = file.readDoubleAttribute(group + "/coefficients", "annealing max after");
  report.before.rms = file.readDoubleAttribute(group + "/coefficients", "annealing rms before");
  return FieldLibrary(std::move(decomposition), std::move(coefficients), options, report);
}

}  // namespace mesofrac::stochastic
