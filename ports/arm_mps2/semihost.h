/* semihost.h - the two ARM semihosting calls the port's images need (QEMU -semihosting). */
#ifndef NSNT_SEMIHOST_H
#define NSNT_SEMIHOST_H

#include <stdint.h>

/* Writes a NUL-terminated string to the host's console. */
void semihost_write0(const char *text);

/* Writes value in decimal. */
void semihost_write_u32(uint32_t value);

/* Ends the program; QEMU exits with status code. Does not return. */
void semihost_exit(int32_t code);

#endif
