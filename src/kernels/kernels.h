/*
 * kernels.h - the kernel table: the bank's hot loops, compiled once per
 * instruction set (kernels_<isa>.c) and chosen at crpfb_init (dispatch.c).
 * Not installed.
 */
#ifndef CRPFB_KERNELS_PRIVATE_H
#define CRPFB_KERNELS_PRIVATE_H

#include <stddef.h>
#include <stdint.h>

#include "crpfb/crpfb_kernels.h"
#include "crpfb/crpfb_types.h"

/* The grid's kernels are in a table only when the build carries the grid
 * evaluation (CRPFB_WITH_GRID): else the image leaves them out. */
#if CRPFB_WITH_GRID
#define CRPFB__GRID_KERNELS(powermap, map_costs) powermap, map_costs
#else
#define CRPFB__GRID_KERNELS(powermap, map_costs) NULL, NULL
#endif
/* and the follow-up's only when it carries the follow-up (CRPFB_WITH_FOLLOWUP) */
#if CRPFB_WITH_FOLLOWUP
#define CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate) offset_sums, chain_rotate
#else
#define CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate) NULL, NULL
#endif

/* Which tables this target compiles. x86-64 builds list every x86 file
 * (each with its own -m flags: mk/sources.mk, CMakeLists.txt), AArch64 the
 * NEON one, an M-profile core with Helium floating point (MVE-F, e.g. the
 * Cortex-M55) the MVE one, in float builds; every build has the scalar one.
 * CRPFB_NO_SIMD keeps only it. */
#if !defined(CRPFB_NO_SIMD) && (defined(__x86_64__) || defined(_M_X64)) && defined(__GNUC__)
#define CRPFB__KERNELS_X86 1
#elif !defined(CRPFB_NO_SIMD) && defined(__aarch64__) && defined(__ARM_NEON) && defined(__GNUC__)
#define CRPFB__KERNELS_NEON 1
#elif !defined(CRPFB_NO_SIMD) && !defined(CRPFB_DOUBLE) && defined(__ARM_FEATURE_MVE) &&         \
    (__ARM_FEATURE_MVE & 2) && defined(__GNUC__)
#define CRPFB__KERNELS_MVE 1
#endif

/* The widest kernel's lanes: two 64-byte vectors of float (AVX-512). The
 * scratch is padded to CRPFB_LANES for every kernel, so its size cannot
 * depend on the kernel chosen. */
#if defined(CRPFB__KERNELS_X86) && (CRPFB_LANES % 32) != 0
#error "CRPFB_LANES must be a multiple of 32 on x86-64 (two AVX-512 vectors of float)"
#endif
#if defined(CRPFB__KERNELS_NEON) && (CRPFB_LANES % 8) != 0
#error "CRPFB_LANES must be a multiple of 8 on AArch64 (two NEON vectors of float)"
#endif
#if defined(CRPFB__KERNELS_MVE) && (CRPFB_LANES % 4) != 0
#error "CRPFB_LANES must be a multiple of 4 with Helium (one MVE vector of float)"
#endif

/* Most lanes a kernel's normals4 stores for a count of 1 (the AVX-512
 * Philox group); the lane padding holds whole groups. */
#define CRPFB__KERNEL_GROUP_MAX 16
#if CRPFB__KERNEL_GROUP_MAX > CRPFB_LANES && defined(CRPFB__KERNELS_X86)
#error "CRPFB_LANES must hold a whole AVX-512 Philox group"
#endif

/* Per-lane scratch of the LFM kernel, each array `lanes` long. */
typedef struct crpfb__lfm_scratch {
    crpfb_real *hr, *hi; /* atom at the anchor */
    crpfb_real *rr, *ri; /* phase step at the anchor */
    crpfb_real *dr, *di; /* chirp step, constant per subinterval */
} crpfb__lfm_scratch;

/* The same scratch from lane j on: a block of lanes re-anchored on its own. */
static inline crpfb__lfm_scratch crpfb__lfm_scratch_at(const crpfb__lfm_scratch *s, size_t j)
{
    crpfb__lfm_scratch b;
    b.hr = s->hr + j;
    b.hi = s->hi + j;
    b.rr = s->rr + j;
    b.ri = s->ri + j;
    b.dr = s->dr + j;
    b.di = s->di + j;
    return b;
}

/* Arguments of the built-in generator's normals for a set of lanes: lane j
 * draws from counter {i0 + j di, m0 + j dm, g, c3} under key {k0, k1}. */
typedef struct crpfb__normals_args {
    uint32_t k0, k1, i0, di, m0, dm, g, c3, count;
    crpfb_real sigma;
} crpfb__normals_args;

typedef struct crpfb__kernels {
    crpfb_kernel id;
    /*
     * loc[j] = |<z, h(f[j], c[j])>|^2, j < lanes, for one subinterval z of L
     * complex samples with sample period ts. lanes is a multiple of
     * CRPFB_LANES; f, c, loc and the scratch arrays must not overlap. Lane
     * j's result depends only on f[j], c[j] and z.
     */
    void (*lfm_correlate)(const crpfb_real *z, uint32_t L, crpfb_real ts, const crpfb_real *f,
                          const crpfb_real *c, crpfb_real *loc, size_t lanes,
                          const crpfb__lfm_scratch *s);
    /* The four normals (sigma applied) of every lane into v[0..3][j]; the
     * arrays are padded to CRPFB_LANES past count (whole vectors are stored). */
    void (*normals4)(const crpfb__normals_args *a, crpfb_real *const v[4]);
    /* e[k] = ||z_k||^2 for K subintervals of L complex samples. */
    void (*energies)(const crpfb_real *z, uint32_t L, uint32_t K, crpfb_real *e);
    /* The power map of one subinterval over `rows` chirp rows j0 + t and
     * R L frequency bins (CRPFB_EVAL_GRID; kernels/powermap.h). */
    void (*powermap)(const crpfb_real *z, uint32_t L, uint32_t R, crpfb_real ts, crpfb_real dc,
                     int32_t j0, uint32_t rows, const crpfb_real *tab, crpfb_real *map,
                     crpfb_real *work);
    /* cost[j] += E - map[idx[j]], j < M: every filter's look-up in the map */
    void (*map_costs)(const uint32_t *idx, size_t M, const crpfb_real *map, crpfb_real E,
                      crpfb_real *cost);
    /* The follow-up's offset sums of one chirp row pair of a span
     * (kernels/offset_body.h; algo/followup_search.c). */
    void (*offset_sums)(const crpfb_real *yr, const crpfb_real *yi, const crpfb_real *chirp,
                        const crpfb_real *freq, uint32_t nf, uint32_t Lp, crpfb_real *rows,
                        crpfb_real *out);
    /* y = z times the phasor of four interleaved product chains (the
     * follow-up's dechirp; kernels/offset_body.h) */
    void (*chain_rotate)(const crpfb_real *z, uint32_t n, const double *st, crpfb_real *y);
} crpfb__kernels;

extern const crpfb__kernels crpfb__kernels_scalar;
#ifdef CRPFB__KERNELS_X86
extern const crpfb__kernels crpfb__kernels_sse2;
extern const crpfb__kernels crpfb__kernels_avx2;
extern const crpfb__kernels crpfb__kernels_avx512;
#endif
#ifdef CRPFB__KERNELS_NEON
extern const crpfb__kernels crpfb__kernels_neon;
#endif
#ifdef CRPFB__KERNELS_MVE
extern const crpfb__kernels crpfb__kernels_mve;
/* The scalar table's entries that the MVE table shares (kernels_scalar.c
 * exports them under these names only in MVE builds). */
void crpfb__scalar_powermap(const crpfb_real *z, uint32_t L, uint32_t R, crpfb_real ts,
                            crpfb_real dc, int32_t j0, uint32_t rows, const crpfb_real *tab,
                            crpfb_real *map, crpfb_real *work);
void crpfb__scalar_map_costs(const uint32_t *idx, size_t M, const crpfb_real *map, crpfb_real E,
                             crpfb_real *cost);
void crpfb__scalar_offset_sums(const crpfb_real *yr, const crpfb_real *yi, const crpfb_real *chirp,
                               const crpfb_real *freq, uint32_t nf, uint32_t Lp, crpfb_real *rows,
                               crpfb_real *out);
void crpfb__scalar_chain_rotate(const crpfb_real *z, uint32_t n, const double *st, crpfb_real *y);
#endif

/* The table of kernel k, or NULL when it is not compiled in or the CPU
 * cannot run it; CRPFB_KERNEL_AUTO gives the widest available (dispatch.c). */
const crpfb__kernels *crpfb__kernels_get(crpfb_kernel k);

/* x86 CPU features, probed once (cpu_x86.c). */
#ifdef CRPFB__KERNELS_X86
int crpfb__cpu_has_avx2_fma(void);
int crpfb__cpu_has_avx512f(void);
#endif

#endif /* CRPFB_KERNELS_PRIVATE_H */
