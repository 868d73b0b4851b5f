# ctest script: the memory proof of a bare-metal image.
#   cmake -DIMAGE=img.elf -DEMULATOR="qemu-system-arm;-M;..." -DSIZE_TOOL=arm-none-eabi-size
#         -DRAM_BUDGET=16384 -DFLASH_BUDGET=65536 -DLABEL=cortex-m7 -P check_memory.cmake
# Flash = text + data (arm-none-eabi-size: code, constants, .data load image).
# Static RAM = data + bss - the reserved stack region (bss holds the region).
# Stack = the high-water mark the image measured by stack painting under QEMU
# and printed as "stack_used_bytes N" (with "stack_reserved_bytes N").
# Fails when static RAM + stack > RAM_BUDGET or flash > FLASH_BUDGET.

foreach(var IMAGE EMULATOR SIZE_TOOL RAM_BUDGET FLASH_BUDGET LABEL)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_memory.cmake: ${var} not set")
  endif()
endforeach()

execute_process(COMMAND ${SIZE_TOOL} -A -d ${IMAGE} OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SIZE_TOOL} failed on ${IMAGE}")
endif()
execute_process(COMMAND ${SIZE_TOOL} -B -d ${IMAGE} OUTPUT_VARIABLE berkeley)
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${berkeley}")
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})

execute_process(COMMAND ${EMULATOR} ${IMAGE} RESULT_VARIABLE run_rc OUTPUT_VARIABLE run_out
                ERROR_VARIABLE run_err TIMEOUT 300)
set(run_text "${run_out}${run_err}")
if(NOT run_rc EQUAL 0)
  message(FATAL_ERROR "image failed (exit ${run_rc}):\n${run_text}")
endif()
string(REGEX MATCH "stack_used_bytes ([0-9]+)" _ "${run_text}")
set(stack ${CMAKE_MATCH_1})
string(REGEX MATCH "stack_reserved_bytes ([0-9]+)" _ "${run_text}")
set(reserved ${CMAKE_MATCH_1})
if("${stack}" STREQUAL "" OR "${reserved}" STREQUAL "")
  message(FATAL_ERROR "image printed no stack figures:\n${run_text}")
endif()
# Planner objects' sizes, as printed by the image ("object NAME BYTES").
string(REGEX MATCHALL "object [A-Za-z_]+ [0-9]+" objects "${run_text}")

math(EXPR flash "${text} + ${data}")
math(EXPR static_ram "${data} + ${bss} - ${reserved}")
math(EXPR ram "${static_ram} + ${stack}")
message("${LABEL} ${IMAGE}")
foreach(o ${objects})
  message("  ${o} bytes")
endforeach()
message("  flash ${flash} bytes (text ${text} + data ${data}), budget ${FLASH_BUDGET}")
message("  static RAM ${static_ram} bytes (data ${data} + bss ${bss} - stack region ${reserved})")
message("  stack high-water ${stack} bytes (painted, measured under QEMU)")
message("  RAM total ${ram} bytes, budget ${RAM_BUDGET}")
set(failed "")
if(flash GREATER FLASH_BUDGET)
  string(APPEND failed " flash ${flash} > ${FLASH_BUDGET};")
endif()
if(ram GREATER RAM_BUDGET)
  string(APPEND failed " RAM ${ram} > ${RAM_BUDGET};")
endif()
if(stack GREATER_EQUAL reserved)
  string(APPEND failed " stack filled its whole region (overflow?);")
endif()
if(failed)
  message(FATAL_ERROR "memory budget exceeded:${failed}")
endif()
message("MEMORY BUDGET OK")
