/*
 * crpfb_config.h - build-time options: every one the library reads.
 *
 * Define CRPFB_CONFIG_FILE="my_config.h" to include your own settings first;
 * anything it leaves undefined gets the default below. tests/configs/ holds
 * sample configurations that `make configs` builds and tests. Options marked
 * (ABI) change struct or workspace sizes: the library and its callers must
 * agree (crpfb_init refuses a mismatch with CRPFB_E_ABI).
 *
 *   CRPFB_DOUBLE        (ABI) real type double instead of float
 *   CRPFB_OPENMP        split the bank across host threads (needs -fopenmp)
 *   CRPFB_MAX_THREADS   per-thread scratch reserved in the workspace
 *                       (default 4 with CRPFB_OPENMP, else 1)
 *   CRPFB_CHUNK         filters processed together by one thread (multiple of
 *                       CRPFB_LANES; default 64)
 *   CRPFB_LANES         lane padding: scratch arrays are rounded up to a
 *                       multiple of it so the kernel never runs a scalar
 *                       tail (default 32; the kernel's vector width, chosen
 *                       from the target, divides it)
 *   CRPFB_ANCHOR        samples between exact sin/cos re-anchors of the phase
 *                       recurrence (default 64, at most 64)
 *   CRPFB_ALIGN         required workspace alignment in bytes (default 8)
 *   CRPFB_NO_SIMD       compile only the portable scalar kernel, no
 *                       intrinsics or vector types (crpfb_kernels.h); the
 *                       kernel files of other instruction sets compile empty
 *
 * CRPFB_MAX_THREADS, CRPFB_CHUNK and CRPFB_LANES are (ABI) too. On x86-64
 * CRPFB_LANES must be a multiple of 32 (two AVX-512 vectors of float: the
 * scratch is padded for the widest kernel, so its size does not depend on
 * the kernel chosen at run time).
 */
#ifndef CRPFB_CONFIG_H
#define CRPFB_CONFIG_H

#ifdef CRPFB_CONFIG_FILE
#include CRPFB_CONFIG_FILE
#endif

#ifndef CRPFB_MAX_THREADS
#ifdef CRPFB_OPENMP
#define CRPFB_MAX_THREADS 4
#else
#define CRPFB_MAX_THREADS 1
#endif
#endif

#ifndef CRPFB_LANES
#define CRPFB_LANES 32
#endif

#ifndef CRPFB_CHUNK
#define CRPFB_CHUNK 64
#endif

#ifndef CRPFB_ANCHOR
#define CRPFB_ANCHOR 64
#endif

#ifndef CRPFB_ALIGN
#define CRPFB_ALIGN 8
#endif

/* Segments inside the workspace start on this boundary (relative to its base). */
#define CRPFB_SEGMENT_ALIGN 64

#include "crpfb_check.h"

#endif /* CRPFB_CONFIG_H */
