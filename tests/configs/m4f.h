/* m4f.h - Cortex-M4F firmware: float, one thread, the scalar kernel (the
 * only one the target compiles), 16-lane padding to keep the workspace
 * small, 4-byte workspace alignment. */
#ifndef CRPFB_TESTS_CONFIG_M4F_H
#define CRPFB_TESTS_CONFIG_M4F_H
#define CRPFB_MAX_THREADS 1
#define CRPFB_LANES 16
#define CRPFB_CHUNK 32
#define CRPFB_ALIGN 4
#endif
