# The independent CPU oracle the test suite compares GPU images against: an edge-function
# rasterizer that follows the GPU's conventions (reference_renderer) and an analytic
# ray caster for spheres, planes, tori and the teapot's Bezier patches (ray_caster,
# bezier_surface). It shares no shading code with the
# shaders or the engine; it reads the engine's Scene and Mesh data only.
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
  src/error_metrics.cpp)
target_include_directories(facet_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facet_oracle PUBLIC facet_engine PRIVATE facet_warnings)
