# Counts the instructions of detail::fastLocalOptim and detail::fastGroupOptim
# with callgrind for two obstacle positions and prints them; fails when the
# count depends on the input by more than 1 % (it should not at all: fixed
# iterations, every trial evaluated). -D EXE=... -D VALGRIND=... -D OUT=dir
foreach(variant 0 5)
  foreach(fn fastLocalOptim fastGroupOptim)
    set(file ${OUT}/callgrind.${fn}.${variant}.out)
    execute_process(
      COMMAND ${VALGRIND} --tool=callgrind --callgrind-out-file=${file} --collect-atstart=no
              "--toggle-collect=*${fn}*" ${EXE} ${variant}
      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "valgrind failed (${rc}): ${err}")
    endif()
    file(STRINGS ${file} summary REGEX "^(summary|totals):")
    list(GET summary 0 line)
    string(REGEX MATCH "[0-9]+" count "${line}")
    set(count_${fn}_${variant} ${count})
    message(STATUS "fast solver ${fn}, obstacle variant ${variant}: ${count} instructions")
  endforeach()
endforeach()
foreach(fn fastLocalOptim fastGroupOptim)
  math(EXPR diff "${count_${fn}_0} - ${count_${fn}_5}")
  if(diff LESS 0)
    math(EXPR diff "-${diff}")
  endif()
  math(EXPR limit "${count_${fn}_0} / 100")
  if(diff GREATER limit)
    message(FATAL_ERROR "${fn}: instruction count depends on the input (${diff} > 1 %)")
  endif()
  message(STATUS "worst case of ${fn}: ${count_${fn}_0} instructions (variation ${diff})")
endforeach()
