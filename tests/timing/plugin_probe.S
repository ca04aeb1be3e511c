/* plugin_probe.S - a known instruction stream for checking the
 * instruction-count plugin exactly (run_plugin_probe.sh). PROBE_PERIODS
 * times: call probe_begin, six nops, call probe_end. A period from
 * probe_begin to probe_end is then 9 instructions: probe_begin's push and
 * pop (into pc), the six nops and the bl to probe_end. Between probe_mid_a and probe_mid_b lie 3
 * nops inside one straight run of code, so a period bounded by those two
 * labels starts and ends in the middle of a translation block. The probe
 * prints "periods N" and exits with status 0 through semihosting. */
    .syntax unified
    .cpu cortex-m3
    .thumb

    .equ PROBE_PERIODS, 5

    .section .vectors, "a"
    .word 0x20001000            /* initial stack pointer */
    .word nsnt_reset_handler + 1 /* reset, Thumb */

    .text
    .global nsnt_reset_handler, probe_begin, probe_end, probe_mid_a, probe_mid_b
    .thumb_func
    .type nsnt_reset_handler, %function
nsnt_reset_handler:
    movs r4, #PROBE_PERIODS
1:  bl probe_begin
    nop
probe_mid_a:
    nop
    nop
    nop
probe_mid_b:
    nop
    nop
    bl probe_end
    subs r4, r4, #1
    bne 1b
    movs r0, #0x04              /* SYS_WRITE0 */
    ldr r1, =message
    bkpt 0xAB
    movs r0, #0x20              /* SYS_EXIT_EXTENDED */
    ldr r1, =exit_block
    bkpt 0xAB
2:  b 2b
    .size nsnt_reset_handler, . - nsnt_reset_handler

    .thumb_func
    .type probe_begin, %function
probe_begin:
    push {r4, lr}
    pop {r4, pc}                /* a return through a load of pc */
    .size probe_begin, . - probe_begin

    .thumb_func
    .type probe_end, %function
probe_end:
    bx lr
    .size probe_end, . - probe_end

    .align 2
exit_block:
    .word 0x20026, 0            /* ADP_Stopped_ApplicationExit, status 0 */
message:
    .asciz "periods 5\n"
