// The shared parallel loop (linalg/parallel_for.hpp): every case exactly once, results
// independent of the thread count, BLAS single-threaded while workers run, errors propagated.
#include "asekit/linalg/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ase {
namespace {

TEST(ParallelFor, EveryCaseOnceWhateverTheThreadCount) {
  for (int threads : {0, 1, 2, 7}) {
    std::vector<int> hits(1000, 0);
    std::vector<double> out(1000, 0.0);
    parallel_for(hits.size(), threads, [&](std::size_t i) {
      ++hits[i];
      out[i] = std::sqrt(static_cast<double>(i));
    });
    for (std::size_t i = 0; i < hits.size(); ++i) {
      ASSERT_EQ(hits[i], 1) << i;
      ASSERT_EQ(out[i], std::sqrt(static_cast<double>(i)));
    }
  }
  parallel_for(0, 4, [](std::size_t) { FAIL() << "no case to run"; });
}

TEST(ParallelFor, OneBlasThreadInsideTheWorkers) {
  const int before = blas_thread_count();
  std::atomic<int> wrong{0};
  parallel_for(8, 2, [&](std::size_t) {
    if (before > 1 && blas_thread_count() != 1) ++wrong;
  });
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(blas_thread_count(), before);
}

TEST(ParallelFor, FirstErrorIsRethrownAfterTheWorkersStop) {
  std::atomic<int> started{0};
  EXPECT_THROW(parallel_for(100, 2,
                            [&](std::size_t i) {
                              ++started;
                              if (i == 3) throw std::runtime_error("case 3");
                            }),
               std::runtime_error);
  // With one worker no case starts after the error: cases 0..3 ran. (With two, the other
  // worker may finish every trivial case before the error is recorded.)
  started = 0;
  EXPECT_THROW(parallel_for(100, 1,
                            [&](std::size_t i) {
                              ++started;
                              if (i == 3) throw std::runtime_error("case 3");
                            }),
               std::runtime_error);
  EXPECT_EQ(started.load(), 4);
  EXPECT_EQ(thread_count(3), 3);
  EXPECT_GE(thread_count(0), 1);
}

}  // namespace
}  // namespace ase
