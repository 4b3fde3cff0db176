#include "mesofrac/input/input_error.hpp"

#include <sstream>

namespace mesofrac::input {

std::string printableLine(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string line;
  line.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\n' || byte == '\r' || byte == '\t') {
      if (!line.empty() && line.back() != ' ') line += ' ';
    } else if (byte < 0x20 || byte == 0x7f) {
      line += "\\x";
      line += hex[byte >> 4];
      line += hex[byte & 15];
    } else {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

InputError::InputError(const std::string& path, const std::string& value, const std::string& allowed)
    : std::runtime_error(printableLine("input error at '" + path + "': got " + value + "; " + allowed)), path_(path) {}

InputError::InputError(const std::string& message) : std::runtime_error(printableLine("input error: " + message)) {}

std::string InputError::detail() const {
  const std::string what = this->what(), prefix = "input error: ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

InputError InputError::verbatim(const std::string& what) { return InputError(VerbatimTag{}, what); }

std::string numberText(double value) {
  std::ostringstream s;
  s.precision(12);
  s << value;
  return s.str();
}

}  // namespace mesofrac::input
