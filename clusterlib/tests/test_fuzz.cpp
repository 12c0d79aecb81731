// The fuzz target run over a fixed corpus of pseudo-random byte strings, so
// that every CI run (and the ASan+UBSan build above all) exercises it.
#include "../fuzz/fuzz_api.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

TEST(Fuzz, RandomInputsNeverBreakTheApi)
{
  std::mt19937 rng(20261213);
  int          successes  = 0;
  const int    iterations = 20000;
  for(int iteration = 0; iteration < iterations; ++iteration)
  {
    std::vector<uint8_t> bytes(rng() % 8192);
    for(uint8_t& b : bytes)
      b = uint8_t(rng());
    successes += nvcluster::fuzz::fuzzOne(bytes.data(), bytes.size()) ? 1 : 0;
  }
  // Both outcomes must be common, or the corpus tests little.
  EXPECT_GT(successes, iterations / 10);
  EXPECT_LT(successes, iterations * 9 / 10);
}
