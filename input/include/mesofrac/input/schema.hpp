#pragma once
// A documented input schema: a Teuchos::ParameterList of valid parameters (default, doc string and
// validator for every entry) plus the list of keys the user must give. validate() checks a user
// list against it and returns the effective list (defaults filled, types normalised).
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <ostream>
#include <set>
#include <string>

#include "mesofrac/input/validators.hpp"

namespace mesofrac::input {

class Schema {
 public:
  explicit Schema(const std::string& rootName);

  Teuchos::ParameterList& root() { return *valid_; }
  const Teuchos::ParameterList& root() const { return *valid_; }

  /// Declares an entry of `list` with its default, documentation and validator.
  template <class T>
  static void declare(Teuchos::ParameterList& list, const std::string& name, const T& defaultValue,
                      const std::string& doc, const Teuchos::RCP<const Validator>& validator) {
    list.set(name, defaultValue, doc, validator);
  }
  /// Marks "A/B/C" (relative to the root) as a key the user must give when the root key
  /// `Job` has the value `job` (or always, for an empty job).
  void require(const std::string& path, const std::string& job = "") { required_.insert({path, job}); }

  /// Checks `user` (whose name must be the root name) and returns the effective list. Throws
  /// InputError for the first unknown key, wrong type, bad value or missing required key.
  Teuchos::ParameterList validate(const Teuchos::ParameterList& user) const;

  /// Every parameter with its type, default, rule and documentation, as indented text.
  void printDocumentation(std::ostream& out) const;

 private:
  Teuchos::RCP<Teuchos::ParameterList> valid_;
  std::set<std::pair<std::string, std::string>> required_;  // (path, job)
};

/// Parses YAML text (Teuchos' reader: the top-level key is the list's name). Throws InputError
/// naming `fileName` on a syntax error.
Teuchos::ParameterList parseYaml(const std::string& text, const std::string& fileName);
/// The list as YAML text (for result files and echoing).
std::string toYaml(const Teuchos::ParameterList& list);
/// A value as the user wrote it (for messages).
std::string entryText(const Teuchos::ParameterEntry& entry);

}  // namespace mesofrac::input
