#include "mesofrac/run/output_spec.hpp"

namespace mesofrac::run {

void declareOutputParameters(input::Schema& schema) {
  const OutputSpec defaults;
  Teuchos::ParameterList& out = schema.root().sublist("Output", false, "Result files");
  input::Schema::declare(out, "File", defaults.file, "HDF5 result file (an XDMF file and a PNG are written next to it)",
                         input::nonEmptyString());
  input::Schema::declare(out, "Plot", defaults.plot, "write a PNG of a z-slice", input::boolean());
  input::Schema::declare(out, "Plot Slice z", defaults.plotSliceZ, "z of the plotted slice, m (field: the nearest grid layer is used)",
                         input::anyReal());
}

OutputSpec outputFromParameters(const Teuchos::ParameterList& effective) {
  const auto& out = effective.sublist("Output");
  return {out.get<std::string>("File"), out.get<bool>("Plot"), out.get<double>("Plot Slice z")};
}

std::string fileStem(const std::string& file) {
  const auto dot = file.find_last_of('.');
  const auto slash = file.find_last_of('/');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? file : file.substr(0, dot);
}

}  // namespace mesofrac::run
