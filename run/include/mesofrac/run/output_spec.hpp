#pragma once
// The `Output` section shared by the jobs that write result files: the file name and the plot.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/input/schema.hpp"

namespace mesofrac::run {

struct OutputSpec {
  std::string file = "result.h5";
  bool plot = true;
  double plotSliceZ = 0.02;
};

/// Adds Output/File, Plot and Plot Slice z.
void declareOutputParameters(input::Schema& schema);
/// The `Output` section of a validated input.
OutputSpec outputFromParameters(const Teuchos::ParameterList& effective);

/// The file name without its extension ("out/mesh.h5" -> "out/mesh").
std::string fileStem(const std::string& file);

}  // namespace mesofrac::run
