#include "mesofrac/stochastic/distribution_io.hpp"

#include <stdexcept>

#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"

namespace mesofrac::stochastic {

void saveDistribution(io::Hdf5File& file, const std::string& group, const Distribution& distribution) {
  std::vector<double> parameters;
  if (const auto* gw = dynamic_cast<const GraftedGaussWeibull*>(&distribution)) {
    parameters = {gw->weibullModulus(), gw->weibullScale(), gw->graftPoint(), gw->gaussianMean(),
                  gw->gaussianStdDev(), gw->normalization(), gw->graftProbability()};
  } else if (!dynamic_cast<const StandardNormalDistribution*>(&distribution)) {
    throw std::invalid_argument("saveDistribution: no storage format for '" + distribution.name() + "'");
  }
  file.writeDoubles(group + "/parameters", parameters);
  file.writeAttribute(group, "type", distribution.name());
  file.writeAttribute(group, "mean", distribution.mean());
  file.writeAttribute(group, "standard deviation", distribution.standardDeviation());
  if (!parameters.empty())
    file.writeAttribute(group, "parameter names",
                        std::string("m, s1, h_gr, mu_G, delta_G, r_f, P_gr (the first three and delta_G define it)"));
}

std::unique_ptr<Distribution> loadDistribution(const io::Hdf5File& file, const std::string& group) {
  const std::string type = file.readStringAttribute(group, "type");
  if (type == "Standard Normal") return std::make_unique<StandardNormalDistribution>();
  if (type == "Grafted Gauss-Weibull") {
    const auto p = file.readDoubles(group + "/parameters");
    if (p.size() < 5) throw std::runtime_error("loadDistribution: " + group + "/parameters is too short");
    return std::make_unique<GraftedGaussWeibull>(GraftedGaussWeibull::fromWeibullTail(p[0], p[1], p[2], p[4]));
  }
  throw std::runtime_error("loadDistribution: unknown distribution type '" + type + "' in " + group);
}

}  // namespace mesofrac::stochastic
