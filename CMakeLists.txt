cmake_minimum_required(VERSION 3.25)
project(Facet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACET_SANITIZE "Build Facet's own code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FACET_BUILD_STUDY "Build the speed / accuracy study tool (apps/facet_study)" ON)
option(FACET_FUZZ "Build only the loaders' libFuzzer target (clang; scripts/fuzz.sh)" OFF)

if(FACET_FUZZ)
  find_package(glm REQUIRED)
  find_package(nlohmann_json REQUIRED)
  include(cmake/FacetWarnings.cmake)
  add_subdirectory(tests/fuzz)
  return()
endif()

# Everything comes from Debian packages; nothing is downloaded.
find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV installed, so
# take OpenImageIO from pkg-config instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# PNG output compresses with libdeflate (Debian libdeflate-dev; third_party_notes.md says why).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

include(cmake/FacetWarnings.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
# The independent CPU oracle (tests/oracle) serves the test suite and the study tool.
if(FACET_BUILD_TESTS OR FACET_BUILD_STUDY)
  add_subdirectory(tests/oracle)
endif()
add_subdirectory(apps)
if(FACET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
