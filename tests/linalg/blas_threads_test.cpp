#include "asekit/linalg/blas_threads.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace ase {
namespace {

// With OpenBLAS loaded (Debian's default BLAS) the guard gives one thread and restores the
// previous count when the last of several nested guards ends; with another BLAS the count
// is unknown (0) and the guard must leave it so.
TEST(SingleThreadedBlas, OneThreadWhileAliveAndRestoredAfterNestedGuards) {
  const int before = blas_thread_count();
  const int expected_inside = before > 0 ? 1 : 0;
  {
    SingleThreadedBlas outer;
    EXPECT_EQ(blas_thread_count(), expected_inside);
    std::thread worker([&] {
      SingleThreadedBlas inner;
      EXPECT_EQ(blas_thread_count(), expected_inside);
    });
    worker.join();
    EXPECT_EQ(blas_thread_count(), expected_inside);
  }
  EXPECT_EQ(blas_thread_count(), before);
}

}  // namespace
}  // namespace ase
