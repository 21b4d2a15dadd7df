# The window: facet_view under Xvfb (Debian's xvfb), driven by scripts, its screenshots compared
# with the headless renderer and the CPU reference. Each run starts an X server of its own
# (xvfb.sh, the display number chosen by the server); RESOURCE_LOCK only keeps the window tests
# from competing with each other for the two cores.
# The controls, the script parser and a glTF screenshot's scene file, without a window.
add_executable(facet_view_unit_tests controls_test.cpp gltf_replay_test.cpp)
target_link_libraries(facet_view_unit_tests PRIVATE facet_view_core facet_warnings GTest::gtest
                                                    GTest::gtest_main)
gtest_discover_tests(facet_view_unit_tests DISCOVERY_TIMEOUT 60)

find_program(XVFB Xvfb)
if(NOT XVFB)
  message(WARNING "Xvfb not found (Debian: xvfb): the window tests are not built")
  return()
endif()
set(xvfb_sh ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh)

add_executable(facet_window_tests window_test.cpp ../support/gpu_test.cpp
                                  ../support/image_compare.cpp)
target_include_directories(facet_window_tests PRIVATE ../support)
target_link_libraries(facet_window_tests PRIVATE facet::engine facet_oracle facet_warnings
                                                 GTest::gtest GTest::gtest_main)
target_compile_definitions(facet_window_tests PRIVATE
  FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACET_VIEW_BINARY="$<TARGET_FILE:facet_view>"
  FACET_CLI="$<TARGET_FILE:facet>"
  FACET_XVFB_SH="${xvfb_sh}")
add_dependencies(facet_window_tests facet_view facet)
gtest_discover_tests(facet_window_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS window RESOURCE_LOCK xvfb TIMEOUT 120)

# The viewer as a user meets it: help, exit codes and messages.
set(expect "${PROJECT_SOURCE_DIR}/tests/cli/expect.sh")
set(view $<TARGET_FILE:facet_view>)
set(xvfb ${xvfb_sh})
function(facet_view_test name code pattern)
  add_test(NAME view.${name} COMMAND "${expect}" ${code} "${pattern}" -- ${ARGN})
  set_tests_properties(view.${name} PROPERTIES LABELS window RESOURCE_LOCK xvfb)
endfunction()

facet_view_test(Help 0 "usage: facet_view" ${view} --help)
facet_view_test(HelpListsTheControls 0 "left drag +orbit the camera" ${view} --help)
facet_view_test(NoDisplayIsExitFour 4 "cannot open the display"
                env -u DISPLAY -u WAYLAND_DISPLAY ${view})
facet_view_test(MissingSceneNamesIt 2 "no-such-scene\\.json" ${view} no-such-scene.json)
facet_view_test(UnknownOption 2 "--frobnicate" ${view} --frobnicate)
facet_view_test(MissingScriptNamesIt 2 "no-such-script\\.txt: file" ${view} --script
                no-such-script.txt)
facet_view_test(BadScriptNamesFileAndLine 2 "bad_script\\.txt: line 3 = wiggle 1 2: unknown command"
                ${view} --script ${CMAKE_CURRENT_SOURCE_DIR}/bad_script.txt)
facet_view_test(UnknownKeyInScript 2 "unknown_key\\.txt: line 1 = key f13: no key is named"
                ${view} --script ${CMAKE_CURRENT_SOURCE_DIR}/unknown_key.txt)
facet_view_test(UnknownDeviceIsExitOne 1 "no device name contains"
                ${xvfb} ${view} --device "no such gpu" --frames 1)
facet_view_test(RunsForSomeFrames 0 "5 frames presented, 0 skipped"
                ${xvfb} ${view} --validation --size 64x48 --frames 5)
facet_view_test(ShowsAGltfModel 0 "5 frames presented, 0 skipped"
                ${xvfb} ${view} --validation --size 64x48 --frames 5
                ${PROJECT_SOURCE_DIR}/tests/data/gltf/tinygltf-cases/box01.glb)
