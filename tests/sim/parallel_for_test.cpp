#include "des/parallel_for.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace gremlins::sim {
namespace {

TEST(ParallelFor, EveryIndexRunsOnceWhateverTheThreadCount) {
  for (const unsigned threads : {1u, 2u, 5u}) {
    std::vector<int> hits(1000, 0);
    des::parallel_for(hits.size(), threads,
                      [&](std::size_t i) { hits[i] += static_cast<int>(i) + 1; });
    for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], static_cast<int>(i) + 1);
  }
}

TEST(ParallelFor, TheFirstExceptionIsRethrownAfterEveryThreadHasFinished) {
  std::vector<int> hits(200, 0);
  EXPECT_THROW(des::parallel_for(hits.size(), 3,
                                 [&](std::size_t i) {
                                   if (i == 17) throw std::runtime_error("trial 17");
                                   hits[i] = 1;
                                 }),
               std::runtime_error);
  EXPECT_EQ(hits[17], 0);
}

}  // namespace
}  // namespace gremlins::sim
