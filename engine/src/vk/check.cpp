#include "vk/check.hpp"

namespace facet::vk {

const char* resultName(VkResult result) {
  switch (result) {
#define FACET_RESULT_CASE(name) \
  case name:                    \
    return #name;
    FACET_RESULT_CASE(VK_SUCCESS)
    FACET_RESULT_CASE(VK_NOT_READY)
    FACET_RESULT_CASE(VK_TIMEOUT)
    FACET_RESULT_CASE(VK_INCOMPLETE)
    FACET_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    FACET_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    FACET_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    FACET_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    FACET_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    FACET_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    FACET_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    FACET_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    FACET_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    FACET_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    FACET_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    FACET_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    FACET_RESULT_CASE(VK_ERROR_UNKNOWN)
    FACET_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    FACET_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
    FACET_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    FACET_RESULT_CASE(VK_SUBOPTIMAL_KHR)
    FACET_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef FACET_RESULT_CASE
    default:
      return "VkResult(unknown)";
  }
}

void throwVulkanError(const char* call, VkResult result, const char* file, int line) {
  throw VulkanError(std::string(call) + " failed with " + resultName(result) + " (" +
                    std::to_string(static_cast<int>(result)) + ") at " + file + ":" +
                    std::to_string(line));
}

}  // namespace facet::vk
