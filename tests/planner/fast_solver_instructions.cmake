# Counts the instructions of detail::fastLocalOptim and detail::fastGroupOptim
# with callgrind for two obstacle positions and prints them; fails when the
# count depends on the input by more than 1 % (it should not at all: fixed
# iterations, every trial evaluated). Variant d: GroupOptim on its damped path,
# which must cost the same as the undamped path. With -D MODEL=iiwa14 the iiwa 14
# runs instead, and only the input-independence of the count is checked (the
# damped start is the Panda's).
# -D EXE=... -D VALGRIND=... -D OUT=dir [-D MODEL=iiwa14]

# Sets `var` to callgrind's count of the functions matching `fn` in `EXE variant`.
function(count_instructions fn variant var)
  set(file ${OUT}/callgrind.${fn}.${variant}${MODEL}.out)
  execute_process(
    COMMAND ${VALGRIND} --tool=callgrind --callgrind-out-file=${file} --collect-atstart=no
            "--toggle-collect=*${fn}*" ${EXE} ${variant} ${MODEL}
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "valgrind failed (${rc}): ${err}")
  endif()
  file(STRINGS ${file} summary REGEX "^(summary|totals):")
  list(GET summary 0 line)
  string(REGEX MATCH "[0-9]+" count "${line}")
  set(${var} ${count} PARENT_SCOPE)
endfunction()

set(variants 0 5 d)
if(MODEL)
  set(variants 0 5)
endif()
foreach(variant IN LISTS variants)
  foreach(fn fastLocalOptim fastGroupOptim)
    count_instructions(${fn} ${variant} count_${fn}_${variant})
    message(STATUS "fast solver ${fn}, obstacle variant ${variant}: ${count_${fn}_${variant}} "
                   "instructions")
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
if(MODEL)
  return()
endif()
# Both paths run the same work (steps 1-3 and the polish): the damped count
# must match the undamped one to 1 %.
math(EXPR diff "${count_fastGroupOptim_0} - ${count_fastGroupOptim_d}")
if(diff LESS 0)
  math(EXPR diff "-${diff}")
endif()
math(EXPR limit "${count_fastGroupOptim_0} / 100")
message(STATUS "fastGroupOptim: undamped path ${count_fastGroupOptim_0}, damped path "
               "${count_fastGroupOptim_d} instructions (difference ${diff})")
if(diff GREATER limit)
  message(FATAL_ERROR "fastGroupOptim: the damped path (${count_fastGroupOptim_d}) and the "
                      "undamped path (${count_fastGroupOptim_0}) differ by more than 1 %")
endif()
