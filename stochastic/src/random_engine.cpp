#include "mesofrac/stochastic/random_engine.hpp"

#include <numeric>

#include "mesofrac/stochastic/standard_normal.hpp"

namespace mesofrac::stochastic {

double RandomEngine::uniformOpen() {
  // 53 random bits, shifted by half an ulp so that neither 0 nor 1 can occur.
  const std::uint64_t bits = engine_() >> 11;
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

std::uint64_t RandomEngine::uniformIndex(std::uint64_t n) {
  // Rejection of the incomplete top range keeps the result exactly uniform.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r;
  do {
    r = engine_();
  } while (r >= limit);
  return r % n;
}

double RandomEngine::standardNormal() { return standard_normal::quantile(uniformOpen()); }

std::vector<int> RandomEngine::permutation(int n) {
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(uniformIndex(static_cast<std::uint64_t>(i) + 1));
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]);
  }
  return p;
}

std::uint64_t RandomEngine::deriveSeed(std::uint64_t masterSeed, std::uint64_t stream) {
  std::uint64_t z = masterSeed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace mesofrac::stochastic
