/* startup.c - reset handler and vector table of the port's images (Cortex-M3
 * and Cortex-M4F): copy .data, clear .bss, enable the FPU where there is one,
 * run main, exit through semihosting with main's status. */
#include <stdint.h>

#include "semihost.h"

extern uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end, _stack_top;

int main(void);
void nsnt_reset_handler(void);
void nsnt_fault_handler(void);
int *__errno(void);

#define CPACR (*(volatile uint32_t *)0xE000ED88u)

void nsnt_reset_handler(void)
{
    uint32_t *src = &_data_load;
    uint32_t *dst = &_data_start;
    while (dst < &_data_end) {
        *dst++ = *src++;
    }
    for (dst = &_bss_start; dst < &_bss_end; ++dst) {
        *dst = 0u;
    }
#if defined(__ARM_FP)
    /* Built for the FPU (-mfloat-abi=hard): it must be on before main. */
    CPACR |= (0xFu << 20); /* full access to CP10/CP11: the FPU */
    __asm__ volatile("dsb\n isb" ::: "memory");
#endif
    semihost_exit(main());
}

void nsnt_fault_handler(void)
{
    semihost_write0("nsnt: hard fault\n");
    semihost_exit(3);
}

/* libm sets errno on domain errors; with no C library, give it a place. */
int *__errno(void)
{
    static int errno_value;
    return &errno_value;
}

typedef void (*vector_t)(void);

__attribute__((section(".vectors"), used)) static const vector_t vectors[16] = {
    (vector_t)(uintptr_t)&_stack_top, /* initial stack pointer, not a handler */
    nsnt_reset_handler,
    nsnt_fault_handler, /* NMI */
    nsnt_fault_handler, /* HardFault */
    nsnt_fault_handler, /* MemManage */
    nsnt_fault_handler, /* BusFault */
    nsnt_fault_handler, /* UsageFault */
};
