#include "mesofrac/run/result_file.hpp"

#include <cstdio>

#include "mesofrac/run/meso_output.hpp"
#include "mesofrac/input/schema.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/run/output_spec.hpp"

namespace mesofrac::run {

namespace {

template <class F>
std::vector<double> column(const std::vector<HistoryRow>& h, F f) {
  std::vector<double> v;
  v.reserve(h.size());
  for (const auto& r : h) v.push_back(static_cast<double>(f(r)));
  return v;
}

}  // namespace

std::vector<io::XdmfPolygonSet> writeRunContent(io::Hdf5File& file, const Teuchos::ParameterList& effective,
                                                const core::MesoStructure& band, const FractureRunResult& r,
                                                const std::string& inputText) {
  file.writeString("/input/parameters", input::toYaml(effective));
  file.writeString("/input/source", inputText);
  file.writeAttribute("/input", "format", std::string("mesofrac run result 1"));
  file.writeAttribute("/input", "status", r.statusText());
  std::vector<io::XdmfPolygonSet> polygons = writeMesoStructure(file, band);
  file.writeInt64s("/model/counts", std::vector<std::int64_t>{r.dofs, static_cast<std::int64_t>(band.generators.size()),
                                                             static_cast<std::int64_t>(band.facets.size()),
                                                             static_cast<std::int64_t>(r.feNodes), static_cast<std::int64_t>(r.feElements)});
  file.writeAttribute("/model/counts", "entries", std::string("DOFs, particles, contacts, FE nodes (off the interface), hex8 elements"));
  file.writeDoubles("/facets/multiplier", r.multipliers.empty() ? std::vector<double>(band.facets.size(), 1.0) : r.multipliers);
  const auto& h = r.history;
  file.writeDoubles("/history/step", column(h, [](const HistoryRow& x) { return x.step; }));
  file.writeDoubles("/history/control", column(h, [](const HistoryRow& x) { return x.control; }));
  file.writeDoubles("/history/load", column(h, [](const HistoryRow& x) { return x.load; }));
  file.writeDoubles("/history/cmod", column(h, [](const HistoryRow& x) { return x.cmod; }));
  file.writeDoubles("/history/deflection", column(h, [](const HistoryRow& x) { return x.deflection; }));
  file.writeDoubles("/history/iterations", column(h, [](const HistoryRow& x) { return x.iterations; }));
  file.writeDoubles("/history/linear_iterations", column(h, [](const HistoryRow& x) { return x.linearIterations; }));
  file.writeDoubles("/history/factorizations", column(h, [](const HistoryRow& x) { return x.factorizations; }));
  file.writeDoubles("/history/cutbacks", column(h, [](const HistoryRow& x) { return x.cutbacks; }));
  file.writeDoubles("/history/residual", column(h, [](const HistoryRow& x) { return x.residual; }));
  file.writeDoubles("/history/external_work", column(h, [](const HistoryRow& x) { return x.externalWork; }));
  file.writeDoubles("/history/elastic_energy", column(h, [](const HistoryRow& x) { return x.elasticEnergy; }));
  file.writeDoubles("/history/dissipated_energy", column(h, [](const HistoryRow& x) { return x.dissipatedEnergy; }));
  file.writeDoubles("/history/seconds", column(h, [](const HistoryRow& x) { return x.seconds; }));
  file.writeDoubles("/history/dissipation_control", column(h, [](const HistoryRow& x) { return x.dissipationControl ? 1 : 0; }));
  if (!h.empty() && !h.front().gauges.empty()) {
    std::vector<double> gauges;
    for (const HistoryRow& x : h) gauges.insert(gauges.end(), x.gauges.begin(), x.gauges.end());
    file.writeDoubles("/history/gauges", gauges.data(), {h.size(), h.front().gauges.size()});
    file.writeDoubles("/history/active_gauge", column(h, [](const HistoryRow& x) { return x.activeGauge; }));
    file.writeAttribute("/history/gauges", "layout",
                        std::string("one row per step, one column per bottom gauge from -x to +x (openings, m); "
                                    "active_gauge: the column that controlled the step (-1: none)"));
  }
  file.writeAttribute("/history", "units",
                      std::string("load N (downwards on the plate), cmod and deflection m, energies J, seconds since the start"));
  std::vector<double> steps;
  for (const auto& s : r.states) {
    char name[32];
    std::snprintf(name, sizeof name, "/states/%06d", s.step);
    const std::string g = name;
    file.writeDoubles(g + "/displacements", s.displacements.data(), {s.displacements.size() / 6, 6});
    file.writeDoubles(g + "/damage", s.damage);
    file.writeDoubles(g + "/dissipated_energy", s.dissipated);
    file.writeAttribute(g, "step", static_cast<std::int64_t>(s.step));
    file.writeAttribute(g, "load", s.load);
    file.writeAttribute(g, "cmod", s.cmod);
    file.writeAttribute(g, "band_edge_energy_share", s.bandEdgeShare);
    file.writeAttribute(g, "held_interface_contacts", s.heldInterfaceContacts);
    file.writeAttribute(g, "held_interface_energy_share", s.heldInterfaceShare);
    steps.push_back(s.step);
  }
  file.writeDoubles("/states/steps", steps);
  if (!r.states.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "/states/%06d", r.states.back().step);
    polygons.front().attributes.push_back({"damage", std::string(name) + "/damage"});
    polygons.front().attributes.push_back({"dissipated_energy", std::string(name) + "/dissipated_energy"});
  }
  file.writeDoubles("/timers/seconds", std::vector<double>{r.setupSeconds, r.runSeconds});
  file.writeAttribute("/timers/seconds", "entries", std::string("set-up (meso-structure, model, graph), steps"));
  return polygons;
}

void writeRunResult(const std::string& fileName, const Teuchos::ParameterList& effective, const core::MesoStructure& band,
                    const FractureRunResult& r, const std::string& inputText) {
  const std::string xdmfName = fileStem(fileName) + ".xdmf";
  io::AtomicOutput output({fileName, xdmfName});
  std::vector<io::XdmfPolygonSet> polygons;
  {
    io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
    polygons = writeRunContent(file, effective, band, r, inputText);
    file.close();
  }
  io::writeXdmf(output.temporaryName(1), fileName, {}, {}, polygons);
  output.commit();
}

}  // namespace mesofrac::run
