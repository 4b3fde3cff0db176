#pragma once
// Parameter validators for mesofrac schemas. Each states its rule in words ("a number > 0"),
// which the validation walker puts into the one-line error and --print-parameters into the docs.
// Integers are accepted where reals are expected (YAML writes 24 for 24.0).
#include <Teuchos_ParameterEntry.hpp>
#include <Teuchos_ParameterEntryValidator.hpp>
#include <Teuchos_RCP.hpp>
#include <limits>
#include <string>
#include <vector>

namespace mesofrac::input {

class Validator : public Teuchos::ParameterEntryValidator {
 public:
  /// Empty when the entry is acceptable, otherwise the rule it breaks.
  virtual std::string check(const Teuchos::ParameterEntry& entry) const = 0;
  /// The rule in words, e.g. "a number in (0, 1]".
  virtual std::string rule() const = 0;
  /// Converts an accepted entry to the schema's type (int -> double, Array<int> -> Array<double>).
  virtual Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& entry) const { return entry; }

  const std::string getXMLTypeName() const override { return "mesofrac" + rule(); }
  void printDoc(const std::string& docString, std::ostream& out) const override;
  ValidStringsList validStringValues() const override { return Teuchos::null; }
  void validate(const Teuchos::ParameterEntry& entry, const std::string& paramName,
                const std::string& sublistName) const override;
};

/// A real number within bounds; each bound open or closed, infinite for none.
Teuchos::RCP<const Validator> realInRange(double low, bool lowInclusive, double high, bool highInclusive);
inline Teuchos::RCP<const Validator> positiveReal() {
  return realInRange(0, false, std::numeric_limits<double>::infinity(), false);
}
inline Teuchos::RCP<const Validator> anyReal() {
  return realInRange(-std::numeric_limits<double>::infinity(), false, std::numeric_limits<double>::infinity(), false);
}
/// An integer in [low, high].
Teuchos::RCP<const Validator> integerInRange(long long low, long long high);
/// One of the listed strings (exact match).
Teuchos::RCP<const Validator> oneOf(std::vector<std::string> choices);
/// A list of reals (exactly `size` of them, or any number for size < 0), each within bounds.
Teuchos::RCP<const Validator> realArray(int size, double low, bool lowInclusive, double high, bool highInclusive);
/// A list of integers (exactly `size`, or any number for size < 0), each in [low, high].
Teuchos::RCP<const Validator> integerArray(int size, long long low, long long high);
/// A list of non-empty texts (at least one when `nonEmpty`).
Teuchos::RCP<const Validator> stringArray(bool nonEmpty);
/// A boolean.
Teuchos::RCP<const Validator> boolean();
/// A non-empty string.
Teuchos::RCP<const Validator> nonEmptyString();

}  // namespace mesofrac::input
