/* host_scalar.h - no SIMD: only the portable scalar kernel is compiled
 * (what a target without vector registers runs), larger per-thread chunks. */
#ifndef CRPFB_TESTS_CONFIG_HOST_SCALAR_H
#define CRPFB_TESTS_CONFIG_HOST_SCALAR_H
#define CRPFB_NO_SIMD
#define CRPFB_CHUNK 128
#endif
