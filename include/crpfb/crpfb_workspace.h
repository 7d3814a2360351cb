/*
 * crpfb_workspace.h - size and layout of the detector's workspace.
 *
 * CRPFB_WORKSPACE_BYTES(M, N, K, P) is a constant expression for static
 * arrays; crpfb_workspace_size(&cfg) (crpfb_detector.h) gives the same number
 * at run time and crpfb_workspace_layout the segments one by one. All three
 * follow one table (src/core/workspace.c); tests/unit/test_workspace.c holds
 * them equal. Each segment starts on a CRPFB_SEGMENT_ALIGN boundary relative
 * to the workspace's base.
 */
#ifndef CRPFB_WORKSPACE_H
#define CRPFB_WORKSPACE_H

#include "crpfb_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CRPFB__RUP(x) ((((size_t)(x)) + (CRPFB_SEGMENT_ALIGN - 1)) & ~(size_t)(CRPFB_SEGMENT_ALIGN - 1))
#define CRPFB__MIN(a, b) ((a) < (b) ? (a) : (b))
#define CRPFB__PAD(x) ((((size_t)(x)) + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES)
/* lanes of one thread's scratch: a chunk of filters (N = 1) or one filter's particles */
#define CRPFB__LANES_FOR(M, N) CRPFB__PAD((N) == 1 ? CRPFB__MIN((size_t)(M), (size_t)CRPFB_CHUNK) : (size_t)(N))
/* arrays of one thread's scratch: f, c, C, loc, six of the LFM kernel, and
 * four more (normals of four steps, or the resampler's copies) */
#define CRPFB__SCRATCH_ARRAYS 14

/* The segments, in address order. */
typedef enum crpfb_segment_id {
    CRPFB_SEG_COST = 0, /* M*P reals: cumulated cost of every filter */
    CRPFB_SEG_ENERGY,   /* P*K reals: ||z_k||^2 */
    CRPFB_SEG_FREQ,     /* P*K reals: track f */
    CRPFB_SEG_CHIRP,    /* P*K reals: track c */
    CRPFB_SEG_LOCAL,    /* P*K reals: local metric */
    CRPFB_SEG_DCOST,    /* P*K reals: the winner's incremental cost */
    CRPFB_SEG_WINNER,   /* P uint32: winner per block */
    CRPFB_SEG_SCRATCH,  /* CRPFB_MAX_THREADS x lanes x CRPFB__SCRATCH_ARRAYS reals */
    CRPFB_SEG_COUNT
} crpfb_segment_id;

/* Bytes of workspace for M filters, N particles, K subintervals, P blocks. */
#define CRPFB_WORKSPACE_BYTES(M, N, K, P)                                           \
    (CRPFB__RUP((size_t)(M) * (size_t)(P) * sizeof(crpfb_real)) +                   \
     5u * CRPFB__RUP((size_t)(P) * (size_t)(K) * sizeof(crpfb_real)) +              \
     CRPFB__RUP((size_t)(P) * sizeof(uint32_t)) +                                   \
     CRPFB__RUP((size_t)CRPFB_MAX_THREADS * CRPFB__LANES_FOR(M, N) *                \
                CRPFB__SCRATCH_ARRAYS * sizeof(crpfb_real)))

typedef struct crpfb_segment {
    const char *name; /* "cost", "energy", ... */
    size_t offset;    /* from the workspace's base */
    size_t bytes;     /* used (the next segment starts at the rounded-up end) */
} crpfb_segment;

struct crpfb_config;

/* The layout of cfg's workspace into out[0 .. CRPFB_SEG_COUNT-1].
 * Errors: CRPFB_E_NULL, any crpfb_config_check status. */
crpfb_status crpfb_workspace_layout(const struct crpfb_config *cfg,
                                    crpfb_segment out[CRPFB_SEG_COUNT]);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_WORKSPACE_H */
