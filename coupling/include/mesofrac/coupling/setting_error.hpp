#pragma once
// A setting of a fracture run that breaks a rule (alone or with another setting). It names the
// setting by its input-file key path below the root ("Solver/Stiffness"), so the command line
// reports it as an input error at that key and a library user sees the same rule.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

/// A number as a setting's value is shown in messages: up to 12 significant digits (as input::numberText).
inline std::string settingNumberText(double value) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", value);
  return b;
}

class SettingError : public std::invalid_argument {
 public:
  /// `key` like "Solver/Stiffness"; `value` as text ("'Tangent'", "0.05"); `rule` what is allowed.
  SettingError(std::string key, std::string value, std::string rule)
      : std::invalid_argument("setting '" + key + "': got " + value + "; " + rule),
        key_(std::move(key)),
        value_(std::move(value)),
        rule_(std::move(rule)) {}

  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string key_, value_, rule_;
};

}  // namespace mesofrac::coupling
