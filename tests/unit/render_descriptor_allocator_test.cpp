// SPDX-License-Identifier: MIT
// The descriptor set handle's ownership contract
// (engine/src/render/descriptor_allocator.hpp), without a device: move-only,
// noexcept moves that empty the source, and release() handing the raw handle
// back so nothing is freed.
#include <cstdint>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

#include "render/descriptor_allocator.hpp"

namespace facet {
namespace {

using render::DescriptorSet;

static_assert(!std::is_copy_constructible_v<DescriptorSet>);
static_assert(!std::is_copy_assignable_v<DescriptorSet>);
static_assert(std::is_nothrow_move_constructible_v<DescriptorSet>);
static_assert(std::is_nothrow_move_assignable_v<DescriptorSet>);
static_assert(!std::is_copy_constructible_v<render::DescriptorAllocator>);

template <typename Handle>
Handle fake(std::uintptr_t value) {
  return reinterpret_cast<Handle>(value);
}

TEST(RenderDescriptorAllocator, DefaultSetIsEmpty) {
  DescriptorSet set;
  EXPECT_FALSE(set);
  EXPECT_EQ(set.get(), VK_NULL_HANDLE);
  set.reset();  // nothing to free
  EXPECT_EQ(set.release(), VK_NULL_HANDLE);
}

TEST(RenderDescriptorAllocator, MovesTransferOwnershipAndReleaseHandsItBack) {
  const auto pool = fake<VkDescriptorPool>(0x1000);
  const auto raw = fake<VkDescriptorSet>(0x2000);
  DescriptorSet first(VK_NULL_HANDLE, pool, raw);
  EXPECT_TRUE(first);
  DescriptorSet second(std::move(first));
  EXPECT_FALSE(first);  // NOLINT(bugprone-use-after-move): the moved-from state
                        // is the contract
  EXPECT_EQ(second.get(), raw);
  EXPECT_EQ(second.pool(), pool);
  DescriptorSet third;
  third = std::move(second);
  EXPECT_FALSE(second);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(third.get(), raw);
  EXPECT_EQ(third.release(),
            raw);  // the set is not freed: no device call is made
  EXPECT_FALSE(third);
}

}  // namespace
}  // namespace facet
