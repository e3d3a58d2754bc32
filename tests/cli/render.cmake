# quartet-render from the command line: outputs, usage errors and bad input (exit 2, one line).
set(render $<TARGET_FILE:quartet-render>)
set(expect ${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake)
set(out ${CMAKE_BINARY_DIR}/test-output/cli)
set(scenes ${PROJECT_SOURCE_DIR}/assets/scenes)
set(bad ${PROJECT_SOURCE_DIR}/tests/data/bad)

function(quartet_cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXPECT_CODE=${code}
           "-DEXPECT_STDERR=${regex}" -DONE_LINE=1 -P ${expect})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# A render writes all three outputs (the JSON says its light units); a second one to the same prefix is refused before rendering.
add_test(NAME cli.render_pt COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${render};${scenes}/cornell-box.gltf;--spp;2;--width;16;--height;16;--out;${out}/pt;--overwrite;--quiet"
         -DEXPECT_CODE=0 "-DFILES=${out}/pt.exr;${out}/pt.png;${out}/pt.json"
         -DFILE_TO_MATCH=${out}/pt.json "-DFILE_MATCHES=\"lightUnits\": \"KHR_lights_punctual intensity: candela"
         -P ${expect})
add_test(NAME cli.render_fourchain COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${render};${scenes}/cornell-box.gltf;--method;fourchain;--iterations;2;--photons;2000;--seed-candidates;1000;--width;16;--height;16;--out;${out}/fc;--overwrite;--quiet"
         -DEXPECT_CODE=0 "-DFILES=${out}/fc.exr;${out}/fc.png;${out}/fc.json"
         -DFILE_TO_MATCH=${out}/fc.json "-DFILE_MATCHES=\"maxDepth\": 100,"
         -P ${expect})
# Without --quiet the load's phases are printed with their times, the BVH's last.
add_test(NAME cli.render_load_phases COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${render};${scenes}/cornell-box.gltf;--spp;1;--width;8;--height;8;--out;${out}/phases;--overwrite"
         -DEXPECT_CODE=0
         "-DEXPECT_STDERR=load: read [0-9.]+ s, parse [0-9.]+ s, materials and textures [0-9.]+ s, geometry [0-9.]+ s, lights [0-9.]+ s, BVH [0-9.]+ s"
         -DFILE_TO_MATCH=${out}/phases.json "-DFILE_MATCHES=\"loadPhases\": {"
         -P ${expect})
set_tests_properties(cli.render_load_phases PROPERTIES LABELS cli)
quartet_cli_test(refuses_overwrite 2 "already exists"
                 ${render} ${scenes}/cornell-box.gltf --spp 1 --width 8 --height 8 --out ${out}/pt)
set_tests_properties(cli.refuses_overwrite PROPERTIES DEPENDS cli.render_pt)
set_tests_properties(cli.render_pt cli.render_fourchain cli.refuses_overwrite PROPERTIES LABELS cli)

quartet_cli_test(help 0 "" ${render} --help)
quartet_cli_test(missing_budget 2 "budget" ${render} ${scenes}/cornell-box.gltf --out ${out}/x)
quartet_cli_test(two_budgets 2 "budget" ${render} ${scenes}/cornell-box.gltf --spp 1 --time 1 --out ${out}/x)
quartet_cli_test(unknown_method 2 "--method: unknown value 'mlt' .pt, sppm" ${render} ${scenes}/cornell-box.gltf --method mlt --spp 1 --out ${out}/x)
quartet_cli_test(zero_photons 2 "light paths M .--photons. must be >= 1, not 0" ${render} ${scenes}/cornell-box.gltf --method sppm --iterations 1 --photons 0 --out ${out}/x)
quartet_cli_test(alpha_out_of_range 2 "alpha" ${render} ${scenes}/cornell-box.gltf --method sppm --iterations 1 --alpha 1.5 --out ${out}/x)
quartet_cli_test(negative_size 2 "width .--width. must be in .1, 16384., not -4" ${render} ${scenes}/cornell-box.gltf --spp 1 --width -4 --out ${out}/x)
quartet_cli_test(huge_image 2 "width .--width. must be in .1, 16384., not 100000" ${render} ${scenes}/cornell-box.gltf --spp 1 --width 100000 --out ${out}/x)
quartet_cli_test(unknown_option 2 "see --help" ${render} ${scenes}/cornell-box.gltf --spp 1 --bogus --out ${out}/x)
quartet_cli_test(missing_scene 2 "nope.gltf" ${render} ${out}/nope.gltf --spp 1 --out ${out}/x)
quartet_cli_test(unknown_camera 2 "no camera named 'side'" ${render} ${scenes}/cornell-box.gltf --spp 1 --camera side --out ${out}/x)
quartet_cli_test(no_lights 2 "no_lights.gltf.*no lights" ${render} ${bad}/no_lights.gltf --spp 1 --out ${out}/x)
quartet_cli_test(truncated_json 2 "not_json.gltf" ${render} ${bad}/not_json.gltf --spp 1 --out ${out}/x)
quartet_cli_test(nan_position 2 "nan_position.gltf" ${render} ${bad}/nan_position.gltf --spp 1 --out ${out}/x)

# The environment light: the lights-free scene renders lit by a constant sky (the JSON
# records it), and every bad environment is one line naming the file or the setting.
set(blender ${PROJECT_SOURCE_DIR}/assets/blender)
add_test(NAME cli.render_environment COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${render};${bad}/no_lights.gltf;--spp;2;--width;16;--height;16;--environment-color;0.5;0.5;0.5;--out;${out}/env;--overwrite;--quiet"
         -DEXPECT_CODE=0 "-DFILES=${out}/env.exr;${out}/env.png;${out}/env.json"
         -DFILE_TO_MATCH=${out}/env.json "-DFILE_MATCHES=\"environment-light\""
         -P ${expect})
set_tests_properties(cli.render_environment PROPERTIES LABELS cli)
quartet_cli_test(environment_missing 2 "nope.exr: environment map not found" ${render} ${scenes}/cornell-box.gltf --spp 1 --environment ${out}/nope.exr --out ${out}/x)
quartet_cli_test(environment_not_an_image 2 "cornell-box.gltf: environment map must be OpenEXR" ${render} ${scenes}/cornell-box.gltf --spp 1 --environment ${scenes}/cornell-box.gltf --out ${out}/x)
quartet_cli_test(environment_not_exr 2 "not_json.gltf: environment map must be OpenEXR" ${render} ${scenes}/cornell-box.gltf --spp 1 --environment ${bad}/not_json.gltf --out ${out}/x)
quartet_cli_test(environment_strength 2 "environment strength must be a positive number" ${render} ${scenes}/cornell-box.gltf --spp 1 --environment-color 1 1 1 --environment-strength -2 --out ${out}/x)
quartet_cli_test(environment_black 2 "environment colour is black" ${render} ${bad}/no_lights.gltf --spp 1 --environment-color 0 0 0 --out ${out}/x)
quartet_cli_test(environment_color_count 2 "see --help" ${render} ${scenes}/cornell-box.gltf --spp 1 --environment-color 1 1 --out ${out}/x)
