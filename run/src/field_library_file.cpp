#include "mesofrac/run/field_library_file.hpp"

#include "mesofrac/core/stopwatch.hpp"
#include "mesofrac/stochastic/distribution_io.hpp"

namespace mesofrac::run {

BuiltFieldLibrary buildFieldLibrary(const FieldJob& job) {
  const core::Stopwatch clock;
  // Nataf: what assigning the kernel to the Gaussian field costs in the correlation of H, and the
  // separable length fit that reduces it.
  stochastic::SeparableFieldOptions options = job.field;
  const stochastic::LengthScaleFit fit = stochastic::fitGaussianLengthScale(stochastic::NatafTable(*job.marginal, 101));
  const double scale = job.fitNatafLength ? fit.scale : 1.0;
  for (double& l : options.correlationLengths) l *= scale;
  stochastic::FieldLibrary library = stochastic::FieldLibrary::generate(options, job.library);
  return BuiltFieldLibrary{std::move(library), fit, scale, clock.seconds()};
}

void writeFieldLibrary(io::Hdf5File& file, const Teuchos::ParameterList& effective, const FieldJob& job, const BuiltFieldLibrary& built) {
  file.writeString("/input/parameters", input::toYaml(effective));
  file.writeAttribute("/input", "format", std::string(kFieldResultFormat));
  built.library.save(file, "/field");
  stochastic::saveDistribution(file, "/field/marginal", *job.marginal);
  file.writeAttribute("/field/marginal", "nataf correction", std::string(job.fitNatafLength ? "Fitted Length" : "None"));
  file.writeAttribute("/field/marginal", "gaussian length scale", built.lengthScale);
  file.writeAttribute("/field/marginal", "max |rho_H - target| without fit", built.fit.maxErrorBefore);
  file.writeAttribute("/field/marginal", "max |rho_H - target| with fit", built.fit.maxErrorAfter);
  file.writeDoubles("/field/target_correlation_lengths",
                    std::vector<double>(job.field.correlationLengths.begin(), job.field.correlationLengths.end()));
}

void requireFieldLibrary(const io::Hdf5File& file) {
  const std::string format = file.exists("/input") && file.hasAttribute("/input", "format") ? file.readStringAttribute("/input", "format") : "";
  if (!format.empty() && format != kFieldResultFormat && format.rfind("mesofrac field result", 0) == 0)
    throw std::runtime_error("its format is '" + format + "', this mesofrac reads '" + kFieldResultFormat + "' (written by another version)");
  if (!file.exists("/field"))
    throw std::runtime_error("it holds no /field group" + (format.empty() ? std::string() : " (it is a '" + format + "' file)"));
  // The parts of /field the library itself does not hold, read (their checksums checked) so that a
  // damaged file is refused when a study plans, not when a run reaches it.
  if (file.exists("/field/marginal")) stochastic::loadDistribution(file, "/field/marginal");
  if (file.exists("/field/target_correlation_lengths")) file.readDoubles("/field/target_correlation_lengths");
}

const input::Schema& fieldSchema() {
  static const input::Schema schema = [] {
    input::Schema s("mesofrac");
    input::Schema::declare(s.root(), "Job", std::string("field"), "what the file asks for: 'field' (a random-field library)",
                           input::oneOf({"field"}));
    declareFieldParameters(s);
    declareOutputParameters(s);
    return s;
  }();
  return schema;
}

}  // namespace mesofrac::run
