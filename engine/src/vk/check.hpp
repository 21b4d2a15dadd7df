// Tier two of the error scheme: a Vulkan call that should not fail. The message names the call,
// the VkResult and where it was made.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "facet/errors.hpp"

namespace facet::vk {

const char* resultName(VkResult result);

[[noreturn]] void throwVulkanError(const char* call, VkResult result, const char* file, int line);

}  // namespace facet::vk

#define FACET_VK_CHECK(call)                                                      \
  do {                                                                            \
    const VkResult facet_vk_result_ = (call);                                     \
    if (facet_vk_result_ != VK_SUCCESS)                                           \
      ::facet::vk::throwVulkanError(#call, facet_vk_result_, __FILE__, __LINE__); \
  } while (false)

// The same for a result kept from an earlier call (one that needs something done before the
// throw); `name` is the call's name, which the message gives, e.g. "vkWaitForFences".
#define FACET_VK_CHECK_RESULT(name, result)                                      \
  do {                                                                           \
    const VkResult facet_vk_result_ = (result);                                  \
    if (facet_vk_result_ != VK_SUCCESS)                                          \
      ::facet::vk::throwVulkanError(name, facet_vk_result_, __FILE__, __LINE__); \
  } while (false)
