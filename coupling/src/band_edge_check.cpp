#include "band_edge_check.hpp"

#include <cmath>

namespace mesofrac::coupling {

BandEdgeCheck::BandEdgeCheck(const core::MesoStructure& band, double reach) {
  // A prism, or a band over the whole beam, has no interface planes.
  if (band.specimen.kind != core::Specimen::Kind::ThreePointBendBeam || band.specimen.bandWidth >= band.specimen.totalLength()) return;
  const double half = 0.5 * band.specimen.bandWidth;
  atEdge_.reserve(band.facets.size());
  for (const auto& f : band.facets) atEdge_.push_back(half - std::fabs(f.centroid[0]) < reach ? 1 : 0);
}

double BandEdgeCheck::edgeShare(const std::vector<double>& dissipated) const {
  if (atEdge_.empty() || dissipated.size() != atEdge_.size()) return 0;
  double total = 0, edge = 0;
  for (std::size_t k = 0; k < dissipated.size(); ++k) {
    total += dissipated[k];
    if (atEdge_[k]) edge += dissipated[k];
  }
  return total > 0 ? edge / total : 0;
}

}  // namespace mesofrac::coupling
