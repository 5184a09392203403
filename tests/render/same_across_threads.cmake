# CTest script: renders the demo frames with llvmpipe on 1 and on 4 threads (two processes,
# since llvmpipe reads LP_NUM_THREADS once at start-up) and requires byte-identical PNGs.
#   cmake -DDEMO=<skewlab_render_demo> -DWORK=<dir> -P same_across_threads.cmake
file(REMOVE_RECURSE "${WORK}")
foreach(threads 1 4)
  file(MAKE_DIRECTORY "${WORK}/lp${threads}")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=${threads} "${DEMO}" --quiet --out "${WORK}/lp${threads}"
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "skewlab_render_demo failed with LP_NUM_THREADS=${threads} (exit ${rc})")
  endif()
endforeach()
foreach(name abc-chain abc-trs abc-compare)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/lp1/${name}.png" "${WORK}/lp4/${name}.png"
                  RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${name}.png differs between LP_NUM_THREADS=1 and 4: ${WORK}/lp1/${name}.png vs ${WORK}/lp4/${name}.png")
  endif()
endforeach()
message(STATUS "frames are byte-identical with LP_NUM_THREADS=1 and 4")
