find_package(GTest REQUIRED)
include(GoogleTest)

# The oracle (oracle/) is added by the top-level CMakeLists.txt.

# Tests that need no Vulkan device: geometry, scene files, the oracle itself.
file(GLOB FACET_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(facet_unit_tests ${FACET_UNIT_TESTS})
target_link_libraries(facet_unit_tests PRIVATE facet::engine facet_engine_internal facet_oracle
                                               facet_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(facet_unit_tests PRIVATE
  FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The pipeline key's test includes shaders/spec_constants.h (through facet_shaders).
target_link_libraries(facet_unit_tests PRIVATE facet_shaders)
gtest_discover_tests(facet_unit_tests DISCOVERY_TIMEOUT 60)

# Tests that render on the Vulkan device (lavapipe by default) with validation on, and compare
# against the CPU reference or the analytic ray cast. Test data is read from the source tree
# (FACET_SOURCE_DIR), e.g. the peer's images in tests/data/peer/ (peer_regression_test.cpp).
file(GLOB FACET_GPU_TESTS CONFIGURE_DEPENDS gpu/*.cpp)
add_executable(facet_gpu_tests ${FACET_GPU_TESTS} support/gpu_test.cpp support/image_compare.cpp)
target_include_directories(facet_gpu_tests PRIVATE support)
target_link_libraries(facet_gpu_tests PRIVATE facet::engine facet_engine_internal facet_oracle
                                              facet_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(facet_gpu_tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   FACET_CLI="$<TARGET_FILE:facet>")
add_dependencies(facet_gpu_tests facet)
gtest_discover_tests(facet_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)

# The command-line tool: exit codes and messages for bad input.
add_subdirectory(cli)
add_subdirectory(window)
# Device faults injected by a layer of our own (docs/TESTING.md, "Device faults").
add_subdirectory(fault)
add_subdirectory(fuzz)

# The batch renderer: job files, kill and resume, shards, bad input.
add_subdirectory(batch)

# Hostile input to the tools: confined outputs and scenes, special files, limits.
add_subdirectory(hostile)

# The installed library: headers alone, the API reference, install + find_package + .deb.
add_subdirectory(packaging)
