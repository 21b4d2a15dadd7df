# The interactive window (GLFW 3 from Debian's libglfw3-dev, X11). GLFW stays out of the engine:
# the app makes the window and its surface, the engine's Presenter does the rest.
find_package(glfw3 3.3 REQUIRED)
add_executable(facet_view main.cpp controls.cpp bindings.cpp script.cpp)
target_link_libraries(facet_view PRIVATE facet::engine glfw Vulkan::Vulkan facet_warnings)
