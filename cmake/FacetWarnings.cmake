# One INTERFACE target carries the warning flags (and the sanitizer flags when enabled), so that
# every Facet target gets the same ones and third-party code gets none.
add_library(facet_warnings INTERFACE)
target_compile_options(facet_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough
  # `VkFooCreateInfo info{VK_STRUCTURE_TYPE_FOO_CREATE_INFO};` value-initialises the rest: the
  # idiom every Vulkan code base uses, and exactly what we want.
  -Wno-missing-field-initializers)
if(FACET_WERROR)
  target_compile_options(facet_warnings INTERFACE -Werror)
endif()

add_library(facet_sanitizers INTERFACE)
if(FACET_SANITIZE)
  target_compile_options(facet_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(facet_sanitizers INTERFACE -fsanitize=address,undefined)
  # engine/src/vk/keep_loaded.hpp: the Vulkan driver and layers stay loaded for LeakSanitizer.
  target_compile_definitions(facet_sanitizers INTERFACE FACET_SANITIZER_BUILD)
endif()
target_link_libraries(facet_warnings INTERFACE facet_sanitizers)
