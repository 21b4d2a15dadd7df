# The batch renderer. The job file reader, sharding, output checks and the run loop are a library
# of their own so that tests/batch can test them without the command line.
add_library(facet_batch_core STATIC
  batch/job.cpp batch/output_template.cpp batch/outputs.cpp batch/progress.cpp batch/run.cpp
  batch/shard.cpp)
target_include_directories(facet_batch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Scene paths in job files follow the engine's rules for glTF URIs (gltf/uri_rules.hpp).
target_include_directories(facet_batch_core PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(facet_batch_core
  PUBLIC facet::engine Threads::Threads
  PRIVATE facet_warnings nlohmann_json::nlohmann_json)

add_executable(facet_batch main.cpp)
target_link_libraries(facet_batch PRIVATE facet_batch_core facet_cli facet_warnings)
