# Two roles. In the fuzz configuration (FACET_FUZZ=ON, clang, driven by scripts/fuzz.sh) it builds
# the loaders alone -- scene files, glTF, the shapes they build, tinygltf -- with libFuzzer and
# AddressSanitizer, and the fuzz targets (the loaders, scene files with models, batch job files).
# In the normal build it adds the CTest entry that runs scripts/fuzz.sh for a bounded time.
if(FACET_FUZZ)
  set(engine ${PROJECT_SOURCE_DIR}/engine)
  file(GLOB loader_sources CONFIGURE_DEPENDS
    ${engine}/src/io/*.cpp ${engine}/src/scene/*.cpp ${engine}/src/scene_rules/*.cpp
    ${engine}/src/geometry/*.cpp ${engine}/src/gltf/*.cpp)
  # glTF textures are decoded through the image module (image_io.cpp, which also holds the
  # engine's PNG writer and reader), as in the engine.
  list(APPEND loader_sources ${engine}/src/errors.cpp ${engine}/src/limits.cpp
       ${engine}/src/image_io.cpp ${engine}/src/image_module_loader.cpp
       ${engine}/src/png_io.cpp)
  find_package(PkgConfig REQUIRED)
  find_package(PNG REQUIRED)
  find_package(Threads REQUIRED)
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  set(fuzz_flags -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_library(facet_loaders STATIC ${loader_sources})
  target_include_directories(facet_loaders PUBLIC ${engine}/include PRIVATE ${engine}/src)
  target_link_libraries(facet_loaders PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json
                        PUBLIC PNG::PNG PkgConfig::LIBDEFLATE Threads::Threads ${CMAKE_DL_LIBS})
  target_compile_options(facet_loaders PRIVATE ${fuzz_flags})

  # The image module itself (OpenImageIO), loaded at run time from where it is built; not
  # instrumented (OpenImageIO and its codecs are not), but every input reaches it through the
  # loader's header checks and limits.
  add_library(facet_image_io MODULE ${engine}/image_io_module/image_io_module.cpp)
  target_include_directories(facet_image_io PRIVATE ${engine}/include ${engine}/src)
  target_link_libraries(facet_image_io PRIVATE PkgConfig::OIIO)
  set_target_properties(facet_image_io PROPERTIES CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  set_property(SOURCE ${engine}/src/image_module_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               "FACET_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:facet_image_io>\"")
  add_dependencies(facet_loaders facet_image_io)

  add_executable(facet_loader_fuzzer loader_fuzzer.cpp)
  target_link_libraries(facet_loader_fuzzer PRIVATE facet_loaders facet_warnings)
  target_compile_options(facet_loader_fuzzer PRIVATE -fsanitize=fuzzer,address)
  target_link_options(facet_loader_fuzzer PRIVATE -fsanitize=fuzzer,address)

  # Scene files that place glTF models, the files written to a scratch folder.
  add_executable(facet_scene_models_fuzzer scene_models_fuzzer.cpp)
  target_link_libraries(facet_scene_models_fuzzer PRIVATE facet_loaders facet_warnings)
  target_compile_options(facet_scene_models_fuzzer PRIVATE -fsanitize=fuzzer,address)
  target_link_options(facet_scene_models_fuzzer PRIVATE -fsanitize=fuzzer,address)

  # facet_batch's job file reader (apps/facet_batch/batch: the parser, the expansion, the output
  # templates) over the same loaders; it needs no device.
  set(batch ${PROJECT_SOURCE_DIR}/apps/facet_batch)
  add_executable(facet_job_file_fuzzer job_file_fuzzer.cpp ${batch}/batch/job.cpp
                                       ${batch}/batch/output_template.cpp)
  target_include_directories(facet_job_file_fuzzer PRIVATE ${batch} ${engine}/src)
  target_link_libraries(facet_job_file_fuzzer PRIVATE facet_loaders facet_warnings
                                                      nlohmann_json::nlohmann_json)
  target_compile_options(facet_job_file_fuzzer PRIVATE -fsanitize=fuzzer,address)
  target_link_options(facet_job_file_fuzzer PRIVATE -fsanitize=fuzzer,address)

  # Line coverage of the corpus (FACET_FUZZ_COVERAGE=ON; scripts/fuzz.sh coverage): clang's
  # source-based coverage on the loaders and the targets.
  option(FACET_FUZZ_COVERAGE "Instrument the fuzz build for llvm-cov" OFF)
  if(FACET_FUZZ_COVERAGE)
    foreach(target facet_loaders facet_loader_fuzzer facet_scene_models_fuzzer
                   facet_job_file_fuzzer)
      target_compile_options(${target} PRIVATE -fprofile-instr-generate -fcoverage-mapping)
      target_link_options(${target} PRIVATE -fprofile-instr-generate)
    endforeach()
  endif()
  return()
endif()

# The CI entry: a fresh clang build of the fuzz targets, then 60 seconds of fuzzing shared
# among them (20 each), each from its seed corpus. Only in the plain release build (the fuzzers
# have their own sanitizers).
find_program(FACET_CLANGXX clang++)
if(FACET_CLANGXX AND NOT FACET_SANITIZE)
  add_test(NAME fuzz.LoadersFor60Seconds
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 60 ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.LoadersFor60Seconds PROPERTIES TIMEOUT 900 LABELS fuzz)
endif()
