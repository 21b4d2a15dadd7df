# GLSL -> SPIR-V at build time (glslang), validated (spirv-val), embedded as C arrays.
set(FACET_SHADERS facet.vert facet.frag flat.geom)
set(FACET_SHADER_HEADERS)
foreach(shader IN LISTS FACET_SHADERS)
  string(REPLACE "." "_" symbol "${shader}")
  set(spv "${CMAKE_CURRENT_BINARY_DIR}/${shader}.spv")
  set(header "${CMAKE_CURRENT_BINARY_DIR}/facet_shaders/${symbol}.h")
  add_custom_command(
    OUTPUT "${spv}" "${header}"
    COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 -o "${spv}"
            "${CMAKE_CURRENT_SOURCE_DIR}/${shader}"
    COMMAND "${SPIRV_VAL}" --target-env vulkan1.2 "${spv}"
    COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 --vn "facet_${symbol}_spv"
            -o "${header}" "${CMAKE_CURRENT_SOURCE_DIR}/${shader}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${shader}" "${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl"
    COMMENT "glslang + spirv-val: ${shader}"
    VERBATIM)
  list(APPEND FACET_SHADER_HEADERS "${header}")
endforeach()
add_custom_target(facet_shader_binaries DEPENDS ${FACET_SHADER_HEADERS})
add_library(facet_shaders INTERFACE)
add_dependencies(facet_shaders facet_shader_binaries)
target_include_directories(facet_shaders INTERFACE "${CMAKE_CURRENT_BINARY_DIR}")
