#include "mesofrac/run/facet_field.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/regular_file.hpp"
#include "mesofrac/run/field_library_file.hpp"
#include "mesofrac/stochastic/distribution_io.hpp"
#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/field_library.hpp"

namespace mesofrac::run {

std::vector<double> facetMultipliers(const FacetFieldSpec& spec, const core::MesoStructure& band, const std::string& keyRoot) {
  if (spec.libraryFile.empty()) return {};
  const std::string problem = io::regularFileProblem(spec.libraryFile);
  if (!problem.empty()) throw input::InputError(keyRoot + "/Library File", "'" + spec.libraryFile + "'", problem);
  std::unique_ptr<stochastic::FieldLibrary> library;
  std::unique_ptr<stochastic::Distribution> marginal;
  try {
    const io::Hdf5File file(spec.libraryFile, io::Hdf5File::Mode::ReadOnly);
    requireFieldLibrary(file);
    library = std::make_unique<stochastic::FieldLibrary>(stochastic::FieldLibrary::load(file, "/field"));
    marginal = stochastic::loadDistribution(file, "/field/marginal");
  } catch (const std::exception& e) {
    throw input::InputError(keyRoot + "/Library File", "'" + spec.libraryFile + "'",
                            std::string("not a field result of `mesofrac field` (") + e.what() + ")");
  }
  if (spec.realization < 0 || spec.realization >= library->realizationCount())
    throw input::InputError(keyRoot + "/Realization", std::to_string(spec.realization),
                            "the library holds realizations 0.." + std::to_string(library->realizationCount() - 1));
  const auto& grid = library->decomposition().options().grid;
  std::vector<std::array<double, 3>> points;
  points.reserve(band.facets.size());
  for (const auto& f : band.facets) {
    std::array<double, 3> p{};
    for (int d = 0; d < 3; ++d) {
      p[static_cast<std::size_t>(d)] = f.centroid[static_cast<std::size_t>(d)] + spec.offset[static_cast<std::size_t>(d)];
      const double lo = grid.coordinate(d, 0), hi = grid.coordinate(d, grid.counts[static_cast<std::size_t>(d)] - 1);
      const double tol = 1e-9 * std::max(1.0, std::fabs(hi - lo));
      if (grid.counts[static_cast<std::size_t>(d)] > 1 && (p[static_cast<std::size_t>(d)] < lo - tol || p[static_cast<std::size_t>(d)] > hi + tol)) {
        std::ostringstream m;
        m << "a facet centroid lies at " << "xyz"[d] << " = " << p[static_cast<std::size_t>(d)] << " m in field coordinates, outside the field grid ["
          << lo << ", " << hi << "]; move the grid or the offset";
        std::ostringstream v;
        v << "[" << spec.offset[0] << ", " << spec.offset[1] << ", " << spec.offset[2] << "]";
        throw input::InputError(keyRoot + "/Offset", v.str(), m.str());
      }
    }
    points.push_back(p);
  }
  const stochastic::EoleEvaluator evaluator(library->decomposition(), spec.normalizeVariance);
  const Eigen::MatrixXd gaussian = evaluator.evaluate(points, library->coefficients().col(spec.realization));
  std::vector<double> h(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) h[k] = marginal->fromStandardNormal(gaussian(static_cast<Eigen::Index>(k), 0));
  return h;
}

}  // namespace mesofrac::run
