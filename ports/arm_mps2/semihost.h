/* semihost.h - the ARM semihosting calls the port's images need (QEMU -semihosting). */
#ifndef NSNT_SEMIHOST_H
#define NSNT_SEMIHOST_H

#include <stdint.h>

/* Writes a NUL-terminated string to the host's console. */
void semihost_write0(const char *text);

/* Writes value in decimal. */
void semihost_write_u32(uint32_t value);

/* Opens ":tt" for reading (write 0) or writing (write 1); returns its handle,
 * -1 when the host refuses. QEMU (target=native) maps it to its own standard
 * input and output, not to the console of semihost_write0 (its stderr). */
int32_t semihost_open_console(int32_t write);

/* Reads n bytes from handle into buffer, waiting for them; returns the bytes
 * still missing (0: all read; n: end of input). */
uint32_t semihost_read(int32_t handle, void *buffer, uint32_t n);

/* Writes n bytes of buffer to handle; returns the bytes not written. */
uint32_t semihost_write(int32_t handle, const void *buffer, uint32_t n);

/* Ends the program; QEMU exits with status code. Does not return. */
void semihost_exit(int32_t code);

#endif
