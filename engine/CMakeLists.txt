file(GLOB_RECURSE FACET_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER FACET_ENGINE_SOURCES EXCLUDE REGEX "src/gltf/tinygltf_implementation\\.cpp$")

# tinygltf's implementation (Debian's header-only libtinygltf-dev) in its own target: third-party
# code, so it gets the sanitizers but not Facet's warning flags.
add_library(facet_tinygltf STATIC src/gltf/tinygltf_implementation.cpp)
target_link_libraries(facet_tinygltf PRIVATE nlohmann_json::nlohmann_json facet_sanitizers)
set_target_properties(facet_tinygltf PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(PNG REQUIRED)
add_library(facet_engine STATIC ${FACET_ENGINE_SOURCES})
add_library(facet::engine ALIAS facet_engine)
target_include_directories(facet_engine PUBLIC include PRIVATE src)
target_link_libraries(facet_engine
  PUBLIC glm::glm
  PRIVATE facet_warnings facet_shaders Vulkan::Vulkan
          nlohmann_json::nlohmann_json Threads::Threads facet_tinygltf PNG::PNG PkgConfig::LIBDEFLATE
          ${CMAKE_DL_LIBS})

# OpenImageIO only in the image module, loaded at run time (src/image_io.cpp), so that programs
# do not load its ~250 shared libraries before main(). Same sanitizer flags as the engine.
add_library(facet_image_io MODULE image_io_module/image_io_module.cpp)
target_include_directories(facet_image_io PRIVATE include src)
target_link_libraries(facet_image_io PRIVATE facet_warnings PkgConfig::OIIO)
set_target_properties(facet_image_io PROPERTIES OUTPUT_NAME facet_image_io
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(facet_engine facet_image_io)
set_property(SOURCE src/image_io.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             "FACET_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:facet_image_io>\"")
