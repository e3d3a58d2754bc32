# quartet-bench from the command line: a tiny run against a reference rendered in the test, and
# the refusals (missing or mis-sized reference, bad schedule) with exit 2 and one line.
set(bench $<TARGET_FILE:quartet-bench>)
set(bench_out ${CMAKE_BINARY_DIR}/test-output/cli/bench)

add_test(NAME cli.bench_reference COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${render};${scenes}/cornell-box.gltf;--spp;16;--width;16;--height;16;--out;${bench_out}/refs/cornell-box;--overwrite;--quiet"
         -DEXPECT_CODE=0 "-DFILES=${bench_out}/refs/cornell-box.exr" -P ${expect})
set_tests_properties(cli.bench_reference PROPERTIES FIXTURES_SETUP bench_reference LABELS cli)

# 2 checkpoints of one method and one seed: the header and two rows, and results.json recording the
# settings of the command line (M among them).
add_test(NAME cli.bench_run COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${bench};--scenes;${scenes}/cornell-box.gltf;--methods;sppm;--time;1;--checkpoints;2;--seeds;1;--width;16;--height;16;--photons;2000;--references;${bench_out}/refs;--out;${bench_out}/run;--overwrite;--quiet;--no-performance"
         -DEXPECT_CODE=0 "-DFILES=${bench_out}/run/results.csv;${bench_out}/run/results.json;${bench_out}/run/report.md"
         -DCSV=${bench_out}/run/results.csv -DCSV_LINES=3
         "-DFILE_TO_MATCH=${bench_out}/run/results.json" "-DFILE_MATCHES=photonsPerIteration.: 2000"
         -P ${expect})
set_tests_properties(cli.bench_run PROPERTIES FIXTURES_REQUIRED bench_reference LABELS cli)

# The Performance section on a tiny budget: memory runs of sppm and pt (added by the bench) at two
# sizes, gather runs at two sizes, three ray-probe kernels, two methods at 1 and 2 threads, the
# effect rows, and for sppm's two sides the light-pass rows (2 each) and a cost row per component
# (19 each), and one scale row (the furnace as a --scale-scenes scene): 80 rows and the header.
# Checks the wiring (quartet-render spawned, its JSON read back), never the figures.
add_test(NAME cli.bench_performance COMMAND ${CMAKE_COMMAND}
         "-DCOMMAND=${bench};--scenes;${scenes}/cornell-box.gltf;--methods;sppm;--time;0.2;--checkpoints;1;--width;16;--height;16;--photons;2000;--seed-candidates;2000;--performance-time;1;--memory-sizes;16,32;--no-memory-4k;--gather-scenes;${scenes}/cornell-box.gltf;--gather-sizes;16,32;--effect-scenes;${PROJECT_SOURCE_DIR}/assets/blender;--scale-scenes;${scenes}/furnace.gltf;--references;${bench_out}/refs;--out;${bench_out}/performance;--overwrite;--quiet"
         -DEXPECT_CODE=0 "-DFILES=${bench_out}/performance/performance.csv;${bench_out}/performance/report.md"
         -DCSV=${bench_out}/performance/performance.csv -DCSV_LINES=81
         "-DFILE_TO_MATCH=${bench_out}/performance/report.md" "-DFILE_MATCHES=\\| alpha-mask \\| blender-materials \\| pt \\|"
         -P ${expect})
set_tests_properties(cli.bench_performance PROPERTIES FIXTURES_REQUIRED bench_reference LABELS cli)

quartet_cli_test(bench_missing_reference 2 "door-ajar.exr: no reference"
                 ${bench} --scenes ${scenes}/door-ajar.gltf --methods sppm --time 1 --width 16 --height 16
                 --references ${bench_out}/refs --out ${bench_out}/missing)
quartet_cli_test(bench_reference_size 2 "reference is 16x16 but the benchmark renders 8x8"
                 ${bench} --scenes ${scenes}/cornell-box.gltf --methods sppm --time 1 --width 8 --height 8
                 --references ${bench_out}/refs --out ${bench_out}/size)
set_tests_properties(cli.bench_reference_size PROPERTIES FIXTURES_REQUIRED bench_reference)
quartet_cli_test(bench_bad_checkpoints 2 "first checkpoint"
                 ${bench} --scenes ${scenes}/cornell-box.gltf --time 1 --checkpoints 3 --first-checkpoint 5
                 --references ${bench_out}/refs --out ${bench_out}/bad)
quartet_cli_test(bench_bad_memory_size 2 "memory-run sizes .--memory-sizes. must be in .1, 16384., not 0"
                 ${bench} --scenes ${scenes}/cornell-box.gltf --memory-sizes 256,0 --out ${bench_out}/bad)
quartet_cli_test(bench_unknown_method 2 "--methods: unknown value 'mlt' .pt, sppm"
                 ${bench} --scenes ${scenes}/cornell-box.gltf --methods sppm,mlt --time 1 --out ${bench_out}/bad)
# A bad environment is refused before any run (the memory runs included), in one line.
quartet_cli_test(bench_environment_missing 2 "nope.exr: environment map not found"
                 ${bench} --scenes ${scenes}/cornell-box.gltf --methods sppm --time 1 --environment ${bench_out}/nope.exr --out ${bench_out}/env)
