#include "mesofrac/study/summary_file.hpp"

#include <stdexcept>

#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"

namespace mesofrac::study {

namespace {

constexpr const char* kFormat = "mesofrac run summary 1";
constexpr const char* kGroup = "/summary";

// The summary's fields by name, each written and read the same way (one table for both directions).
template <class File, class Summary, class Visitor>
void fields(File& file, Summary& s, Visitor&& v) {
  v.text(file, "item", s.item);
  v.text(file, "geometry", s.geometry);
  v.text(file, "status", s.status);
  v.text(file, "reason", s.reason);
  v.integer(file, "seed", s.seed);
  v.integer(file, "library", s.library);
  v.integer(file, "realization", s.realization);
  v.integer(file, "steps", s.steps);
  v.integer(file, "dofs", s.dofs);
  v.integer(file, "peak_step", s.peakStep);
  v.integer(file, "peak_state_step", s.peakStateStep);
  v.flag(file, "crack_outside_notch", s.crackOutsideNotch);
  v.flag(file, "crack_outside_gauges", s.crackOutsideGauges);
  v.number(file, "seconds", s.seconds);
  v.number(file, "depth", s.depth);
  v.number(file, "thickness", s.thickness);
  v.number(file, "span", s.span);
  v.number(file, "notch_depth", s.notchDepth);
  v.number(file, "peak_load", s.peakLoad);
  v.number(file, "end_load", s.endLoad);
  v.number(file, "nominal_strength", s.nominalStrength);
  v.number(file, "peak_opening", s.peakOpening);
  v.number(file, "area", s.area);
  v.number(file, "area_end", s.areaEnd);
  v.number(file, "dissipated_energy", s.dissipatedEnergy);
  v.number(file, "crack_position", s.crackPosition);
  v.number(file, "energy_inside", s.energyInside);
  v.number(file, "energy_outside", s.energyOutside);
  v.array(file, "profile_heights", s.profileHeights);
  v.array(file, "profile_at_peak", s.profileAtPeak);
  v.array(file, "profile_at_end", s.profileAtEnd);
  v.array(file, "curve_opening", s.curveOpening);
  v.array(file, "curve_nominal_stress", s.curveNominalStress);
}

struct Writer {
  void text(io::Hdf5File& f, const char* n, const std::string& v) { f.writeAttribute(kGroup, n, v); }
  template <class I>
  void integer(io::Hdf5File& f, const char* n, I v) { f.writeAttribute(kGroup, n, static_cast<std::int64_t>(v)); }
  void flag(io::Hdf5File& f, const char* n, bool v) { integer(f, n, v ? 1 : 0); }
  void number(io::Hdf5File& f, const char* n, double v) { f.writeAttribute(kGroup, n, v); }
  void array(io::Hdf5File& f, const char* n, const std::vector<double>& v) {
    if (!v.empty()) f.writeDoubles(std::string(kGroup) + "/" + n, v);  // an empty one is left out
  }
};

struct Reader {
  void text(const io::Hdf5File& f, const char* n, std::string& v) { v = f.readStringAttribute(kGroup, n); }
  template <class I>
  void integer(const io::Hdf5File& f, const char* n, I& v) { v = static_cast<I>(f.readInt64Attribute(kGroup, n)); }
  void flag(const io::Hdf5File& f, const char* n, bool& v) { v = f.readInt64Attribute(kGroup, n) != 0; }
  void number(const io::Hdf5File& f, const char* n, double& v) { v = f.readDoubleAttribute(kGroup, n); }
  void array(const io::Hdf5File& f, const char* n, std::vector<double>& v) {
    const std::string path = std::string(kGroup) + "/" + n;
    v = f.exists(path) ? f.readDoubles(path) : std::vector<double>();
  }
};

}  // namespace

void writeSummary(const std::string& fileName, const RunSummary& summary) {
  io::AtomicOutput output({fileName});
  {
    io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
    file.writeString(std::string(kGroup) + "/format", kFormat);
    fields(file, summary, Writer{});
    file.close();
  }
  output.commit();
}

RunSummary readSummary(const std::string& fileName) {
  const io::Hdf5File file(fileName, io::Hdf5File::Mode::ReadOnly);
  const std::string formatPath = std::string(kGroup) + "/format";
  if (!file.exists(formatPath) || file.readString(formatPath) != kFormat)
    throw std::runtime_error("'" + fileName + "' is not a run summary (" + kFormat + ")");
  RunSummary s;
  fields(file, s, Reader{});
  return s;
}

}  // namespace mesofrac::study
