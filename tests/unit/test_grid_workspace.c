/*
 * test_grid_workspace.c - the grid segment holds the grid's arrays and
 * nothing else (crpfb_workspace.h, docs/grid.md "Memory"): the filters'
 * states and four steps of normals, one step's map indices, the map of the
 * rows held at once, the FFT work and tables, and with CRPFB_GRID_TABLE the
 * map indices and chirp rows of every step; with CRPFB_GRID_SMALL and the
 * moves stored (R L a power of two, the derived chirp step, K >= 2: every
 * case here) a header (a flag, the rows of every step in int16), the 16-bit
 * cells and the moves (11 base-7 digits to a uint32 a step, or the 16-bit
 * f, c and pending normal if those are larger), the map of the rows of the
 * prior's chirp range plus 1 standard deviation of the walk, the FFT work
 * and tables unless the bank's scratch holds them (beside two of its
 * arrays). The reference adds them up here from the grid's rules
 * (docs/grid.md), independently of the library.
 */
#include "test_common.h"

#ifndef CRPFB_GRID_SMALL
#define CRPFB_GRID_SMALL 0
#endif
#ifndef CRPFB_GRID_TABLE
#define CRPFB_GRID_TABLE (!CRPFB_GRID_SMALL)
#endif

/* chirp rows transformed together (the map's batches): the vector kernels'
 * on x86-64 and AArch64, one row otherwise */
#if !defined(CRPFB_NO_SIMD) && defined(__GNUC__) &&                                        \
    (defined(__x86_64__) || (defined(__aarch64__) && defined(__ARM_NEON)))
#ifdef CRPFB_DOUBLE
#define BATCH 4u
#else
#define BATCH 8u
#endif
#else
#define BATCH 1u
#endif

static size_t rup(size_t x)
{
    return (x + CRPFB_SEGMENT_ALIGN - 1) / CRPFB_SEGMENT_ALIGN * CRPFB_SEGMENT_ALIGN;
}

/* Bytes of the grid segment of cfg (grid steps derived: R = 4). */
static size_t grid_bytes(const crpfb_config *cfg)
{
    const size_t L = cfg->samples_per_sub, K = cfg->subs_per_block, R = 4, nf = R * L;
    const size_t lanes = CRPFB__PAD(cfg->filters), r = sizeof(crpfb_real);
    const double dc = cfg->sample_rate * cfg->sample_rate / (2.0 * R * L * L);
    const double cmax = fmax(fabs(cfg->c_min), fabs(cfg->c_max)) + K * 5.77 * cfg->sigma_v;
    const double sd = CRPFB_GRID_SMALL ? 2.0 : 8.0;
    double want = ceil((cfg->c_max - cfg->c_min + sd * cfg->sigma_v * sqrt((double)K - 1)) / dc) + 2;
    const size_t work = 2 * L * R * BATCH + 2 * R * BATCH + 2 * L;
    size_t scratch_lanes = cfg->filters < CRPFB_CHUNK ? cfg->filters : CRPFB_CHUNK;
    const double reach = floor(2 * cmax / dc) + 2;
    size_t rows, bytes, steps = (size_t)cfg->blocks * K;
    want = want < reach ? want : reach;
    rows = want < 1024 ? (size_t)want : 1024;
    rows = (rows + BATCH - 1) / BATCH * BATCH;
    rows = rows > 1024 ? 1024 : rows;
    scratch_lanes = (scratch_lanes + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
    if (CRPFB_GRID_SMALL) {
        const size_t tab = 2 * L * R * BATCH + 3 * L, P = cfg->blocks, M = cfg->filters;
        const size_t cells = rup(lanes * 2) + rup(P * (K - 1) * ((M + 10) / 11) * 4);
        return rup(4 + P * K * 4) + (cells > 3 * rup(lanes * 2) ? cells : 3 * rup(lanes * 2)) +
               rup(rows * nf * r) + (work <= 12 * scratch_lanes ? 0 : rup(work * r)) +
               (work <= 12 * scratch_lanes && work + tab <= 12 * scratch_lanes ? 0 : rup(tab * r));
    }
    bytes = 7 * rup(lanes * r) + rup(rows * nf * r) +
            rup((2 * L * R * BATCH + 2 * R * BATCH + 2 * L) * r) /* FFT work */ +
            rup((2 * L * R * BATCH + 3 * L) * r) /* FFT tables */;
    if (CRPFB_GRID_TABLE)
        bytes += rup(steps * lanes * 4) + rup(steps * 2 * 4);
    return bytes;
}

static void expect_grid(crpfb_config *cfg, const char *what)
{
    crpfb_segment seg[CRPFB_SEG_COUNT];
    size_t exact;
    cfg->evaluation = CRPFB_EVAL_EXACT;
    exact = crpfb_workspace_size(cfg);
    cfg->evaluation = CRPFB_EVAL_GRID;
    assert_int_equal(crpfb_workspace_layout(cfg, seg), CRPFB_OK);
    if (seg[CRPFB_SEG_GRID].bytes != grid_bytes(cfg))
        fail_msg("%s: grid segment %zu bytes, its arrays %zu", what, seg[CRPFB_SEG_GRID].bytes,
                 grid_bytes(cfg));
    assert_int_equal(crpfb_workspace_size(cfg), exact + rup(grid_bytes(cfg)));
}

static void test_grid_segment_is_its_arrays(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim2(&cfg);
    if (crpfb_config_check(&cfg) != CRPFB_OK)
        fail();
    cfg.evaluation = CRPFB_EVAL_GRID;
    if (crpfb_config_check(&cfg) == CRPFB_E_NOT_BUILT)
        skip();
    expect_grid(&cfg, "sim2");
    crpfb_config_sim1(&cfg);
    cfg.filters = 100;
    expect_grid(&cfg, "sim1, 100 filters");
    crpfb_config_sim3(&cfg);
    expect_grid(&cfg, "sim3");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid_segment_is_its_arrays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
