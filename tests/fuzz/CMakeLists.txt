# Two roles. In the fuzz configuration (FACET_FUZZ=ON, clang, driven by scripts/fuzz.sh) it builds
# the loaders alone -- scene files, glTF, the shapes they build, tinygltf -- with libFuzzer and
# AddressSanitizer, and the fuzz target. In the normal build it adds the CTest entry that runs
# scripts/fuzz.sh for a bounded time.
if(FACET_FUZZ)
  set(engine ${PROJECT_SOURCE_DIR}/engine)
  file(GLOB loader_sources CONFIGURE_DEPENDS
    ${engine}/src/scene/*.cpp ${engine}/src/geometry/*.cpp ${engine}/src/gltf/*.cpp)
  list(APPEND loader_sources ${engine}/src/errors.cpp ${engine}/src/limits.cpp)
  set(fuzz_flags -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_library(facet_loaders STATIC ${loader_sources})
  target_include_directories(facet_loaders PUBLIC ${engine}/include PRIVATE ${engine}/src)
  target_link_libraries(facet_loaders PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(facet_loaders PRIVATE ${fuzz_flags})

  add_executable(facet_loader_fuzzer loader_fuzzer.cpp)
  target_link_libraries(facet_loader_fuzzer PRIVATE facet_loaders facet_warnings)
  target_compile_options(facet_loader_fuzzer PRIVATE -fsanitize=fuzzer,address)
  target_link_options(facet_loader_fuzzer PRIVATE -fsanitize=fuzzer,address)
  return()
endif()

# The CI entry: a fresh clang build of the fuzzer, then 60 seconds of fuzzing from the seed
# corpus. Only in the plain release build (the fuzzer has its own sanitizers).
find_program(FACET_CLANGXX clang++)
if(FACET_CLANGXX AND NOT FACET_SANITIZE)
  add_test(NAME fuzz.LoadersFor60Seconds
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 60 ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.LoadersFor60Seconds PROPERTIES TIMEOUT 900 LABELS fuzz)
endif()
