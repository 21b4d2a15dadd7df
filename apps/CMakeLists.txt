# Flag parsing shared by the command-line tools (header only).
add_library(facet_cli INTERFACE)
target_include_directories(facet_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# --version --verbose creates a Renderer (command_line.hpp).
target_link_libraries(facet_cli INTERFACE facet::engine)

add_subdirectory(facet)
add_subdirectory(facet_bench)
add_subdirectory(facet_view)
add_subdirectory(facet_batch)
if(FACET_BUILD_STUDY)
  add_subdirectory(facet_study)
endif()
