/* Linker script for QEMU's MPS2 boards mps2-an500 (Cortex-M7) and mps2-an386
 * (Cortex-M4): ZBT SSRAM1 at 0x0 serves as flash (code, constants, .data
 * load image), SSRAM2/3 at 0x20000000 as RAM. Real boards (i.MX RT, STM32)
 * differ only in these two MEMORY lines. */

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The stack region, painted at reset and measured after the run. */
__stack_size = DEFINED(__stack_size) ? __stack_size : 32K;

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . += __stack_size;
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.fini_array*) *(.init) *(.fini) }
}

/* No heap: the link fails when anything pulls in an allocator (newlib's
 * printf family and __assert_func do; so would operator new). */
ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(calloc) && !DEFINED(_calloc_r) &&
       !DEFINED(realloc) && !DEFINED(_realloc_r) && !DEFINED(free) && !DEFINED(_free_r) &&
       !DEFINED(_sbrk) && !DEFINED(_sbrk_r) && !DEFINED(_Znwj) && !DEFINED(_Znaj) &&
       !DEFINED(_ZnwjRKSt9nothrow_t) && !DEFINED(_ZnajRKSt9nothrow_t),
       "coop: heap allocation pulled into a bare-metal image (malloc/_sbrk/operator new)")
