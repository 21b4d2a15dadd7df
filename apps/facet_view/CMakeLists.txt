# The interactive window (GLFW 3 from Debian's libglfw3-dev, X11). GLFW stays out of the engine:
# the app makes the window and its surface, the engine's Presenter does the rest.
find_package(glfw3 3.3 REQUIRED)
# What needs no window (controls, script parser, the glTF screenshot's scene file), apart so that
# tests can link it.
add_library(facet_view_core STATIC controls.cpp gltf_replay.cpp script.cpp)
target_include_directories(facet_view_core PUBLIC .)
target_link_libraries(facet_view_core PUBLIC facet::engine PRIVATE facet_warnings)
add_executable(facet_view main.cpp bindings.cpp)
target_link_libraries(facet_view PRIVATE facet_view_core facet_cli glfw Vulkan::Vulkan facet_warnings)
