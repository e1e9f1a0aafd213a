#pragma once
// What several unit test files need: the source tree's files, and a seeded generator.

#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace dualarm::test {

/// A file of the source tree, by its path from the root (DUALARM_SOURCE_DIR); fails the test
/// when it cannot be read.
inline std::string read_repo_file(const std::string& relative) {
  const std::string path = std::string(DUALARM_SOURCE_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  INFO("reading " << path);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// splitmix64: a small seeded generator so that the random cases are the same everywhere.
struct TestRandom {
  std::uint64_t state = 0;

  double uniform(double lo, double hi) {
    state += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

}  // namespace dualarm::test
