// The draw's memo of shaded vertices (rtl_model/chip/command_processor.h): a vertex is found only
// in the draw that shaded it, only while the draw enables the memo, and only below its index
// limit; what it returns is the vertex it was given.
#include <gtest/gtest.h>

#include "rtl_model/chip/command_processor.h"

using rg1::chip::ShadedVertexMemo;
using rg1::core::ClipVertex;

namespace {

ClipVertex vertex(float x) {
  ClipVertex v;
  v.a[rg1::core::kX] = x;
  v.clip[0] = x;
  return v;
}

}  // namespace

TEST(ShadedVertexMemo, FindsOnlyWhatThisDrawShaded) {
  ShadedVertexMemo m;
  m.begin_draw(true);
  EXPECT_EQ(m.find(7), nullptr);
  EXPECT_EQ(m.insert(7, vertex(1.5f), 0).a[rg1::core::kX], 1.5f);
  ASSERT_NE(m.find(7), nullptr);
  EXPECT_EQ(m.find(7)->clip[0], 1.5);
  EXPECT_EQ(m.find(6), nullptr);
  m.insert(100000, vertex(2.0f), 3);  // grows
  ASSERT_NE(m.find(7), nullptr);
  EXPECT_EQ(m.find(7)->a[rg1::core::kX], 1.5f);
  EXPECT_EQ(m.find(100000)->a[rg1::core::kX], 2.0f);
  EXPECT_EQ(m.cache_slot(100000), 3u);
  m.set_cache_slot(100000, 5);
  EXPECT_EQ(m.cache_slot(100000), 5u);
  m.begin_draw(true);  // a new draw: other state, other vertices
  EXPECT_EQ(m.find(7), nullptr);
  EXPECT_EQ(m.find(100000), nullptr);
}

TEST(ShadedVertexMemo, OffAndBeyondTheLimitRemembersNothing) {
  ShadedVertexMemo m;
  m.begin_draw(false);
  EXPECT_EQ(m.insert(3, vertex(4.0f), 0).a[rg1::core::kX], 4.0f);
  EXPECT_EQ(m.find(3), nullptr);
  m.begin_draw(true);
  EXPECT_EQ(m.insert(ShadedVertexMemo::kMaxIndex, vertex(5.0f), 0).a[rg1::core::kX], 5.0f);
  EXPECT_EQ(m.find(ShadedVertexMemo::kMaxIndex), nullptr);
}
