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
 *   CRPFB_GRID_TABLE    1 (default): crpfb_init stores the grid map index of
 *                       every filter and step (P K M uint32 more workspace),
 *                       so a window costs only the power maps and look-ups;
 *                       0: the trajectories are drawn again every window
 *                       (default 0 with CRPFB_GRID_SMALL, which needs it 0)
 *   CRPFB_GRID_SMALL    0 (default); 1: the grid evaluation in little memory
 *                       (docs/grid.md): the filters' states in 16 bits,
 *                       normals drawn as they are needed, map indices
 *                       computed in the look-up, fewer map rows held at once
 *                       (wider spreads in tiles). Trajectories drawn every
 *                       window. A configuration whose chirp range does not
 *                       fit the 16-bit states is refused (CRPFB_E_GRID_STEP).
 *   CRPFB_WITH_CMSIS_FFT  0 (default): the grid map's own FFT; N, a power of
 *                       two from 16 to 4096: CMSIS-DSP's arm_cfft_f32 for the
 *                       maps of N samples per subinterval (the own FFT for
 *                       other lengths). Float builds without vector kernels
 *                       (Cortex-M; its Helium code on MVE cores); CMSIS-DSP's
 *                       Include/ on the path and its FFT linked
 *                       (port/README.md). Not (ABI).
 *
 * Features a build carries (each 1 by default; 0 leaves its code out of the
 * image, and a configuration asking for it is refused by
 * crpfb_config_check with CRPFB_E_NOT_BUILT, nothing written; the structs
 * keep every field, so sizes do not change):
 *   CRPFB_WITH_GRID        the grid evaluation (evaluation CRPFB_EVAL_GRID)
 *   CRPFB_WITH_CRPF        CRPFs with resampling (particles > 1)
 *   CRPFB_WITH_FB_CRPF     the FB-CRPF (algorithm CRPFB_ALGO_FB_CRPF)
 *   CRPFB_WITH_CHAIN       the chirplet chain (CRPFB_ALGO_CHIRPLET_CHAIN)
 *   CRPFB_WITH_FOLLOWUP    the coherent follow-up (followup.candidates > 0)
 *   CRPFB_WITH_FOLLOWUP_KEEP  its pruning after the first level
 *                       (followup.keep > 0; crpfb_config_best_sim2)
 *   CRPFB_WITH_FRONT_END   the front end (front_end.shape in (0, 1))
 *   CRPFB_FRONT_END_ANY_SHAPE  1: every shape in [0.5, 1) (libm's pow);
 *                       0: only 0.5, the phase (no pow in the image)
 *   CRPFB_WITH_WHITEN      the whitening stage (whiten.order > 0)
 * The exact one-particle bank, the paper's detector, is always built.
 *
 * CRPFB_MAX_THREADS, CRPFB_CHUNK and CRPFB_LANES are (ABI) too. On x86-64
 * CRPFB_LANES must be a multiple of 32 (two AVX-512 vectors of float: the
 * scratch is padded for the widest kernel, so its size does not depend on
 * the kernel chosen at run time); with Helium (the MVE kernel) a multiple
 * of 4.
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

#ifndef CRPFB_GRID_SMALL
#define CRPFB_GRID_SMALL 0
#endif
#ifndef CRPFB_GRID_TABLE
#define CRPFB_GRID_TABLE (!CRPFB_GRID_SMALL)
#endif
#if CRPFB_GRID_SMALL && CRPFB_GRID_TABLE
#error "CRPFB_GRID_SMALL draws the trajectories every window: leave CRPFB_GRID_TABLE unset or 0"
#endif

#ifndef CRPFB_WITH_GRID
#define CRPFB_WITH_GRID 1
#endif
#ifndef CRPFB_WITH_CRPF
#define CRPFB_WITH_CRPF 1
#endif
#ifndef CRPFB_WITH_FB_CRPF
#define CRPFB_WITH_FB_CRPF 1
#endif
#ifndef CRPFB_WITH_CHAIN
#define CRPFB_WITH_CHAIN 1
#endif
#ifndef CRPFB_WITH_FOLLOWUP
#define CRPFB_WITH_FOLLOWUP 1
#endif
#ifndef CRPFB_WITH_FOLLOWUP_KEEP
#define CRPFB_WITH_FOLLOWUP_KEEP 1
#endif
#ifndef CRPFB_WITH_FRONT_END
#define CRPFB_WITH_FRONT_END 1
#endif
#ifndef CRPFB_WITH_WHITEN
#define CRPFB_WITH_WHITEN 1
#endif
#ifndef CRPFB_FRONT_END_ANY_SHAPE
#define CRPFB_FRONT_END_ANY_SHAPE 1
#endif
#ifndef CRPFB_WITH_CMSIS_FFT
#define CRPFB_WITH_CMSIS_FFT 0
#endif

/* Segments inside the workspace start on this boundary (relative to its base). */
#define CRPFB_SEGMENT_ALIGN 64

#include "crpfb_check.h"

#endif /* CRPFB_CONFIG_H */
