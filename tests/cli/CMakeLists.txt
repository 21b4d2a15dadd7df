# The command-line tool as a user meets it: exit codes, and messages that name the file, the field
# and the value.
set(expect "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh")
set(facet_cli $<TARGET_FILE:facet>)

function(facet_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND "${expect}" ${code} "${pattern}" -- ${facet_cli} ${ARGN})
endfunction()

facet_cli_test(Help 0 "usage: facet" --help)
facet_cli_test(RendersTheDefaultScene 0 "cli-default\\.png" --validation -s 96x48
               -o ${CMAKE_CURRENT_BINARY_DIR}/cli-default.png)
facet_cli_test(RendersASceneFile 0 "lecture_sphere\\.png" --validation -s 64x64 -m gouraud
               -o ${CMAKE_CURRENT_BINARY_DIR}/lecture_sphere.png
               ${PROJECT_SOURCE_DIR}/scenes/lecture_sphere.json)
facet_cli_test(MissingSceneFileNamesIt 2 "no-such-scene\\.json" no-such-scene.json)
facet_cli_test(BadFieldNamesFileFieldAndValue 2
               "bad_attenuation\\.json: lights\\[0\\]\\.attenuation = "
               ${CMAKE_CURRENT_SOURCE_DIR}/bad_attenuation.json)
facet_cli_test(UnknownMethod 2 "--method = wireframe" --method wireframe)
facet_cli_test(BadSize 2 "--size = 12" --size 12)
facet_cli_test(ZeroSize 2 "width = 0" --size 0x10)
facet_cli_test(UnknownOption 2 "--frobnicate" --frobnicate)
facet_cli_test(UnwritableOutput 2 "/nonexistent-dir/x\\.png" -s 16x16 -o /nonexistent-dir/x.png)
facet_cli_test(UnknownDevice 1 "no device name contains" --device "no such gpu")
facet_cli_test(BackgroundNeedsThreeOrFourComponents 2 "--background = 1,0: expected R,G,B or R,G,B,A" --background 1,0)
facet_cli_test(BackgroundComponentsAreInZeroToOne 2 "each component must be in \\[0, 1\\]" --background 1,0,2)
facet_cli_test(MultisampledRender 0 "cli-msaa\\.png" --validation -s 64x64 --samples 4
               -o ${CMAKE_CURRENT_BINARY_DIR}/cli-msaa.png ${PROJECT_SOURCE_DIR}/scenes/lecture_sphere.json)
# Four lights of every kind need the largest packed Phong interface: it must fit the device's
# vertex output limit (the validation layer would report VUID-RuntimeSpirv-Location-06272).
facet_cli_test(PhongWithTheLargestPackedInterface 0 "light_attachments\\.png" --validation
               -s 64x64 -m phong -o ${CMAKE_CURRENT_BINARY_DIR}/light_attachments.png
               ${PROJECT_SOURCE_DIR}/scenes/light_attachments.json)
facet_cli_test(BadSamples 2 "--samples = 2: expected 1 or 4" --samples 2)

# glTF models (docs/GLTF.md).
set(gltf_cases ${PROJECT_SOURCE_DIR}/tests/data/gltf/tinygltf-cases)
facet_cli_test(RendersAGltfModel 0 "box01\\.png" --validation -s 64x64
               -o ${CMAKE_CURRENT_BINARY_DIR}/box01.png ${gltf_cases}/box01.glb)
facet_cli_test(BadGltfNamesFileFieldAndValue 2
               "invalid-buffer-index\\.gltf: bufferViews\\[1\\]\\.buffer = 1: no such entry"
               ${gltf_cases}/invalid-buffer-index.gltf)
facet_cli_test(UnknownLightFalloff 2 "--light-falloff = physical" --light-falloff physical)
facet_cli_test(UnknownGltfCamera 2 "cameras = \"tele\": no camera has this name"
               --camera tele -o ${CMAKE_CURRENT_BINARY_DIR}/never.png ${gltf_cases}/box01.glb)

# --method auto (docs/STUDY.md).
facet_cli_test(AutoMethodPrintsItsChoicePerObject 0 "auto: sphere: (flat|gouraud|phong), segments [0-9]+"
               --validation -s 64x64 --method auto --tolerance 6
               -o ${CMAKE_CURRENT_BINARY_DIR}/lecture_sphere_auto.png
               ${PROJECT_SOURCE_DIR}/scenes/lecture_sphere.json)
facet_cli_test(ToleranceNeedsAutoMethod 2 "--tolerance = .*needs --method auto" --tolerance 4)
facet_cli_test(BadTolerance 2 "--tolerance = -1" --method auto --tolerance -1)

# The study tool end to end on a cut-down sweep (the full one is scripts/study.sh).
if(TARGET facet_study)
  add_test(NAME study.QuickSweepRuns
           COMMAND facet_study --quick --frames 2 --out ${CMAKE_CURRENT_BINARY_DIR}/study-quick
                   --models ${PROJECT_SOURCE_DIR}/tests/data/gltf/sample-models)
endif()

# The image module (docs/ARCHITECTURE.md, "Image module"; all formats but 8-bit PNG): a missing
# one is a clear error, and the programs load OpenImageIO only through it, never at start-up.
facet_cli_test(MissingImageModuleIsAClearError 1
               "cannot load Facet's image module .*tried: /nonexistent/libfacet_image_io\\.so \\(no such file\\)"
               -s 16x16 -o ${CMAKE_CURRENT_BINARY_DIR}/never-written.jpg)
set_tests_properties(cli.MissingImageModuleIsAClearError PROPERTIES
                     ENVIRONMENT FACET_IMAGE_MODULE=/nonexistent/libfacet_image_io.so)
set(facet_programs $<TARGET_FILE:facet>)
foreach(program facet_batch facet_view)
  if(TARGET ${program})
    list(APPEND facet_programs $<TARGET_FILE:${program}>)
  endif()
endforeach()
add_test(NAME cli.ProgramsDoNotLinkOpenImageIO COMMAND ldd ${facet_programs})
set_tests_properties(cli.ProgramsDoNotLinkOpenImageIO PROPERTIES
                     FAIL_REGULAR_EXPRESSION "OpenImageIO|not found"
                     PASS_REGULAR_EXPRESSION "libvulkan")
facet_cli_test(OutlineToleranceNeedsAuto 2 "--outline-tolerance = .*needs --method auto"
               --outline-tolerance 0.5)
facet_cli_test(OutlineToleranceIsPositive 2 "--outline-tolerance = -1: expected a positive number"
               -m auto --outline-tolerance -1)
facet_cli_test(AutoPrintsBothPredictedFigures 0 "outline [0-9.]+ px \\(p99 [0-9.]+\\) <= 0\\.5"
               -m auto --tolerance 16 -s 128x128 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-auto.png
               ${PROJECT_SOURCE_DIR}/scenes/lecture_sphere.json)
