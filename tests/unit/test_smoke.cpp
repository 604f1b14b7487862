#include <gtest/gtest.h>
#include "sim/compare/image.h"
TEST(Image, EqualityComparesPixels) {
  rg1::Image a(2, 2), b(2, 2);
  EXPECT_EQ(a, b);
  b.at(1, 1)[0] = 1;
  EXPECT_FALSE(a == b);
}
