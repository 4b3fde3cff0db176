#pragma once
// The property every input file must have, checked on one text: `mesofrac validate` either accepts
// it (a valid parameter list) or refuses it with one input::InputError whose message is one
// printable line. Anything else (another exception, a message over several lines, a crash, a
// hang) is a finding: checkInput reports it on stderr and aborts, so that a fuzzer keeps the input.
#include <string>

namespace mesofrac::fuzz {

enum class Outcome { Valid, Refused };

/// Validates `text` as `mesofrac validate` does (schema, then the job's checks across keys); needs
/// MPI initialized. Relative file names in the text resolve against the working directory.
Outcome checkInput(const std::string& text);

}  // namespace mesofrac::fuzz
