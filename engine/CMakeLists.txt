file(GLOB_RECURSE FACET_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(facet_engine STATIC ${FACET_ENGINE_SOURCES})
add_library(facet::engine ALIAS facet_engine)
target_include_directories(facet_engine PUBLIC include PRIVATE src)
target_link_libraries(facet_engine
  PUBLIC glm::glm
  PRIVATE facet_warnings facet_shaders Vulkan::Vulkan PkgConfig::OIIO
          nlohmann_json::nlohmann_json Threads::Threads)
