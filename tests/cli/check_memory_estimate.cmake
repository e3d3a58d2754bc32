# Runs COMMAND (a quartet-render ;-list writing JSON) and checks that the sidecar's
# memory.estimatedPeakBytes (integrator/render_memory.h) is at least memory.peakRssBytes: an
# estimate below the real peak would let an impossible image size through.
# Usage: cmake -DCOMMAND=... -DJSON=PREFIX.json -P check_memory_estimate.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "exit code ${code}\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ "${JSON}" json)
string(JSON peak GET "${json}" memory peakRssBytes)
string(JSON estimate GET "${json}" memory estimatedPeakBytes)
math(EXPR peakMb "${peak} / 1048576")
math(EXPR estimateMb "${estimate} / 1048576")
message(STATUS "peak resident ${peakMb} MiB, estimate ${estimateMb} MiB")
if(peakMb GREATER estimateMb)
  message(FATAL_ERROR "peak resident set ${peakMb} MiB is above the estimate ${estimateMb} MiB: "
                      "raise the constants in renderer/integrator/render_memory.cpp")
endif()
