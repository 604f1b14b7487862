// The draw's memo of shaded vertices (rtl_model/chip/command_processor.h): a vertex is found only
// in the draw that shaded it, only while the draw enables the memo, and only below its index
// limit; what it returns is the vertex it was given.
#include <gtest/gtest.h>

#include "rtl_model/chip/command_processor.h"

using rg1::chip::ShadedVertexMemo;
using rg1::chip::VertexCache;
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
  const ClipVertex* kept = m.insert(7, vertex(1.5f), 0);
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->a[rg1::core::kX], 1.5f);
  EXPECT_EQ(kept, m.find(7));
  ASSERT_NE(m.find(7), nullptr);
  EXPECT_EQ(m.find(7)->clip[0], 1.5);
  EXPECT_EQ(m.find(6), nullptr);
  m.insert(100000, vertex(2.0f), 3);  // grows
  ASSERT_NE(m.find(7), nullptr);
  EXPECT_EQ(m.find(7)->a[rg1::core::kX], 1.5f);
  EXPECT_EQ(&m.vertex(7), m.find(7));  // where the vertex is after the memo moved
  EXPECT_EQ(m.find(100000)->a[rg1::core::kX], 2.0f);
  EXPECT_EQ(m.cache_slot(100000), 3u);
  m.set_cache_slot(100000, 5);
  EXPECT_EQ(m.cache_slot(100000), 5u);
  m.begin_draw(true);  // a new draw: other state, other vertices
  EXPECT_EQ(m.find(7), nullptr);
  EXPECT_EQ(m.find(100000), nullptr);
}

// A vertex shaded ahead is held apart: find() does not know it until commit(), and the next draw
// forgets it.
TEST(ShadedVertexMemo, ShadedAheadIsFoundOnlyOnceCommitted) {
  ShadedVertexMemo m;
  m.begin_draw(true);
  EXPECT_FALSE(m.ahead(9));
  m.mark_ahead(9);
  m.ahead_vertex(9) = vertex(3.0f);
  EXPECT_TRUE(m.ahead(9));
  EXPECT_EQ(m.find(9), nullptr);
  m.mark_ahead(200000);  // grows: the vertex moves with the memo
  EXPECT_EQ(m.vertex(9).a[rg1::core::kX], 3.0f);
  const ClipVertex* kept = m.commit(9, 4, {}, 7);
  ASSERT_NE(m.find(9), nullptr);
  EXPECT_EQ(kept, m.find(9));
  EXPECT_EQ(m.find(9)->clip[0], 3.0);
  EXPECT_EQ(m.cache_slot(9), 4u);
  EXPECT_EQ(m.clip_code(9), 7u);
  m.begin_draw(true);
  EXPECT_FALSE(m.ahead(9));
  EXPECT_FALSE(m.ahead(200000));
  EXPECT_EQ(m.find(9), nullptr);
  m.begin_draw(false);
  m.mark_ahead(5);
  EXPECT_FALSE(m.ahead(5));  // off: nothing is held
}

TEST(ShadedVertexMemo, OffAndBeyondTheLimitRemembersNothing) {
  ShadedVertexMemo m;
  m.begin_draw(false);
  EXPECT_FALSE(m.keeps(3));
  EXPECT_EQ(m.insert(3, vertex(4.0f), 0), nullptr);
  EXPECT_EQ(m.find(3), nullptr);
  m.begin_draw(true);
  EXPECT_TRUE(m.keeps(ShadedVertexMemo::kMaxIndex - 1));
  EXPECT_FALSE(m.keeps(ShadedVertexMemo::kMaxIndex));
  EXPECT_EQ(m.insert(ShadedVertexMemo::kMaxIndex, vertex(5.0f), 0), nullptr);
  EXPECT_EQ(m.find(ShadedVertexMemo::kMaxIndex), nullptr);
}

// A tag-only insert (the memo keeps the vertex) moves the FIFO exactly as a full insert does:
// the same hits and the same evictions on a random index stream, for every small size.
TEST(VertexCache, TagOnlyInsertKeepsTheFifoOfInsert) {
  uint32_t seed = 12345;
  auto next = [&] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
  for (uint32_t entries : {1u, 2u, 3u, 5u, 16u}) {
    VertexCache full(entries), tags(entries);
    for (int i = 0; i < 20000; ++i) {
      const uint32_t index = next() % 40;
      const ClipVertex* hit = full.find(index);
      bool tag_hit = false;
      for (uint32_t s = 0; s < entries; ++s) tag_hit |= tags.holds_at(s, index);
      ASSERT_EQ(hit != nullptr, tag_hit) << entries << " " << i;
      if (hit) {
        EXPECT_EQ(hit->clip[0], static_cast<double>(index));
        continue;
      }
      ASSERT_EQ(full.next_slot(), tags.next_slot());
      const uint32_t slot = full.next_slot();
      full.insert(index, vertex(static_cast<float>(index)), {});
      tags.insert_tag(index);
      EXPECT_TRUE(tags.holds_at(slot, index));
      EXPECT_EQ(full.find_at(slot, index), full.find(index));
    }
  }
}
