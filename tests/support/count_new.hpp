// SPDX-License-Identifier: MIT
// Replaces the global operator new/delete with a counting malloc/free pair, for the no-allocation
// tests. Include in exactly one translation unit of a test executable (the replacement must be
// defined once); read the count from cfddem_test::g_news.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace cfddem_test {
inline std::atomic<long> g_news{0};  ///< operator new calls so far
}  // namespace cfddem_test

void* operator new(std::size_t n) {
  ++cfddem_test::g_news;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // malloc/free pair of the replacement
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
