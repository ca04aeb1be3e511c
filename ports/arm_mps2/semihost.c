/* semihost.c - ARM semihosting (bkpt 0xAB) for output and exit status. */
#include "semihost.h"

#define SYS_WRITE0                   0x04u
#define SYS_EXIT_EXTENDED            0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

static uint32_t semihost_call(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void semihost_write0(const char *text)
{
    (void)semihost_call(SYS_WRITE0, text);
}

void semihost_write_u32(uint32_t value)
{
    char digits[11];
    char *p = &digits[10];
    *p = '\0';
    do {
        *--p = (char)('0' + (char)(value % 10u));
        value /= 10u;
    } while (value != 0u);
    semihost_write0(p);
}

void semihost_exit(int32_t code)
{
    /* SYS_EXIT_EXTENDED carries the exit code (plain SYS_EXIT on AArch32
     * only says success or failure). */
    const uint32_t block[2] = {ADP_STOPPED_APPLICATION_EXIT, (uint32_t)code};
    (void)semihost_call(SYS_EXIT_EXTENDED, block);
    for (;;) {
    }
}
