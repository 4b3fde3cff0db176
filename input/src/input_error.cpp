#include "mesofrac/input/input_error.hpp"

#include <sstream>

namespace mesofrac::input {

InputError::InputError(const std::string& path, const std::string& value, const std::string& allowed)
    : std::runtime_error("input error at '" + path + "': got " + value + "; " + allowed), path_(path) {}

InputError::InputError(const std::string& message) : std::runtime_error("input error: " + message) {}

InputError InputError::verbatim(const std::string& what) { return InputError(VerbatimTag{}, what); }

std::string numberText(double value) {
  std::ostringstream s;
  s.precision(12);
  s << value;
  return s.str();
}

}  // namespace mesofrac::input
