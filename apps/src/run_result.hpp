#pragma once
// What a `run` leaves behind: the history of every accepted step and the saved states, written
// to one HDF5 file (layout in README, "Result files of run") with an XDMF file that shows the
// contacts coloured by the last saved damage. Written atomically: a crash leaves the previous
// complete file or none.
#include <Teuchos_ParameterList.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"

namespace mesofrac::app {

struct HistoryRow {
  int step = 0;
  double control = 0, load = 0, cmod = 0, deflection = 0;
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
  double bandEdgeShare = 0;           // of the dissipated energy, within d_max/2 of the band's edges
};

struct RunResult {
  std::vector<HistoryRow> history;
  std::vector<SavedState> states;
  std::string status;  // "completed: ..." or "stopped: ..."
  double setupSeconds = 0, runSeconds = 0;
  long long dofs = 0;
  std::size_t feNodes = 0, feElements = 0;
  std::vector<double> multipliers;  // H per contact (empty: 1)
  std::string inputText;             // the input file as written
};

/// Writes `file` and its XDMF (rank 0 only).
void writeRunResult(const std::string& file, const Teuchos::ParameterList& effective, const core::MesoStructure& band,
                    const RunResult& result);
/// The result content (no XDMF) into an open file; returns the polygon sets for an XDMF file.
std::vector<io::XdmfPolygonSet> writeRunContent(io::Hdf5File& file, const Teuchos::ParameterList& effective,
                                                const core::MesoStructure& band, const RunResult& result);

}  // namespace mesofrac::app
