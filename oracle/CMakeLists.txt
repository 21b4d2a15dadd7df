# SPDX-License-Identifier: MIT
# The independent CPU oracle the test suite and the study compare GPU images against: an
# edge-function rasterizer that follows the GPU's conventions (reference_renderer) and an analytic
# ray caster for spheres, planes, tori and the teapot's Bezier patches (ray_caster,
# bezier_surface). It links no engine code: it reads the scene's plain data (facet/scene.hpp,
# mesh.hpp, texture.hpp, image.hpp: structs, enums and inline members) and nothing else, and
# facet_oracle_standalone below fails to link if any oracle file calls an engine function.
add_library(facet_oracle STATIC
  src/colour.cpp
  src/transforms.cpp
  src/shading.cpp
  src/texture_sampling.cpp
  src/surface_material.cpp
  src/draw_order.cpp
  src/reference_renderer.cpp
  src/ray_caster.cpp
  src/bezier_surface.cpp
  src/teapot_patches.cpp
  src/error_metrics.cpp)
# The engine's public headers for their plain types only (the link above stays engine-free).
target_include_directories(facet_oracle
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(facet_oracle PUBLIC glm::glm PRIVATE facet_warnings)

# The teapot's patches from the asset itself (src/teapot_patches.cpp says why), as a string.
set(FACET_TEAPOT_ASSET "${PROJECT_SOURCE_DIR}/assets/teapot.bpt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${FACET_TEAPOT_ASSET}")
file(READ "${FACET_TEAPOT_ASSET}" FACET_TEAPOT_TEXT)
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/teapot_bpt.inc"
     CONTENT "R\"bpt(@FACET_TEAPOT_TEXT@)bpt\"\n" @ONLY)

# The whole archive, linked without the engine: an engine function called anywhere in the oracle
# is an undefined symbol here, so the build fails.
add_executable(facet_oracle_standalone link_check.cpp)
target_link_libraries(facet_oracle_standalone
  PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,facet_oracle>" facet_warnings)
