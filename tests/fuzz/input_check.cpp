#include "input_check.hpp"

#include <cstdlib>
#include <iostream>
#include <typeinfo>

#include "input_file.hpp"
#include "mesofrac/input/input_error.hpp"

namespace mesofrac::fuzz {

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::cerr << "FINDING: " << what << std::endl;
  std::abort();
}

bool isOnePrintableLine(const std::string& message) {
  if (message.empty()) return false;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return false;
  }
  return true;
}

}  // namespace

Outcome checkInput(const std::string& text) {
  const app::MpiContext mpi = app::MpiContext::world();
  try {
    const Teuchos::ParameterList effective = app::readInputText(text, "fuzz.yaml");
    app::checkJobParameters(effective, mpi);
    return Outcome::Valid;
  } catch (const input::InputError& e) {
    const std::string message = e.what();
    if (!isOnePrintableLine(message)) finding("the refusal is not one printable line: [" + message + "]");
    if (message.rfind("input error", 0) != 0) finding("the refusal does not say 'input error': " + message);
    return Outcome::Refused;
  } catch (const std::exception& e) {
    finding(std::string("an exception other than an input error (") + typeid(e).name() + "): " + e.what());
  } catch (...) {
    finding("an exception of unknown type");
  }
}

}  // namespace mesofrac::fuzz
