#pragma once
// The one error type for bad input: a single line naming the key path, the value received and
// what is allowed. Applications print it and exit with status 2.
#include <stdexcept>
#include <string>

namespace mesofrac::input {

class InputError : public std::runtime_error {
 public:
  /// `path` like "mesofrac/Field/Trace Fraction"; `value` as written; `allowed` describes the rule.
  InputError(const std::string& path, const std::string& value, const std::string& allowed);
  /// A message not tied to one key (unreadable file, YAML syntax).
  explicit InputError(const std::string& message);

  /// Rebuilds an error from the text of what() (to pass an error from one rank to all).
  static InputError verbatim(const std::string& what);

  const std::string& path() const { return path_; }
  /// The message without its leading "input error: " (to quote it inside another one).
  std::string detail() const;

 private:
  struct VerbatimTag {};
  InputError(VerbatimTag, const std::string& what) : std::runtime_error(what) {}
  std::string path_;
};

/// `text` as one printable line: line breaks and tabs become single spaces, other control
/// characters \xNN (so that a message from a damaged file cannot span lines or move the cursor).
std::string printableLine(const std::string& text);

/// A number as an error message shows it (up to 12 significant digits, no trailing zeros).
std::string numberText(double value);

}  // namespace mesofrac::input
