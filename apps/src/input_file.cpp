#include "input_file.hpp"

#include <fstream>
#include <sstream>

#include "mesofrac/run/field_parameters.hpp"
#include "calibrate_job.hpp"
#include "mesofrac/run/mesh_parameters.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/regular_file.hpp"
#include "mesofrac/identify/identification_parameters.hpp"
#include "mesofrac/study/study_parameters.hpp"
#include "mesofrac/study/study_plan.hpp"

namespace mesofrac::app {

const input::Schema& inputSchema() {
  static const input::Schema schema = [] {
    input::Schema s("mesofrac");
    input::Schema::declare(s.root(), "Job", std::string("field"),
                           "what the file asks for: 'field' (random-field library and its evaluation, "
                           "`mesofrac field`), 'mesh' (specimen meso-structure, `mesofrac mesh`), 'calibrate' "
                           "(E_c and alpha for a target E and nu, `mesofrac calibrate`), 'run' (a fracture test of a beam, "
                           "`mesofrac run`), 'study' (an ensemble of runs over geometries, seeds and random fields, `mesofrac study`) or "
                           "'identify' (material parameters from measured means, `mesofrac identify`)",
                           input::oneOf({"field", "mesh", "calibrate", "run", "study", "identify"}));
    run::declareFieldParameters(s);
    run::declareMeshParameters(s);
    declareCalibrationParameters(s);
    run::declareRunParameters(s);
    run::declareOutputParameters(s);
    study::declareStudyParameters(s);
    identify::declareIdentificationParameters(s);
    return s;
  }();
  return schema;
}

Teuchos::ParameterList readInputFile(const std::string& fileName, const MpiContext& mpi, std::string* textOut) {
  // Rank 0 reads; a leading '!' in the broadcast text marks an error message.
  std::string text;
  if (mpi.root()) {
    try {
      text = io::readRegularTextFile(fileName);
    } catch (const std::exception& e) {
      text = "!cannot read the input file '" + fileName + "': " + e.what();
    }
  }
  mpi.broadcast(text);
  if (!text.empty() && text[0] == '!') throw input::InputError(text.substr(1));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw input::InputError("the input file '" + fileName + "' is empty");
  if (textOut) *textOut = text;
  return readInputText(text, fileName);
}

Teuchos::ParameterList readInputText(const std::string& text, const std::string& name) {
  const Teuchos::ParameterList user = input::parseYaml(text, name);
  return inputSchema().validate(user);
}

void checkJobParameters(const Teuchos::ParameterList& effective, const MpiContext& mpi) {
  const std::string job = effective.get<std::string>("Job");
  if (job == "field") run::fieldJobFromParameters(effective);
  if (job == "mesh") run::meshJobFromParameters(effective);
  if (job == "calibrate") calibrateJobFromParameters(effective);
  if (job == "run") run::runInputFromParameters(effective);
  if (job == "study") study::planStudy(study::studySpecFromParameters(effective), mpi.comm);
  if (job == "identify") study::planStudy(identify::identificationSpecFromParameters(effective).ensemble, mpi.comm);
}

}  // namespace mesofrac::app
