# facet_batch: the job file reader and shards without a device (facet_batch_tests), and the tool
# as a user meets it: killed and resumed, sharded, given bad input.
file(GLOB FACET_BATCH_TESTS CONFIGURE_DEPENDS *_test.cpp)
add_executable(facet_batch_tests ${FACET_BATCH_TESTS})
target_link_libraries(facet_batch_tests PRIVATE facet_batch_core facet_warnings
                                                GTest::gtest GTest::gtest_main)
target_compile_definitions(facet_batch_tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(facet_batch_tests DISCOVERY_TIMEOUT 60)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The manifest test parses YAML with Debian's python3-yaml (scripts/setup.sh), which only the
# system interpreter has when another Python (pyenv, a venv) comes first on PATH.
find_program(FACET_YAML_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FACET_YAML_PYTHON)
  set(FACET_YAML_PYTHON ${Python3_EXECUTABLE})
endif()
set(batch_tool $<TARGET_FILE:facet_batch>)
set(batch_scenes ${PROJECT_SOURCE_DIR}/scenes)
set(batch_work ${CMAKE_CURRENT_BINARY_DIR}/work)

add_test(NAME batch.KillAndResumeMatchesAnUninterruptedRun
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.py
                 ${batch_tool} ${batch_scenes} ${batch_work}/kill 20)
add_test(NAME batch.TwoRunsAtOnceRenderEachJobOnce
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_runs_test.py
                 ${batch_tool} ${batch_scenes} ${batch_work}/concurrent)
add_test(NAME batch.ShardsRenderEachJobExactlyOnce
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shard_test.py
                 ${batch_tool} ${batch_scenes} ${batch_work}/shard)
foreach(case malformed unknown_field missing_scene unwritable_folder size_over_device_limit
             full_disk)
  add_test(NAME batch.BadInput.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.py
                   ${batch_tool} ${batch_scenes} ${batch_work}/bad ${case})
endforeach()

# docs/BATCH.md's cluster examples, taken from the page: its Slurm array script on a one-node
# Slurm cluster the test starts (skipped where Slurm is not installed or cannot start), and its
# Kubernetes Indexed Job, parsed and its command line run once per completion index.
add_test(NAME batch.SlurmArrayOfTheDocsRendersEachJobOnceAndResumesARequeuedTask
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.py
                 ${batch_tool} ${batch_scenes} ${PROJECT_SOURCE_DIR}/docs/BATCH.md
                 ${batch_work}/slurm)
set_tests_properties(batch.SlurmArrayOfTheDocsRendersEachJobOnceAndResumesARequeuedTask
                     PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 240)
add_test(NAME batch.KubernetesIndexedJobOfTheDocsShardsTheJobList
         COMMAND ${FACET_YAML_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes_manifest_test.py
                 ${batch_tool} ${batch_scenes} ${PROJECT_SOURCE_DIR}/docs/BATCH.md
                 ${batch_work}/kubernetes)
set_tests_properties(batch.KubernetesIndexedJobOfTheDocsShardsTheJobList
                     PROPERTIES LABELS kubernetes SKIP_RETURN_CODE 77)
