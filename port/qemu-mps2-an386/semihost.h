/*
 * semihost.h - ARM semihosting (bkpt 0xab) for bare-metal test images, plus
 * the few board services the tests need: exit status, console output, a
 * minimal formatter, the CMSDK timer used as an instruction counter under
 * QEMU -icount, and the stack high-water mark.
 *
 * Needs a debugger or QEMU with `-semihosting-config enable=on,target=native`;
 * without one the bkpt traps (HardFault).
 */
#ifndef CRPFB_PORT_SEMIHOST_H
#define CRPFB_PORT_SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raw call: r0 = op, r1 = arg; returns r0. */
uintptr_t sh_call(uint32_t op, const void *arg);

void sh_write0(const char *s);            /* NUL-terminated string to the console */
void sh_write(const char *s, size_t n);   /* n bytes to the console */

/* Files on the host (mode as in fopen: "rb", "wb"). -1 on error. */
int sh_open(const char *path, const char *mode);
int sh_close(int fd);
long sh_flen(int fd);
/* Returns bytes NOT read (0 = all read), as the semihosting spec says. */
size_t sh_read(int fd, void *buf, size_t n);
size_t sh_writef(int fd, const void *buf, size_t n);

/* Exit QEMU with this status (SYS_EXIT_EXTENDED; 0 = success). */
void m4_exit(int status) __attribute__((noreturn));
/* Called from unexpected exceptions: prints the vector number and exits 3. */
void m4_fault(uint32_t ipsr) __attribute__((noreturn));

/* Minimal printf: %s %c %d %i %u %x %ld %lu %lx %zu %g %e %f (precision ok,
 * width for integers and strings, %-Ns). No heap, no stdio. */
void m4_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* CMSDK APB timer 0 as a free-running down counter at SYSCLK (25 MHz).
 * Under QEMU -icount shift=S the virtual clock advances 2^S ns per
 * instruction, so ticks convert to instructions exactly up to 40 << S. */
void m4_timer_start(void);
uint32_t m4_timer_ticks(void); /* ticks since m4_timer_start */

/* Instructions per timer tick measured on a loop of known length. */
double m4_timer_calibrate(void);

/* Bytes of stack ever written (painted by the startup code). */
size_t m4_stack_used(void);
/* Re-paint the unused part of the stack (call before a measurement). */
void m4_stack_repaint(void);

#ifdef __cplusplus
}
#endif

#endif
