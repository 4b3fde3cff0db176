#pragma once
// The a-posteriori check of the coupled beam: the discrete band must hold the fracture. The share of
// the dissipated energy in contacts within d_max/2 of the band's edges (the FE interface planes) says
// when a crack reached, or formed at, the edge; results past that state are not those of the beam
// (doc/model.md 5, "choose w_d so that the fracture process zone never reaches the interface").
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/fracture_history.hpp"

namespace mesofrac::coupling {

class BandEdgeCheck {
 public:
  /// Share above which the run warns (once) and reports at its end.
  static constexpr double kWarningShare = 0.1;

  /// reach: the distance from an interface plane within which a contact counts as at the edge (the run: d_max/2,
  /// the interface contacts and the first grains).
  BandEdgeCheck(const core::MesoStructure& band, double reach);

  /// The share of the dissipated energy (per contact, J) at the edges; 0 when nothing was dissipated.
  double edgeShare(const std::vector<double>& dissipatedPerContact) const;

 private:
  std::vector<char> atEdge_;  // per contact
};

/// An elastic interface contact that the CSL law would have damaged this far is cracked, held by it.
inline constexpr double kHeldDamage = 0.9;

/// Elastic interface contacts hold a crack in this state: one of them at least is cracked under its
/// law, and they would have dissipated more than the warning share of the energy (either alone is
/// common before the peak: the first damage, or one overstrained contact next to a crack at mid-span).
inline bool holdsCrack(const SavedState& s) {
  return s.heldInterfaceContacts > 0 && s.heldInterfaceShare > BandEdgeCheck::kWarningShare;
}

}  // namespace mesofrac::coupling
