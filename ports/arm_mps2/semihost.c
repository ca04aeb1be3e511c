/* semihost.c - ARM semihosting (bkpt 0xAB): console input and output, exit status. */
#include "semihost.h"

#define SYS_OPEN                     0x01u
#define SYS_WRITE                    0x05u
#define SYS_READ                     0x06u
#define SYS_WRITE0                   0x04u
#define OPEN_MODE_READ               0u /* fopen "r" */
#define OPEN_MODE_WRITE              4u /* fopen "w" */
#define SYS_EXIT_EXTENDED            0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

static uint32_t semihost_call(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

int32_t semihost_open_console(int32_t write)
{
    static const char name[] = ":tt";
    const uint32_t block[3] = {(uint32_t)(uintptr_t)name, write ? OPEN_MODE_WRITE : OPEN_MODE_READ,
                               (uint32_t)(sizeof name - 1u)};
    return (int32_t)semihost_call(SYS_OPEN, block);
}

uint32_t semihost_read(int32_t handle, void *buffer, uint32_t n)
{
    unsigned char *p = buffer;
    uint32_t missing = n;
    while (missing > 0u) {
        /* SYS_READ returns the bytes it did not read: the console hands over
         * what it holds, so ask again for the rest. */
        const uint32_t block[3] = {(uint32_t)handle, (uint32_t)(uintptr_t)p, missing};
        const uint32_t left = semihost_call(SYS_READ, block);
        if (left >= missing) {
            break; /* nothing read: end of input */
        }
        p += missing - left;
        missing = left;
    }
    return missing;
}

uint32_t semihost_write(int32_t handle, const void *buffer, uint32_t n)
{
    const uint32_t block[3] = {(uint32_t)handle, (uint32_t)(uintptr_t)buffer, n};
    return semihost_call(SYS_WRITE, block);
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
