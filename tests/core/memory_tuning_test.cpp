// keepFreedMemoryForReuse: a freed block of several megabytes stays in the heap for the next
// solve instead of going back to the kernel (glibc would have served it with mmap and
// unmapped it at free).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "recto/core/memory_tuning.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace recto {
namespace {

#if defined(__GLIBC__)
TEST(MemoryTuning, FreedMegabytesStayInTheHeap) {
  keepFreedMemoryForReuse();
  constexpr std::size_t kBlock = 24u << 20;  // above glibc's default and adaptive mmap thresholds' start
  const struct mallinfo2 before = mallinfo2();
  void* block = std::malloc(kBlock);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBlock);
  const struct mallinfo2 held = mallinfo2();
  EXPECT_EQ(held.hblkhd, before.hblkhd) << "the block came from mmap";
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.fordblks, kBlock) << "the freed block went back to the kernel";
}
#endif

}  // namespace
}  // namespace recto
