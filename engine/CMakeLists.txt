file(GLOB_RECURSE FACET_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER FACET_ENGINE_SOURCES EXCLUDE REGEX "src/gltf/tinygltf_implementation\\.cpp$")

# tinygltf's implementation (Debian's header-only libtinygltf-dev) in its own target: third-party
# code, so it gets the sanitizers but not Facet's warning flags. Its objects go into the engine
# itself, so an installed static engine needs no second archive.
add_library(facet_tinygltf OBJECT src/gltf/tinygltf_implementation.cpp)
target_link_libraries(facet_tinygltf PRIVATE nlohmann_json::nlohmann_json facet_sanitizers)
set_target_properties(facet_tinygltf PROPERTIES POSITION_INDEPENDENT_CODE ON)

# facet/version.hpp: the project's version, generated (and installed with the other headers).
configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/facet/version.hpp" @ONLY)

# Static by default; BUILD_SHARED_LIBS=ON gives libfacet_engine.so. Position-independent either
# way, so that the static archive can also go into a consumer's shared library.
find_package(PNG REQUIRED)
add_library(facet_engine ${FACET_ENGINE_SOURCES} $<TARGET_OBJECTS:facet_tinygltf>)
add_library(facet::engine ALIAS facet_engine)
add_library(Facet::engine ALIAS facet_engine)  # the installed package's name, for add_subdirectory
set_target_properties(facet_engine PROPERTIES
  EXPORT_NAME engine POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(facet_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
# PUBLIC exactly where a public header needs it: glm (mesh.hpp, scene.hpp), the Vulkan headers
# (presenter.hpp includes vulkan.h), nlohmann/json (strict_json.hpp). The rest is private; a
# static engine's private libraries reach its consumers through FacetConfig.cmake (find_dependency)
# and facet.pc (Requires.private). Build-only helpers (warning flags, embedded shaders) stay out
# of the installed interface.
target_link_libraries(facet_engine
  PUBLIC glm::glm Vulkan::Headers nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:facet_warnings> $<BUILD_INTERFACE:facet_shaders> Vulkan::Vulkan
          Threads::Threads PNG::PNG
          $<BUILD_INTERFACE:PkgConfig::LIBDEFLATE> $<INSTALL_INTERFACE:Facet::libdeflate>
          ${CMAKE_DL_LIBS})

# The engine's internal headers (engine/src) for the programs and tests of this tree that exercise
# what users do not see (the automatic choice's model and candidates: apps/facet_study, the unit
# and device tests). Build tree only: neither installed nor exported.
add_library(facet_engine_internal INTERFACE)
target_include_directories(facet_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(facet_engine_internal INTERFACE facet_engine)

# OpenImageIO only in the image module, loaded at run time (src/image_module_loader.cpp), so that
# programs do not load its ~250 shared libraries before main(). Same sanitizer flags as the engine.
# Installed at lib/facet/, where the installed programs look for it (../lib/facet from bin/).
add_library(facet_image_io MODULE image_io_module/image_io_module.cpp)
target_include_directories(facet_image_io PRIVATE include src)
target_link_libraries(facet_image_io PRIVATE facet_warnings PkgConfig::OIIO)
set_target_properties(facet_image_io PROPERTIES OUTPUT_NAME facet_image_io
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(facet_engine facet_image_io)
# Where the loader looks (src/image_module_loader.cpp): beside the program or the shared engine,
# then the build tree, this build's install prefix and the Debian package's (/usr, CPack).
set_property(SOURCE src/image_module_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             "FACET_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:facet_image_io>\""
             "FACET_IMAGE_MODULE_INSTALL_PATH=\"${CMAKE_INSTALL_PREFIX}/${FACET_IMAGE_MODULE_DIR}/$<TARGET_FILE_NAME:facet_image_io>\""
             "FACET_IMAGE_MODULE_PACKAGE_PATH=\"${FACET_PACKAGE_PREFIX}/${FACET_IMAGE_MODULE_DIR}/$<TARGET_FILE_NAME:facet_image_io>\"")

install(TARGETS facet_engine EXPORT FacetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime NAMELINK_COMPONENT Development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
install(DIRECTORY include/facet "${CMAKE_CURRENT_BINARY_DIR}/include/facet"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS facet_image_io LIBRARY DESTINATION ${FACET_IMAGE_MODULE_DIR} COMPONENT Runtime)
