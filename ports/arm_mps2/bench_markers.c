/* bench_markers.c - the period markers of bench_markers.h. They live in a
 * file of their own so that the compiler, which sees an empty body, cannot
 * drop or inline the calls in bench_main.c (no link-time optimisation in this
 * build); the empty asm keeps each a real function with its own entry. */
#include "bench_markers.h"

void nsnt_bench_period_begin(void)
{
    __asm__ volatile("" ::: "memory");
}

void nsnt_bench_period_end(void)
{
    __asm__ volatile("" ::: "memory");
}
