# SPDX-License-Identifier: MIT
# Two programs built against an installed Facet, the way another project uses it:
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<Facet's install prefix>
#   cmake --build build/examples
cmake_minimum_required(VERSION 3.25)
project(FacetExamples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Facet 1.0 REQUIRED)

add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE Facet::engine)

add_executable(render_gltf render_gltf.cpp)
target_link_libraries(render_gltf PRIVATE Facet::engine)
