// SPDX-License-Identifier: MIT
// The frames-in-flight bookkeeping (engine/src/render/frame_ring.hpp), without
// a device: free slots, frame ids, and the errors for a full ring and for
// unknown frames.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "render/frame_ring.hpp"

namespace facet {
namespace {

struct Slot {
  std::uint64_t id = 0;
  int name = 0;
};

render::FrameRing<Slot> ringOf(int count) {
  std::vector<Slot> slots;
  for (int i = 0; i < count; ++i) slots.push_back({0, i});
  return render::FrameRing<Slot>(std::move(slots));
}

TEST(RenderFrameRing, FillsFreeSlotsInOrderWithRisingIds) {
  render::FrameRing<Slot> ring = ringOf(2);
  EXPECT_EQ(ring.size(), 2u);
  Slot& first = ring.acquire();
  EXPECT_EQ(first.name, 0);
  EXPECT_EQ(ring.acquire().name, 0);  // acquiring alone does not occupy
  EXPECT_EQ(ring.occupy(first), 1u);
  Slot& second = ring.acquire();
  EXPECT_EQ(second.name, 1);
  EXPECT_EQ(ring.occupy(second), 2u);
  EXPECT_FALSE(ring.hasFree());
  EXPECT_EQ(&ring.slotOf(1), &first);
  EXPECT_EQ(&ring.slotOf(2), &second);
}

TEST(RenderFrameRing, AFullRingRefusesAnotherFrame) {
  render::FrameRing<Slot> ring = ringOf(1);
  ring.occupy(ring.acquire());
  try {
    ring.acquire();
    FAIL() << "no free slot expected";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "all 1 frames in flight are uncollected; collect one first");
  }
}

TEST(RenderFrameRing, CollectedFramesFreeTheirSlotAndIdsAreNeverReused) {
  render::FrameRing<Slot> ring = ringOf(2);
  const std::uint64_t a = ring.occupy(ring.acquire());
  const std::uint64_t b = ring.occupy(ring.acquire());
  render::FrameRing<Slot>::release(ring.slotOf(a));
  EXPECT_TRUE(ring.hasFree());
  Slot& again = ring.acquire();
  EXPECT_EQ(again.name, 0);
  const std::uint64_t c = ring.occupy(again);
  EXPECT_EQ(c, 3u);
  EXPECT_THROW(ring.slotOf(a), std::logic_error);  // collected
  EXPECT_EQ(ring.slotOf(b).name, 1);
}

TEST(RenderFrameRing, UnknownFramesAreErrors) {
  render::FrameRing<Slot> ring = ringOf(2);
  EXPECT_THROW(ring.slotOf(0),
               std::logic_error);  // 0 marks a free slot, never a frame
  try {
    ring.slotOf(7);
    FAIL() << "frame 7 was never submitted";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "frame 7 was never submitted or is collected");
  }
}

TEST(RenderFrameRing, IteratesEverySlot) {
  render::FrameRing<Slot> ring = ringOf(3);
  ring.occupy(ring.acquire());
  int busy = 0;
  int total = 0;
  for (const Slot& slot : ring) {
    ++total;
    busy += slot.id != 0 ? 1 : 0;
  }
  EXPECT_EQ(total, 3);
  EXPECT_EQ(busy, 1);
}

}  // namespace
}  // namespace facet
