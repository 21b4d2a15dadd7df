cmake_minimum_required(VERSION 3.25)
project(Facet VERSION 1.0.0
        DESCRIPTION "Flat, Gouraud and Phong shading in Vulkan, on lavapipe or a GPU"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACET_SANITIZE "Build Facet's own code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FACET_BUILD_STUDY "Build the speed / accuracy study tool (apps/facet_study)" ON)
option(FACET_FUZZ "Build only the loaders' libFuzzer target (clang; scripts/fuzz.sh)" OFF)
option(BUILD_SHARED_LIBS "Build the engine as a shared library (libfacet_engine.so)" OFF)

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
include(GNUInstallDirs)
# Installed programs find a shared engine relative to themselves, so the tree can be moved.
file(RELATIVE_PATH FACET_BIN_TO_LIB "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${FACET_BIN_TO_LIB}")
# The image module's place under the prefix: the programs look in ../lib/facet from bin/.
set(FACET_IMAGE_MODULE_DIR lib/facet)
# The Debian package's prefix (CPACK_PACKAGING_INSTALL_PREFIX in cmake/FacetPackaging.cmake).
set(FACET_PACKAGE_PREFIX /usr)

add_subdirectory(shaders)
add_subdirectory(engine)
# The independent CPU oracle (oracle/) serves the test suite and the study tool.
if(FACET_BUILD_TESTS OR FACET_BUILD_STUDY)
  add_subdirectory(oracle)
endif()
add_subdirectory(apps)
if(FACET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# install(), FacetConfig.cmake, facet.pc, CPack (.deb), the API reference (Doxygen).
include(cmake/FacetPackaging.cmake)
