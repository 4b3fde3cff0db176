#include "mesofrac/study/study_statistics.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"

namespace mesofrac::study {

namespace {

MeanAndSpread over(const std::vector<const RunSummary*>& runs, const std::function<double(const RunSummary&)>& f) {
  std::vector<double> v;
  for (const RunSummary* r : runs) v.push_back(f(*r));
  return meanAndSpread(v);
}

// Pointwise mean and sd of the profiles of the runs that have one of the group's length.
void profileStatistics(const std::vector<const RunSummary*>& runs, const std::function<const std::vector<double>&(const RunSummary&)>& f,
                       std::size_t bins, std::vector<double>& mean, std::vector<double>& sd) {
  mean.clear();
  sd.clear();
  std::vector<const std::vector<double>*> profiles;
  for (const RunSummary* r : runs)
    if (f(*r).size() == bins && bins > 0) profiles.push_back(&f(*r));
  if (profiles.empty()) return;
  for (std::size_t b = 0; b < bins; ++b) {
    std::vector<double> v;
    for (const auto* p : profiles) v.push_back((*p)[b]);
    const MeanAndSpread m = meanAndSpread(v);
    mean.push_back(m.mean);
    sd.push_back(m.sd);
  }
}

std::string csvText(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string number(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

void writeStatistics(io::Hdf5File& file, const std::string& g, const char* name, const MeanAndSpread& m) {
  file.writeDoubles(g + "/" + name, std::vector<double>{m.mean, m.sd});
}

}  // namespace

MeanAndSpread meanAndSpread(const std::vector<double>& values) {
  MeanAndSpread m;
  if (values.empty()) return m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return m;
  double sum = 0;
  for (double v : values) sum += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(sum / static_cast<double>(values.size() - 1));
  return m;
}

std::string kindOf(const RunSummary& s, const std::vector<std::string>& labels) {
  if (s.library < 0) return "deterministic";
  return static_cast<std::size_t>(s.library) < labels.size() ? labels[static_cast<std::size_t>(s.library)]
                                                             : "library " + std::to_string(s.library);
}

std::vector<GroupStatistics> studyStatistics(const std::vector<RunSummary>& summaries, const std::vector<std::string>& labels) {
  std::vector<GroupStatistics> groups;
  std::vector<std::vector<const RunSummary*>> members;
  for (const RunSummary& s : summaries) {
    const std::string kind = kindOf(s, labels);
    std::size_t g = 0;
    while (g < groups.size() && !(groups[g].geometry == s.geometry && groups[g].kind == kind)) ++g;
    if (g == groups.size()) {
      groups.push_back({});
      groups.back().geometry = s.geometry;
      groups.back().kind = kind;
      members.emplace_back();
    }
    GroupStatistics& gs = groups[g];
    if (s.status == "completed") ++gs.completed;
    else if (s.status == "stopped") ++gs.stopped;
    else ++gs.failed;
    if (entersStatistics(s)) {
      ++gs.used;
      members[g].push_back(&s);
      gs.depth = s.depth;
      gs.notchDepth = s.notchDepth;
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    GroupStatistics& gs = groups[g];
    const auto& runs = members[g];
    gs.peakLoad = over(runs, [](const RunSummary& r) { return r.peakLoad; });
    gs.nominalStrength = over(runs, [](const RunSummary& r) { return r.nominalStrength; });
    gs.peakOpening = over(runs, [](const RunSummary& r) { return r.peakOpening; });
    gs.area = over(runs, [](const RunSummary& r) { return r.area; });
    gs.dissipatedEnergy = over(runs, [](const RunSummary& r) { return r.dissipatedEnergy; });
    gs.crackPosition = over(runs, [](const RunSummary& r) { return r.crackPosition; });
    gs.crackDistance = over(runs, [](const RunSummary& r) { return std::fabs(r.crackPosition); });
    gs.energyInside = over(runs, [](const RunSummary& r) { return r.energyInside; });
    gs.energyOutside = over(runs, [](const RunSummary& r) { return r.energyOutside; });
    for (const RunSummary* r : runs) {
      gs.crackOutsideNotch += r->crackOutsideNotch ? 1 : 0;
      gs.crackOutsideGauges += r->crackOutsideGauges ? 1 : 0;
    }
    if (!runs.empty()) gs.profileHeights = runs.front()->profileHeights;
    const std::size_t bins = gs.profileHeights.size();
    profileStatistics(runs, [](const RunSummary& r) -> const std::vector<double>& { return r.profileAtEnd; }, bins,
                      gs.profileAtEndMean, gs.profileAtEndSd);
    profileStatistics(runs, [](const RunSummary& r) -> const std::vector<double>& { return r.profileAtPeak; }, bins,
                      gs.profileAtPeakMean, gs.profileAtPeakSd);
  }
  return groups;
}

void writeStudyResult(const std::string& directory, const std::vector<RunSummary>& summaries,
                      const std::vector<GroupStatistics>& groups, const std::vector<std::string>& labels) {
  const std::string h5Name = directory + "/study.h5", csvName = directory + "/summaries.csv";
  io::AtomicOutput output({h5Name, csvName});
  {
    io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
    file.writeString("/format", "mesofrac study result 1");
    file.writeAttribute("/format", "layout",
                        std::string("/groups/NNN: one per geometry and kind (deterministic or a library); each statistic "
                                    "[mean, sample sd] of its runs used (completed, or stopped past the peak: the 'used' count; SI units); /items/NNNN: each summary in summaries.csv "
                                    "order, its scalars (item_scalars; attributes item, geometry, kind, status, used, seed, library and realization, "
                                    "-1 for none), sigma_N-opening curve and g(y)"));
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const GroupStatistics& gs = groups[g];
      char name[32];
      std::snprintf(name, sizeof name, "/groups/%03zu", g);
      const std::string p = name;
      writeStatistics(file, p, "peak_load", gs.peakLoad);
      writeStatistics(file, p, "nominal_strength", gs.nominalStrength);
      writeStatistics(file, p, "peak_opening", gs.peakOpening);
      writeStatistics(file, p, "area", gs.area);
      writeStatistics(file, p, "dissipated_energy", gs.dissipatedEnergy);
      writeStatistics(file, p, "crack_position", gs.crackPosition);
      writeStatistics(file, p, "crack_distance", gs.crackDistance);
      writeStatistics(file, p, "energy_inside", gs.energyInside);
      writeStatistics(file, p, "energy_outside", gs.energyOutside);
      if (!gs.profileAtEndMean.empty()) {
        file.writeDoubles(p + "/profile_heights", gs.profileHeights);
        file.writeDoubles(p + "/profile_at_end_mean", gs.profileAtEndMean);
        file.writeDoubles(p + "/profile_at_end_sd", gs.profileAtEndSd);
      }
      if (!gs.profileAtPeakMean.empty()) {
        file.writeDoubles(p + "/profile_at_peak_mean", gs.profileAtPeakMean);
        file.writeDoubles(p + "/profile_at_peak_sd", gs.profileAtPeakSd);
      }
      file.writeAttribute(p + "/peak_load", "geometry", gs.geometry);
      file.writeAttribute(p + "/peak_load", "kind", gs.kind);
      file.writeAttribute(p + "/peak_load", "completed", static_cast<std::int64_t>(gs.completed));
      file.writeAttribute(p + "/peak_load", "stopped", static_cast<std::int64_t>(gs.stopped));
      file.writeAttribute(p + "/peak_load", "failed", static_cast<std::int64_t>(gs.failed));
      file.writeAttribute(p + "/peak_load", "used", static_cast<std::int64_t>(gs.used));
      file.writeAttribute(p + "/peak_load", "crack_outside_notch", static_cast<std::int64_t>(gs.crackOutsideNotch));
      file.writeAttribute(p + "/peak_load", "crack_outside_gauges", static_cast<std::int64_t>(gs.crackOutsideGauges));
      file.writeAttribute(p + "/peak_load", "depth", gs.depth);
      file.writeAttribute(p + "/peak_load", "notch_depth", gs.notchDepth);
    }
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      const RunSummary& r = summaries[i];
      char name[32];
      std::snprintf(name, sizeof name, "/items/%04zu", i);
      const std::string p = name;
      file.writeDoubles(p + "/scalars", std::vector<double>{r.depth, r.notchDepth, r.peakLoad, r.nominalStrength, r.peakOpening,
                                                             r.area, r.dissipatedEnergy, r.crackPosition, r.energyInside,
                                                             r.energyOutside});
      file.writeAttribute(p + "/scalars", "item", r.item);
      file.writeAttribute(p + "/scalars", "geometry", r.geometry);
      file.writeAttribute(p + "/scalars", "kind", kindOf(r, labels));
      file.writeAttribute(p + "/scalars", "status", r.status);
      // Which grains and which realization: what pairs a field run with the deterministic run of its grains.
      file.writeAttribute(p + "/scalars", "seed", static_cast<std::int64_t>(r.seed));
      file.writeAttribute(p + "/scalars", "library", static_cast<std::int64_t>(r.library));
      file.writeAttribute(p + "/scalars", "realization", static_cast<std::int64_t>(r.realization));
      file.writeAttribute(p + "/scalars", "used", static_cast<std::int64_t>(entersStatistics(r) ? 1 : 0));
      if (!r.curveOpening.empty()) {
        file.writeDoubles(p + "/curve_opening", r.curveOpening);
        file.writeDoubles(p + "/curve_nominal_stress", r.curveNominalStress);
      }
      if (!r.profileAtEnd.empty()) {
        file.writeDoubles(p + "/profile_heights", r.profileHeights);
        file.writeDoubles(p + "/profile_at_end", r.profileAtEnd);
      }
      if (!r.profileAtPeak.empty()) file.writeDoubles(p + "/profile_at_peak", r.profileAtPeak);
    }
    file.writeAttribute("/format", "item_scalars",
                        std::string("depth, notch_depth, peak_load, nominal_strength, peak_opening, area, dissipated_energy, "
                                    "crack_position, energy_inside, energy_outside"));
    file.close();
  }
  {
    std::ofstream csv(output.temporaryName(1));
    csv << "item,geometry,kind,seed,library,realization,status,steps,seconds,dofs,depth,notch_depth,peak_load,nominal_strength,"
           "end_load,peak_opening,area,area_end,dissipated_energy,crack_position,crack_outside_notch,crack_outside_gauges,energy_inside,"
           "energy_outside,reason\n";
    for (const RunSummary& s : summaries)
      csv << s.item << "," << s.geometry << "," << kindOf(s, labels) << "," << s.seed << "," << s.library << "," << s.realization << ","
          << s.status << "," << s.steps << "," << number(s.seconds) << "," << s.dofs << "," << number(s.depth) << ","
          << number(s.notchDepth) << "," << number(s.peakLoad) << "," << number(s.nominalStrength) << "," << number(s.endLoad) << ","
          << number(s.peakOpening)
          << "," << number(s.area) << "," << number(s.areaEnd) << "," << number(s.dissipatedEnergy) << ","
          << number(s.crackPosition) << "," << (s.crackOutsideNotch ? 1 : 0) << "," << (s.crackOutsideGauges ? 1 : 0) << ","
          << number(s.energyInside) << "," << number(s.energyOutside) << "," << csvText(s.reason) << "\n";
    io::closeChecked(csv, output.temporaryName(1));
  }
  output.commit();
}

}  // namespace mesofrac::study
