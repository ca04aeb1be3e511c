/* QEMU mps2-an385 (Cortex-M3) and mps2-an386 (Cortex-M4): the same memory map
 * (ARM AN385/AN386; QEMU hw/arm/mps2.c): 4 MiB ZBT SSRAM1 at 0 for code,
 * 4 MiB ZBT SSRAM2/3 at 0x20000000 for data. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(nsnt_reset_handler)
_stack_top = ORIGIN(DATA) + LENGTH(DATA);

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
    _data_load = .;
  } > CODE
  .data : AT(_data_load) {
    _data_start = .;
    *(.data*)
    . = ALIGN(4);
    _data_end = .;
  } > DATA
  .bss (NOLOAD) : {
    _bss_start = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _bss_end = .;
  } > DATA
  /DISCARD/ : { *(.ARM.exidx*) }
}
