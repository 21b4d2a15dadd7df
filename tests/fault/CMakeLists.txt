# SPDX-License-Identifier: MIT
# Device faults: VK_LAYER_FACET_fault (fault_layer.cpp) fails the N-th Vulkan call of a chosen
# kind, and the tests run each tool through it (docs/TESTING.md, "Device faults"). The layer's
# manifest is generated into share/vulkan/implicit_layer.d/ of this build folder: an implicit
# layer, found where the tests put that share/ first on XDG_DATA_DIRS, and loaded only where
# FACET_FAULT_LAYER=1 (an implicit layer draws no loader warning, which --validation would count
# as a message, as VK_INSTANCE_LAYERS does).
add_library(facet_fault_layer MODULE fault_layer.cpp)
set_target_properties(facet_fault_layer PROPERTIES OUTPUT_NAME VkLayer_facet_fault PREFIX lib
                                                   CXX_VISIBILITY_PRESET hidden)
# Warnings as for Facet's own code, but no sanitizer: the layer is loaded into the sanitized
# programs, whose runtime checks the calls into it.
target_compile_options(facet_fault_layer PRIVATE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wold-style-cast
  -Wno-missing-field-initializers $<$<BOOL:${FACET_WERROR}>:-Werror>)
target_link_libraries(facet_fault_layer PRIVATE Vulkan::Headers)
set(fault_layer_share ${CMAKE_CURRENT_BINARY_DIR}/share)
file(GENERATE OUTPUT ${fault_layer_share}/vulkan/implicit_layer.d/VkLayer_facet_fault.json
     CONTENT [[{
  "file_format_version": "1.1.2",
  "layer": {
    "name": "VK_LAYER_FACET_fault",
    "type": "GLOBAL",
    "library_path": "$<TARGET_FILE:facet_fault_layer>",
    "api_version": "1.3.239",
    "implementation_version": "1",
    "description": "Facet's tests: fails the N-th call of a chosen kind (FACET_FAULT)",
    "enable_environment": {"FACET_FAULT_LAYER": "1"},
    "disable_environment": {"FACET_FAULT_LAYER_DISABLE": "1"}
  }
}
]])

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(fault_test ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.py)
set(fault_env "FACET_FAULT_LAYER_SHARE=${fault_layer_share}")
set(fault_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# facet: the context fails half-built; every allocation, image and buffer of a render fails in
# turn (out of device memory), then out of host memory at a few, and the device is lost at the
# submit and at the wait.
foreach(case context alloc_sweep image_sweep buffer_sweep host_memory device_lost_submit
             device_lost_wait)
  add_test(NAME fault.facet.${case}
           COMMAND ${Python3_EXECUTABLE} ${fault_test} facet ${case} $<TARGET_FILE:facet>
                   ${PROJECT_SOURCE_DIR}/scenes ${fault_work}/facet-${case})
endforeach()
# facet_batch: a lost device and a failed allocation part-way through; what was finished stays
# whole, and a run without the fault resumes.
foreach(case device_lost_submit device_lost_wait out_of_device_memory image_out_of_host_memory
             buffer_out_of_device_memory)
  add_test(NAME fault.batch.${case}
           COMMAND ${Python3_EXECUTABLE} ${fault_test} batch ${case} $<TARGET_FILE:facet_batch>
                   ${PROJECT_SOURCE_DIR}/scenes ${fault_work}/batch-${case})
endforeach()
if(TARGET facet_view AND XVFB)
  foreach(case acquire_out_of_date present_out_of_date acquire_surface_lost present_surface_lost
               device_lost_submit device_lost_present)
    add_test(NAME fault.view.${case}
             COMMAND ${Python3_EXECUTABLE} ${fault_test} view ${case} $<TARGET_FILE:facet_view>
                     ${PROJECT_SOURCE_DIR}/scenes ${fault_work}/view-${case}
                     ${PROJECT_SOURCE_DIR}/tests/window/xvfb.sh)
  endforeach()
endif()
get_property(fault_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${fault_tests} PROPERTIES ENVIRONMENT "${fault_env}" LABELS fault TIMEOUT 300)
foreach(test IN LISTS fault_tests)
  if(test MATCHES "^fault\\.view\\.")
    set_tests_properties(${test} PROPERTIES LABELS "fault;window" RESOURCE_LOCK xvfb)
  endif()
endforeach()
# The sweeps run facet some 20 times each (several minutes under the sanitizers on two cores).
set_tests_properties(fault.facet.alloc_sweep fault.facet.image_sweep fault.facet.buffer_sweep
                     PROPERTIES TIMEOUT 900)
