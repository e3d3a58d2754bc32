# Faults of quartet-render: Ctrl+C writes the image reached so far and exits 130; an
# image too large for this machine's memory is refused in one line before anything is allocated,
# and the estimate behind that refusal stays above what a render really uses.
set(interrupt ${CMAKE_CURRENT_LIST_DIR}/interrupt_render.sh)
add_test(NAME cli.interrupt_pt
         COMMAND bash ${interrupt} ${render} ${scenes}/cornell-box.gltf ${out}/interrupt-pt
                 --method pt --width 48 --height 48)
add_test(NAME cli.interrupt_fourchain
         COMMAND bash ${interrupt} ${render} ${scenes}/cornell-box.gltf ${out}/interrupt-fc
                 --method fourchain --photons 5000 --seed-candidates 2000 --width 32 --height 32)
set_tests_properties(cli.interrupt_pt cli.interrupt_fourchain PROPERTIES LABELS cli TIMEOUT 90)

# 16384² for a photon method needs ~300 GB: refused on any machine.
quartet_cli_test(out_of_memory_photons 2 "image 16384x16384 \\(fourchain, 8 threads\\) needs about [0-9]+ GB of memory, more than the"
                 ${render} ${scenes}/cornell-box.gltf --method fourchain --iterations 1 --threads 8
                 --width 16384 --height 16384 --out ${out}/oom)
# The path tracer's 16384² (~26 GB) may fit a large machine: under a 1 GB address-space limit
# (ulimit -v, which the check reads) 8192² (~6.5 GB) cannot.
quartet_cli_test(out_of_memory_pt 2 "image 8192x8192 \\(pt\\) needs about [0-9.]+ GB of memory, more than the 1.0 GB"
                 sh -c "ulimit -v 1000000 && exec ${render} ${scenes}/cornell-box.gltf --spp 1 --width 8192 --height 8192 --out ${out}/oom")
# The viewer refuses the same way at start, before it opens a window (validateSessionSettings).
if(TARGET quartet)
  quartet_cli_test(viewer_out_of_memory 2 "^quartet: image 16384x16384 \\(sppm, 8 threads\\) needs about [0-9]+ GB of memory"
                   $<TARGET_FILE:quartet> ${scenes}/cornell-box.gltf --method sppm --threads 8
                   --width 16384 --height 16384)
endif()

# The estimate is an upper bound of the peak resident set quartet-render reports in its sidecar.
function(quartet_memory_estimate_test name)
  add_test(NAME cli.memory_estimate_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN};--out;${out}/memory-${name};--overwrite;--quiet"
                   -DJSON=${out}/memory-${name}.json -P ${CMAKE_CURRENT_LIST_DIR}/check_memory_estimate.cmake)
  set_tests_properties(cli.memory_estimate_${name} PROPERTIES LABELS cli)
endfunction()
quartet_memory_estimate_test(fourchain ${render} ${scenes}/cornell-box.gltf --method fourchain --iterations 1
                             --photons 20000 --seed-candidates 2000 --threads 2 --width 512 --height 512)
quartet_memory_estimate_test(pt ${render} ${scenes}/cornell-box.gltf --spp 1 --max-depth 1 --threads 2
                             --width 1024 --height 1024)
