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
    CRPFB_SEG_FOLLOWUP, /* the follow-up's (CRPFB_FOLLOWUP_BYTES; empty when it is off) */
    CRPFB_SEG_FRONT_END, /* front_end.shape in (0, 1) only (else empty): 2*P*K*L reals, the
                            window after the front end */
    CRPFB_SEG_GRID,     /* CRPFB_EVAL_GRID only (else empty): the filters' states, one
                           subinterval's power map, FFT tables and buffers, the map
                           indices of every filter and step (src/algo/bank_grid.c) */
    CRPFB_SEG_NODE_SCORE, /* chirplet chain only (else empty): K x padded G reals, node scores */
    CRPFB_SEG_NODE_BACK,  /* chirplet chain only (else empty): K x G uint32, DP back-pointers */
    CRPFB_SEG_WHITEN,     /* whiten.order > 0 only (else empty): the background and the
                             filters (CRPFB_WHITEN_BYTES), then the whitened window */
    CRPFB_SEG_COUNT
} crpfb_segment_id;

/* Bytes of workspace for M filters, N particles, K subintervals, P blocks,
 * with the exact evaluation (the grid segment of CRPFB_EVAL_GRID is not
 * counted: size such a workspace with crpfb_workspace_size). */
#define CRPFB_WORKSPACE_BYTES(M, N, K, P)                                           \
    (CRPFB__RUP((size_t)(M) * (size_t)(P) * sizeof(crpfb_real)) +                   \
     5u * CRPFB__RUP((size_t)(P) * (size_t)(K) * sizeof(crpfb_real)) +              \
     CRPFB__RUP((size_t)(P) * sizeof(uint32_t)) +                                   \
     CRPFB__RUP((size_t)CRPFB_MAX_THREADS * CRPFB__LANES_FOR(M, N) *                \
                CRPFB__SCRATCH_ARRAYS * sizeof(crpfb_real)))

/* Bytes of the follow-up's segment, added to CRPFB_WORKSPACE_BYTES for a
 * configuration with followup.candidates = R > 0 (0 when R is 0): (2 + 4S) R
 * + T (4K + 2KL/S) reals, T = CRPFB_MAX_THREADS, for the candidates' indices,
 * costs and refined models (4 reals per span of the model), and per thread
 * one trajectory (f, c), the first level's refined span centres and one
 * dechirped span of the longest span length KL/S. S is followup.spans, or 1
 * with followup.whole (its span, and its model's, is the whole block). */
#define CRPFB_FOLLOWUP_BYTES(R, K, L, S)                                            \
    ((R) == 0 ? (size_t)0                                                           \
              : CRPFB__RUP(((2u + 4u * (size_t)(S)) * (size_t)(R) +                 \
                            (size_t)CRPFB_MAX_THREADS *                             \
                                (4u * (size_t)(K) +                                 \
                                 2u * (size_t)(K) * (size_t)(L) / (size_t)(S))) *   \
                           sizeof(crpfb_real)))
/* Bytes the follow-up's offset search adds to its segment (R > 0): T (6 B +
 * pad(4 + 8 nf)) + 2 (nf + nc) B (levels + whole) reals, B = pad(K L), pad
 * rounding up to 16, nf = followup.freq_cells, nc = followup.chirp_cells,
 * levels = followup.levels (0 counts as 1), whole = followup.whole: the
 * phasor tables of every span length and per thread the rows of a span. */
#define CRPFB__PAD16(x) ((((size_t)(x)) + 15u) / 16u * 16u)
#define CRPFB_FOLLOWUP_SEARCH_BYTES(R, K, L, levels, whole, nf, nc)                  \
    ((R) == 0 ? (size_t)0                                                           \
              : CRPFB__RUP(((size_t)CRPFB_MAX_THREADS *                              \
                                (6u * CRPFB__PAD16((size_t)(K) * (L)) +             \
                                 CRPFB__PAD16(4u + 8u * (size_t)(nf))) +            \
                            2u * ((size_t)(nf) + (nc)) * CRPFB__PAD16((size_t)(K) * (L)) * \
                                (((levels) == 0 ? 1u : (size_t)(levels)) + (whole))) * \
                           sizeof(crpfb_real)))
/* Bytes of the front end's segment, added to CRPFB_WORKSPACE_BYTES for a
 * configuration with front_end.shape in (0, 1): the window after the front
 * end, 2*P*K*L reals. */
#define CRPFB_FRONT_END_BYTES(K, L, P)                                              \
    CRPFB__RUP(2u * (size_t)(P) * (size_t)(K) * (size_t)(L) * sizeof(crpfb_real))
/* The same segment for the adaptive front end (front_end.adaptive = 1, in
 * place of CRPFB_FRONT_END_BYTES): the window after the front end, and each
 * sample's log |z|^2 (a double) and rank (a uint32). */
#define CRPFB_FRONT_END_ADAPTIVE_BYTES(K, L, P)                                     \
    CRPFB__RUP((size_t)(P) * (size_t)(K) * (size_t)(L) *                             \
               (2u * sizeof(crpfb_real) + sizeof(double) + sizeof(uint32_t)))
/* Bytes of the whitening stage's segment, added to CRPFB_WORKSPACE_BYTES for
 * a configuration with whiten.order = p > 0: 5 + 12 (p + 1) + 5 (p/2 + 1)
 * doubles (the background's autocorrelation with and without its lines, the
 * learned filter, one window's filter, Levinson's scratch, the lines, and
 * one to align them to 8 bytes whatever CRPFB_ALIGN) and two windows,
 * 4*P*K*L reals (without the lines, and whitened). */
#define CRPFB_WHITEN_BYTES(p, K, L, P)                                              \
    ((p) == 0 ? (size_t)0                                                           \
              : CRPFB__RUP((5u + 12u * ((size_t)(p) + 1u) + 5u * ((size_t)(p) / 2u + 1u)) * \
                               sizeof(double) +                                     \
                           4u * (size_t)(P) * (size_t)(K) * (size_t)(L) * sizeof(crpfb_real)))
/*
 * The chirplet chain (algorithm CRPFB_ALGO_CHIRPLET_CHAIN) ignores filters and
 * particles: its layout is the one above with M = 1 and N = G, the nodes of
 * its grid (crpfb_chain_grid), plus the two node segments. The FB-CRPF needs
 * no more than the CRPF bank.
 */
#define CRPFB_WORKSPACE_BYTES_CHAIN(G, K, P)                                        \
    (CRPFB_WORKSPACE_BYTES(1, G, K, P) +                                            \
     CRPFB__RUP((size_t)(K) * CRPFB__PAD(G) * sizeof(crpfb_real)) +                 \
     CRPFB__RUP((size_t)(K) * (size_t)(G) * sizeof(uint32_t)))
#define CRPFB_WORKSPACE_BYTES_FB_CRPF(M, N, K, P) CRPFB_WORKSPACE_BYTES(M, N, K, P)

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
