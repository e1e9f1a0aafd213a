// The large grids' allocator: an ordinary vector's behaviour, with 2 MiB alignment for large
// blocks natively on Linux (where they are advised for huge pages).

#include "dualarm/large_buffer.h"

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <numeric>

namespace dualarm {

TEST_CASE("a large buffer keeps its values through growth and copies", "[large_buffer]") {
  LargeBuffer<std::uint16_t> b(1000);  // small: operator new
  std::iota(b.begin(), b.end(), std::uint16_t{0});
  b.resize(3'000'000);  // 6 MB: the large path, values moved across
  for (std::size_t k = 0; k < 1000; ++k) REQUIRE(b[k] == k);
  b[2'999'999] = 7;
  const LargeBuffer<std::uint16_t> copy = b;
  CHECK(copy == b);
  b.clear();
  b.shrink_to_fit();
  CHECK(copy[2'999'999] == 7);
  CHECK(copy[999] == 999);
}

TEST_CASE("a block of 1 MiB or more is aligned to 2 MiB natively on Linux", "[large_buffer]") {
  const LargeBuffer<std::uint8_t> big(std::size_t{1} << 20);
  const LargeBuffer<std::uint8_t> small(1000);
  const auto at = reinterpret_cast<std::uintptr_t>(big.data());
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  CHECK(at % (std::uintptr_t{2} << 20) == 0);
#else
  CHECK(at % alignof(std::max_align_t) == 0);
#endif
  CHECK(small.size() == 1000);
  CHECK(big[(std::size_t{1} << 20) - 1] == 0);
}

}  // namespace dualarm
