#pragma once
// A mutation harness for input files, for builds without libFuzzer (the default GCC build): new
// texts from a corpus by byte edits, YAML-aware line edits (values, keys, indentation, repeated
// or dropped lines), dictionary tokens (every schema key, awkward values) and splices of two
// corpus files. Deterministic for a seed. Mutants that validate join the pool, so that later
// mutations start from inputs that reach the checks across keys.
#include <random>
#include <string>
#include <vector>

namespace mesofrac::fuzz {

class InputMutator {
 public:
  InputMutator(std::vector<std::string> corpus, std::vector<std::string> keys, unsigned seed);

  /// A new text: one to four mutations of a pool entry.
  std::string next();
  /// Adds a text to the pool of starting points (a mutant that validated).
  void keep(const std::string& text);
  std::size_t poolSize() const { return pool_.size(); }

  /// The awkward values tried in place of a key's value.
  static const std::vector<std::string>& valueTokens();

 private:
  std::string mutate(std::string text);
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_); }
  const std::string& pick(const std::vector<std::string>& from) { return from[below(from.size())]; }

  std::vector<std::string> corpus_, pool_, keys_;
  std::mt19937_64 random_;
};

}  // namespace mesofrac::fuzz
