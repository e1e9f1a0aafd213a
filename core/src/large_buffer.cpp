#include "dualarm/large_buffer.h"

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#define DUALARM_HUGE_PAGES 1
#endif

namespace dualarm::detail {

#ifdef DUALARM_HUGE_PAGES

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}  // namespace

void* allocate_large(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(-1) - kHugePage) throw std::bad_alloc();
  const std::size_t whole = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = ::operator new (whole, std::align_val_t{kHugePage});
  // advice only: where transparent huge pages are off, the memory serves as it is
  (void)madvise(p, whole, MADV_HUGEPAGE);
  return p;
}

void free_large(void* p) {
  ::operator delete (p, std::align_val_t{kHugePage});
}

#else

void* allocate_large(std::size_t bytes) {
  return ::operator new(bytes);
}

void free_large(void* p) {
  ::operator delete(p);
}

#endif

}  // namespace dualarm::detail
