#include <gtest/gtest.h>

#include <vector>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/nn/small_gemv.hpp"
#include "gaitdds/core/util/memory.hpp"

using namespace gaitdds::core::nn;

TEST(SmallGemv, MatchesEigenForEveryRowCountItHandles) {
  for (std::size_t rows = 16; rows <= 288; rows += 16) {  // above 128 in bands of rows
    for (const std::size_t cols : {1U, 6U, 128U, 360U}) {
      const MatrixX<float> w = MatrixX<float>::Random(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
      const VectorX<float> x = VectorX<float>::Random(static_cast<Eigen::Index>(cols));
      const VectorX<float> expected = w * x;
      VectorX<float> y(static_cast<Eigen::Index>(rows));
      ASSERT_TRUE(small_gemv(w.data(), rows, cols, x.data(), y.data()));
      for (Eigen::Index r = 0; r < y.size(); ++r) {
        ASSERT_NEAR(y(r), expected(r), 1e-4F) << rows << "x" << cols << " row " << r;
      }
    }
  }
}

TEST(SmallGemv, WorksOnUnalignedDataAndDeclinesOtherShapes) {
  std::vector<float> storage(16 * 3 + 1, 1.0F);
  std::vector<float> x(3 + 1, 2.0F);
  std::vector<float> y(16 + 1, 0.0F);
  ASSERT_TRUE(small_gemv(storage.data() + 1, 16, 3, x.data() + 1, y.data() + 1));
  EXPECT_EQ(y[1], 6.0F);
  EXPECT_EQ(y[16], 6.0F);
  EXPECT_EQ(y[0], 0.0F);
  EXPECT_FALSE(small_gemv(storage.data(), 3, 16, x.data(), y.data()));
  EXPECT_FALSE(small_gemv(storage.data(), 229, 1, x.data(), y.data()));
  EXPECT_FALSE(small_gemv(storage.data(), 0, 1, x.data(), y.data()));
}

TEST(Memory, TheCLibraryAcceptsKeepingFreedMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces malloc, and its allocator ignores mallopt";
#else
  EXPECT_TRUE(gaitdds::core::util::keep_freed_memory_for_reuse());
#endif
}
