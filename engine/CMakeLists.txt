file(GLOB_RECURSE FACET_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER FACET_ENGINE_SOURCES EXCLUDE REGEX "src/gltf/tinygltf_implementation\\.cpp$")

# tinygltf's implementation (Debian's header-only libtinygltf-dev) in its own target: third-party
# code, so it gets the sanitizers but not Facet's warning flags.
add_library(facet_tinygltf STATIC src/gltf/tinygltf_implementation.cpp)
target_link_libraries(facet_tinygltf PRIVATE nlohmann_json::nlohmann_json facet_sanitizers)
set_target_properties(facet_tinygltf PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(facet_engine STATIC ${FACET_ENGINE_SOURCES})
add_library(facet::engine ALIAS facet_engine)
target_include_directories(facet_engine PUBLIC include PRIVATE src)
target_link_libraries(facet_engine
  PUBLIC glm::glm
  PRIVATE facet_warnings facet_shaders Vulkan::Vulkan PkgConfig::OIIO
          nlohmann_json::nlohmann_json Threads::Threads facet_tinygltf)
