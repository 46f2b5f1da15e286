// The freed-memory setting open_session() makes (platforms/context/heap_retention.hpp): a large
// block freed and allocated again is not faulted in a second time. Without the setting glibc
// serves a 16 MiB block from mmap and gives it back on free, so touching the next one costs a
// fault a page (4,096 of them); llvmpipe paid that for its pass memory on every pass.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "platforms/context/heap_retention.hpp"

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Faults taken to allocate, fill and free `bytes`.
long faults_to_fill(size_t bytes) {
  const long before = minor_faults();
  auto* p = static_cast<unsigned char*>(std::malloc(bytes));
  std::memset(p, 1, bytes);
  volatile unsigned char keep = p[bytes / 2];
  (void)keep;
  std::free(p);
  return minor_faults() - before;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
TEST(HeapRetention, the_sanitizers_allocator_takes_no_such_setting) {
  // Their allocator replaces glibc's; the session goes on without the setting.
  EXPECT_FALSE(twinlight::platform::retain_freed_heap());
}
#else
TEST(HeapRetention, a_freed_large_block_is_not_faulted_in_again) {
  constexpr size_t kBytes = 16u << 20;  // 4,096 pages
  ASSERT_TRUE(twinlight::platform::retain_freed_heap());
  faults_to_fill(kBytes);  // the first fill faults its pages in
  const long again = faults_to_fill(kBytes);
  std::printf("16 MiB block filled again: %ld minor faults (4,096 pages)\n", again);
  EXPECT_LT(again, 64);
}
#endif

}  // namespace
