# SPDX-License-Identifier: MIT
# What `cmake --install` puts where, the package files a consumer finds Facet through
# (FacetConfig.cmake, FacetConfigVersion.cmake, facet.pc), the .deb (CPack) and the API reference
# (Doxygen). Included at the end of the top-level CMakeLists.txt, once every target exists.
include(CMakePackageConfigHelpers)

# The tools. They find the image module at ../lib/facet from their own directory, so the
# installed tree can be moved (engine/src/image_module_loader.cpp).
set(FACET_INSTALLED_TOOLS facet facet_batch facet_view facet_bench)
if(FACET_BUILD_STUDY)
  list(APPEND FACET_INSTALLED_TOOLS facet_study)
endif()
install(TARGETS ${FACET_INSTALLED_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT Runtime)

# Documentation and example scenes.
file(GLOB FACET_DOC_PAGES "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES README.md CHANGELOG.md LICENSE third_party_notes.md ${FACET_DOC_PAGES}
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
install(DIRECTORY docs/images DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/facet/scenes COMPONENT Runtime)

# find_package(Facet 1.0): Facet::engine, with its dependencies found by find_dependency.
set(FACET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Facet)
install(EXPORT FacetTargets NAMESPACE Facet:: DESTINATION ${FACET_CMAKE_DIR}
        FILE FacetTargets.cmake COMPONENT Development)
configure_package_config_file(cmake/FacetConfig.cmake.in
  "${PROJECT_BINARY_DIR}/FacetConfig.cmake"
  INSTALL_DESTINATION ${FACET_CMAKE_DIR}
  PATH_VARS FACET_IMAGE_MODULE_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/FacetConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/FacetConfig.cmake" "${PROJECT_BINARY_DIR}/FacetConfigVersion.cmake"
        DESTINATION ${FACET_CMAKE_DIR} COMPONENT Development)

# pkg-config: facet.pc, relocatable (the prefix is found from the .pc file's own place).
set(FACET_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH FACET_PC_TO_PREFIX "${CMAKE_INSTALL_PREFIX}/${FACET_PKGCONFIG_DIR}"
     "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" FACET_PC_TO_PREFIX "${FACET_PC_TO_PREFIX}")
if(BUILD_SHARED_LIBS)
  set(FACET_PC_REQUIRES_PRIVATE "")
  set(FACET_PC_LIBS_PRIVATE "")
else()
  set(FACET_PC_REQUIRES_PRIVATE "Requires.private: libpng libdeflate")
  list(TRANSFORM CMAKE_DL_LIBS PREPEND "-l" OUTPUT_VARIABLE FACET_PC_DL)
  string(JOIN " " FACET_PC_DL ${FACET_PC_DL})
  set(FACET_PC_LIBS_PRIVATE "Libs.private: -lvulkan -pthread ${FACET_PC_DL}")
endif()
configure_file(cmake/facet.pc.in "${PROJECT_BINARY_DIR}/facet.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/facet.pc" DESTINATION ${FACET_PKGCONFIG_DIR}
        COMPONENT Development)

# cpack -G DEB: one package, facet, with the tools on PATH (/usr/bin), the engine, its headers and
# CMake / pkg-config files, the image module and the docs. Depends on the Debian 12 run-time
# packages the tools load; the -dev packages a static consumer also needs are recommended.
set(CPACK_PACKAGE_NAME facet)
set(CPACK_PACKAGE_VENDOR "Facet developers")
set(CPACK_PACKAGE_CONTACT "Facet developers <facet@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX ${FACET_PACKAGE_PREFIX})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Facet developers <facet@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.36), libstdc++6 (>= 12), libgcc-s1, libvulkan1, mesa-vulkan-drivers, libpng16-16, libdeflate0, libglfw3, libopenimageio2.4")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "libvulkan-dev, libglm-dev, nlohmann-json3-dev, libpng-dev, libdeflate-dev, pkg-config")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Facet renders flat, Gouraud and Phong shading (Blinn-Phong) in Vulkan, on the CPU through\nMesa's lavapipe or on a GPU. Tools: facet, facet_batch, facet_view, facet_bench,\nfacet_study; the engine library, its headers, FacetConfig.cmake and facet.pc.")
include(CPack)

# The API reference: `cmake --build <dir> --target docs` (Doxygen, Debian's doxygen package),
# written to <dir>/docs/api/html. The docs test (tests/packaging) builds it with warnings as errors.
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/docs/api"
    COMMAND ${CMAKE_COMMAND} -E env "FACET_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "FACET_DOXYGEN_OUTPUT=${PROJECT_BINARY_DIR}/docs/api"
            "FACET_VERSION=${PROJECT_VERSION}" ${DOXYGEN_EXECUTABLE} docs/Doxyfile
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Doxygen: the API reference in ${PROJECT_BINARY_DIR}/docs/api/html"
    VERBATIM)
endif()
