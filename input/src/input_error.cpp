#include "mesofrac/input/input_error.hpp"

namespace mesofrac::input {

InputError::InputError(const std::string& path, const std::string& value, const std::string& allowed)
    : std::runtime_error("input error at '" + path + "': got " + value + "; " + allowed), path_(path) {}

InputError::InputError(const std::string& message) : std::runtime_error("input error: " + message) {}

InputError InputError::verbatim(const std::string& what) { return InputError(VerbatimTag{}, what); }

}  // namespace mesofrac::input
