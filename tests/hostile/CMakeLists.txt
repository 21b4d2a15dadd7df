# Hostile input to the tools as a user meets them (docs/BATCH.md, "Where outputs and scenes may
# lie"; docs/LIMITS.md): each case must exit 2 before rendering, with a message that names the
# file, the field and the value, and must leave every file outside the output folder untouched.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(hostile_script ${CMAKE_CURRENT_SOURCE_DIR}/hostile_test.py)
set(hostile_work ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(case nul_in_output output_outside two_jobs_one_file scene_outside
             escaped_messages names_the_file_system_cannot_take special_files
             memory_budget)
  add_test(NAME hostile.${case}
           COMMAND ${Python3_EXECUTABLE} ${hostile_script} $<TARGET_FILE:facet>
                   $<TARGET_FILE:facet_batch> ${PROJECT_SOURCE_DIR}/scenes ${hostile_work} ${case})
endforeach()
