#pragma once
/// An allocator for the planners' large grids (the bar's occupancy, its NF1): natively on Linux, a
/// block of 1 MiB or more is aligned to 2 MiB and advised for transparent huge pages. Fresh memory
/// costs a page fault per page on first touch (about 6 us each on the machine of
/// docs/benchmarks.md); a huge page takes one fault for 512 pages. Elsewhere (wasm) it is plain
/// operator new.

#include <cstddef>
#include <new>
#include <vector>

namespace dualarm {

namespace detail {
/// Storage for `bytes`, on Linux rounded up to whole 2 MiB, aligned to 2 MiB and advised for huge
/// pages; freed by free_large.
void* allocate_large(std::size_t bytes);
void free_large(void* p);
}  // namespace detail

template <typename T>
struct LargeBufferAllocator {
  using value_type = T;
  static constexpr std::size_t kLargeBytes = std::size_t{1} << 20;

  LargeBufferAllocator() = default;
  template <typename U>
  LargeBufferAllocator(const LargeBufferAllocator<U>& /*other*/) {}  // NOLINT: rebinding converts

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(detail::allocate_large(bytes));
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kLargeBytes) {
      ::operator delete(p);
    } else {
      detail::free_large(p);
    }
  }
  template <typename U>
  bool operator==(const LargeBufferAllocator<U>& /*other*/) const {
    return true;
  }
};

template <typename T>
using LargeBuffer = std::vector<T, LargeBufferAllocator<T>>;

}  // namespace dualarm
