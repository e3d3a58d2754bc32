# quartet-reference: two halves, their mean and the provenance; usage errors exit 2 in one line.
set(reference $<TARGET_FILE:quartet-reference>)
set(expect ${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake)
set(out ${CMAKE_BINARY_DIR}/test-output/references)
set(scenes ${PROJECT_SOURCE_DIR}/assets/scenes)
add_test(NAME cli.reference_pt COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/furnace.gltf;--spp;2;--width;8;--height;8;--out;${out};--overwrite"
         -DEXPECT_CODE=0 "-DFILES=${out}/furnace.exr;${out}/furnace.png;${out}/furnace.json" -P ${expect})
add_test(NAME cli.reference_sppm COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/caustic-glass.gltf;--method;sppm;--iterations;2;--photons;2000;--width;8;--height;8;--out;${out};--overwrite"
         -DEXPECT_CODE=0 "-DFILES=${out}/caustic-glass.exr;${out}/caustic-glass.json" -P ${expect})
add_test(NAME cli.reference_rapt COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/door-ajar.gltf;--method;rapt;--iterations;2;--photons;2000;--width;8;--height;8;--out;${out};--overwrite"
         -DEXPECT_CODE=0 "-DFILES=${out}/door-ajar.exr;${out}/door-ajar.json" -P ${expect})
add_test(NAME cli.reference_refuses_overwrite COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/furnace.gltf;--spp;1;--width;8;--height;8;--out;${out}"
         -DEXPECT_CODE=2 "-DEXPECT_STDERR=already exists" -DONE_LINE=1 -P ${expect})
set_tests_properties(cli.reference_refuses_overwrite PROPERTIES DEPENDS cli.reference_pt)
add_test(NAME cli.reference_budget_mismatch COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/furnace.gltf;--method;sppm;--spp;4;--out;${out}/x"
         -DEXPECT_CODE=2 "-DEXPECT_STDERR=pt takes --spp N, sppm and rapt take --iterations N" -DONE_LINE=1 -P ${expect})
# The budget's range comes from quartet-reference's option table (reference_main.cpp).
add_test(NAME cli.reference_negative_budget COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${reference};${scenes}/furnace.gltf;--spp;-1;--out;${out}/x"
         -DEXPECT_CODE=2 "-DEXPECT_STDERR=samples per pixel per half \\(--spp\\) must be >= 0, not -1" -DONE_LINE=1 -P ${expect})
set_tests_properties(cli.reference_pt cli.reference_sppm cli.reference_rapt
                     cli.reference_refuses_overwrite cli.reference_negative_budget
                     cli.reference_budget_mismatch PROPERTIES LABELS cli)
# quartet-compare at a coarser scale: both images box-filtered (a reference's bias check), and
# the size refusal when only the image is.
set(compare $<TARGET_FILE:quartet-compare>)
set(refs ${PROJECT_SOURCE_DIR}/assets/references)
add_test(NAME cli.compare_box_both COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${compare};${refs}/door-ajar.exr;${refs}/door-ajar.exr;--box;4;--box-reference"
         -DEXPECT_CODE=0 -P ${expect})
add_test(NAME cli.compare_box_image_only COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${compare};${refs}/door-ajar.exr;${refs}/door-ajar.exr;--box;4"
         -DEXPECT_CODE=2 "-DEXPECT_STDERR=is 32x32 but .* is 128x128" -DONE_LINE=1 -P ${expect})
set_tests_properties(cli.compare_box_both cli.compare_box_image_only PROPERTIES LABELS cli)
