#pragma once
// A seeded, platform-independent random number engine. std::mt19937_64 is fully specified by the
// standard; the distributions on top are written here (the std:: ones are implementation-defined),
// so the same seed gives the same numbers with any compiler and library.
#include <cstdint>
#include <random>
#include <vector>

namespace mesofrac::stochastic {

class RandomEngine {
 public:
  explicit RandomEngine(std::uint64_t seed) : engine_(seed) {}

  /// A uniform number in the open interval (0, 1) with 53 random bits.
  double uniformOpen();
  /// An integer uniformly distributed on {0, ..., n-1} (unbiased, n >= 1).
  std::uint64_t uniformIndex(std::uint64_t n);
  /// A standard normal number (inverse-cdf method, so one uniform per number).
  double standardNormal();
  /// A uniformly random permutation of {0, ..., n-1} (Fisher-Yates).
  std::vector<int> permutation(int n);

  /// Derives an independent seed for a sub-stream from a master seed and a stream index (SplitMix64).
  static std::uint64_t deriveSeed(std::uint64_t masterSeed, std::uint64_t stream);

 private:
  std::mt19937_64 engine_;
};

}  // namespace mesofrac::stochastic
