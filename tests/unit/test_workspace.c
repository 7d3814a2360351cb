/*
 * test_workspace.c - the one caller-owned workspace.
 *
 * crpfb_workspace_size agrees with CRPFB_WORKSPACE_BYTES and with the layout
 * documented in crpfb_workspace.h and with crpfb_workspace_layout; a static array sized by the
 * macro is accepted; a workspace one byte short or misaligned is refused and
 * leaves the detector as it was; crpfb_init and crpfb_process write nothing
 * outside the bytes they are given.
 */
#include "test_common.h"

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))

/* The layout documented in crpfb_workspace.h, written out independently of
 * the macro (the scratch array count is the header's). */
static size_t rup(size_t x)
{
    size_t a = CRPFB_SEGMENT_ALIGN;
    return (x + a - 1) / a * a;
}

static size_t layout_bytes(size_t M, size_t N, size_t K, size_t P)
{
    size_t lanes = N == 1 ? (M < CRPFB_CHUNK ? M : CRPFB_CHUNK) : N;
    lanes = (lanes + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
    return rup(M * P * sizeof(crpfb_real))                  /* cumulated costs */
           + 5 * rup(P * K * sizeof(crpfb_real))            /* energy, f, c, local, cost */
           + rup(P * sizeof(uint32_t))                      /* winners */
           + rup((size_t)CRPFB_MAX_THREADS * lanes * CRPFB__SCRATCH_ARRAYS * sizeof(crpfb_real));
}

static void grid_config(crpfb_config *cfg, uint32_t M, uint32_t N, uint32_t K, uint32_t P)
{
    crpfb_config_default(cfg);
    cfg->filters = M;
    cfg->particles = N;
    cfg->subs_per_block = K;
    cfg->blocks = P;
    cfg->prior = P > 1 ? CRPFB_PRIOR_COND3 : CRPFB_PRIOR_COND2;
}

/* crpfb_workspace_layout (the table crpfb_init carves by): segments in
 * address order, aligned, back to back, of the documented sizes, ending at
 * the workspace size. */
static void check_layout(const crpfb_config *cfg, size_t total, size_t M, size_t N, size_t K,
                         size_t P)
{
    crpfb_segment seg[CRPFB_SEG_COUNT];
    size_t lanes = N == 1 ? (M < CRPFB_CHUNK ? M : CRPFB_CHUNK) : N;
    const size_t want[CRPFB_SEG_COUNT] = {
        M * P * sizeof(crpfb_real), P * K * sizeof(crpfb_real), P * K * sizeof(crpfb_real),
        P * K * sizeof(crpfb_real), P * K * sizeof(crpfb_real), P * K * sizeof(crpfb_real),
        P * sizeof(uint32_t),
        (size_t)CRPFB_MAX_THREADS * ((lanes + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES) *
            CRPFB__SCRATCH_ARRAYS * sizeof(crpfb_real)};
    size_t at = 0;
    int i;
    assert_int_equal(crpfb_workspace_layout(cfg, seg), CRPFB_OK);
    for (i = 0; i < CRPFB_SEG_COUNT; i++) {
        assert_non_null(seg[i].name);
        assert_int_equal(seg[i].offset, at);
        assert_int_equal(seg[i].bytes, want[i]);
        at += rup(seg[i].bytes);
    }
    assert_int_equal(at, total);
}

static void test_layout_refusals(void **state)
{
    crpfb_config cfg;
    crpfb_segment seg[CRPFB_SEG_COUNT];
    (void)state;
    crpfb_config_sim2(&cfg);
    assert_int_equal(crpfb_workspace_layout(NULL, seg), CRPFB_E_NULL);
    assert_int_equal(crpfb_workspace_layout(&cfg, NULL), CRPFB_E_NULL);
    cfg.filters = 0;
    assert_int_equal(crpfb_workspace_layout(&cfg, seg), CRPFB_E_FILTERS);
    assert_string_equal((crpfb_config_sim2(&cfg), crpfb_workspace_layout(&cfg, seg), seg[0].name),
                        "cost");
    assert_string_equal(seg[CRPFB_SEG_SCRATCH].name, "scratch");
}

/* A caller compiled with other size-setting options (another tag) is
 * refused before anything is written. */
static void test_abi_tag_refused(void **state)
{
    static double buf[CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1) / sizeof(double) + 1];
    crpfb_config cfg;
    crpfb_detector det, before;
    (void)state;
    crpfb_config_sim2(&cfg);
    memset(&det, 0x5a, sizeof det);
    before = det;
    assert_int_equal(crpfb_init_abi(&det, &cfg, buf, sizeof buf, NULL, CRPFB_ABI_TAG ^ 1u),
                     CRPFB_E_ABI);
    assert_int_equal(crpfb_init_abi(&det, &cfg, buf, sizeof buf, NULL, CRPFB_ABI_TAG ^ (1u << 31)),
                     CRPFB_E_ABI);
    assert_memory_equal(&det, &before, sizeof det);
    assert_int_equal(crpfb_init_abi(&det, &cfg, buf, sizeof buf, NULL, CRPFB_ABI_TAG), CRPFB_OK);
}

static void test_size_matches_macro(void **state)
{
    static const uint32_t Ms[] = {1, 2, 15, 16, 17, 63, 64, 65, 127, 2000, 100000, 1000000};
    static const uint32_t Ns[] = {1, 2, 15, 16, 17, 200, 400, 800, 4096};
    static const uint32_t Ks[] = {1, 3, 4, 8, 16, 1000};
    static const uint32_t Ps[] = {1, 2, 4, 7, 64};
    size_t a, b, c, d;
    (void)state;
    for (a = 0; a < ARRAY_LEN(Ms); a++)
        for (b = 0; b < ARRAY_LEN(Ns); b++)
            for (c = 0; c < ARRAY_LEN(Ks); c++)
                for (d = 0; d < ARRAY_LEN(Ps); d++) {
                    uint32_t M = Ms[a], N = Ns[b], K = Ks[c], P = Ps[d];
                    crpfb_config cfg;
                    size_t got, macro, mine;
                    /* every product of sizes well inside 31 bits (the
                     * overflow limits are test_config's business) */
                    if ((uint64_t)M * N >= (1u << 31) || (uint64_t)M * P >= (1u << 31))
                        continue;
                    grid_config(&cfg, M, N, K, P);
                    assert_int_equal(crpfb_config_check(&cfg), CRPFB_OK);
                    got = crpfb_workspace_size(&cfg);
                    macro = CRPFB_WORKSPACE_BYTES(M, N, K, P);
                    mine = layout_bytes(M, N, K, P);
                    if (got != macro || got != mine)
                        fail_msg("M=%lu N=%lu K=%lu P=%lu: crpfb_workspace_size %lu, macro %lu, layout %lu",
                                 (unsigned long)M, (unsigned long)N, (unsigned long)K, (unsigned long)P,
                                 (unsigned long)got, (unsigned long)macro, (unsigned long)mine);
                    assert_true(got % CRPFB_SEGMENT_ALIGN == 0);
                    check_layout(&cfg, got, M, N, K, P);
                }
    /* the paper's settings */
    {
        crpfb_config cfg;
        crpfb_config_sim1(&cfg);
        assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(2000, 1, 8, 1));
        crpfb_config_sim2(&cfg);
        assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1));
        crpfb_config_sim3(&cfg);
        assert_int_equal(crpfb_workspace_size(&cfg), CRPFB_WORKSPACE_BYTES(2000, 1, 4, 4));
    }
}

/* Sim2 needs O(M) memory, not O(M*K): the size does not grow with K
 * beyond the five P*K track arrays. */
static void test_size_is_order_m(void **state)
{
    crpfb_config a, b;
    (void)state;
    grid_config(&a, 2000, 1, 16, 1);
    grid_config(&b, 2000, 1, 1600, 1);
    assert_true(crpfb_workspace_size(&b) - crpfb_workspace_size(&a) <=
                5 * rup(1600 * sizeof(crpfb_real)));
}

static void test_size_zero_for_invalid(void **state)
{
    crpfb_config cfg;
    (void)state;
    assert_int_equal(crpfb_workspace_size(NULL), 0);
    grid_config(&cfg, 0, 1, 16, 1);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 0, 16, 1);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 1, 0, 1);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 1, 16, 0);
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 1, 16, 1);
    cfg.sample_rate = 0.0;
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 1, 16, 1);
    cfg.f_max = NAN;
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 1, 16, 1);
    cfg.prior = 9;
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 2000, 4, 16, 1);
    cfg.q = 0;
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
    grid_config(&cfg, 1u << 20, 1, 1, 1u << 13);
    cfg.samples_per_sub = 1;
    assert_int_equal(crpfb_workspace_size(&cfg), 0);
}

/* ---- a static array sized by the macro -------------------------------------- */

#define SIM2_BYTES CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1)

static union {
    long double align_ld;
    double align_d;
    uint64_t align_u;
    void *align_p;
    unsigned char bytes[SIM2_BYTES];
} sim2_ws;

static crpfb_detector static_det;

/* window: a chirp in deterministic Gaussian noise */
static void make_window(crpfb_real *z, size_t n, double fs, uint64_t seed)
{
    crpfb_test_chirp_window(z, n, fs, seed, -20.0, 40.0, 0.5);
}

static void test_static_array(void **state)
{
    static crpfb_real z[2 * 16 * 32];
    crpfb_config cfg;
    crpfb_result res;
    (void)state;
    crpfb_config_sim2(&cfg);
    assert_int_equal(sizeof sim2_ws.bytes, crpfb_workspace_size(&cfg));
    assert_true(((uintptr_t)sim2_ws.bytes % CRPFB_ALIGN) == 0);
    assert_int_equal(crpfb_init(&static_det, &cfg, sim2_ws.bytes, sizeof sim2_ws.bytes, NULL), CRPFB_OK);
    make_window(z, crpfb_window_length(&cfg), cfg.sample_rate, 3u);
    assert_int_equal(crpfb_process(&static_det, z, crpfb_window_length(&cfg), &res), CRPFB_OK);
    assert_true(isfinite(res.metric) && res.metric > 0.0);
    assert_int_equal(res.blocks, 1);
    assert_int_equal(res.subs_per_block, 16);
    assert_true(res.winner[0] < 2000);
    /* the result arrays live in the workspace */
    assert_true((const unsigned char *)res.freq >= sim2_ws.bytes &&
                (const unsigned char *)(res.freq + 16) <= sim2_ws.bytes + sizeof sim2_ws.bytes);
    assert_true((const unsigned char *)res.winner >= sim2_ws.bytes &&
                (const unsigned char *)(res.winner + 1) <= sim2_ws.bytes + sizeof sim2_ws.bytes);
}

/* ---- refusals leave the detector untouched ---------------------------------- */

static unsigned char *aligned_buffer(size_t bytes, unsigned char **base)
{
    /* 64-aligned start, 128 spare bytes on each side */
    unsigned char *b = (unsigned char *)malloc(bytes + 64 + 256);
    uintptr_t a;
    assert_non_null(b);
    a = ((uintptr_t)b + 63u) & ~(uintptr_t)63u;
    *base = b;
    return (unsigned char *)a + 128;
}

static void check_refused(const crpfb_config *cfg, void *ws, size_t bytes, const crpfb_rng *rng,
                          crpfb_status want, const char *what)
{
    crpfb_detector det, copy;
    crpfb_status st;
    memset(&det, 0x3c, sizeof det);
    memcpy(&copy, &det, sizeof det);
    st = crpfb_init(&det, cfg, ws, bytes, rng);
    if (st != want)
        fail_msg("%s: crpfb_init = %s, expected %s", what, crpfb_status_str(st), crpfb_status_str(want));
    if (memcmp(&det, &copy, sizeof det) != 0)
        fail_msg("%s: the detector struct changed", what);
}

static void check_refusals(const crpfb_config *cfg)
{
    size_t bytes = crpfb_workspace_size(cfg);
    unsigned char *base, *ws, *snap;
    crpfb_config bad;
    assert_true(bytes > 0);
    ws = aligned_buffer(bytes, &base);
    memset(ws, 0x77, bytes);
    snap = (unsigned char *)malloc(bytes);
    assert_non_null(snap);
    memcpy(snap, ws, bytes);

    check_refused(cfg, ws, bytes - 1, NULL, CRPFB_E_WORKSPACE_SMALL, "one byte short");
    check_refused(cfg, ws, bytes / 2, NULL, CRPFB_E_WORKSPACE_SMALL, "half the size");
    check_refused(cfg, ws, 0, NULL, CRPFB_E_WORKSPACE_SMALL, "zero bytes");
#if CRPFB_ALIGN > 1
    check_refused(cfg, ws + 1, bytes, NULL, CRPFB_E_WORKSPACE_ALIGN, "misaligned by 1");
    check_refused(cfg, ws + CRPFB_ALIGN / 2, bytes, NULL, CRPFB_E_WORKSPACE_ALIGN, "misaligned by ALIGN/2");
    check_refused(cfg, ws + CRPFB_ALIGN + 1, bytes, NULL, CRPFB_E_WORKSPACE_ALIGN, "misaligned by ALIGN+1");
#endif
    check_refused(cfg, NULL, bytes, NULL, CRPFB_E_NULL, "NULL workspace");
    bad = *cfg;
    bad.filters = 0;
    check_refused(&bad, ws, bytes, NULL, CRPFB_E_FILTERS, "bad config");
    {
        crpfb_detector det;
        memset(&det, 0, sizeof det);
        assert_int_equal(crpfb_init(NULL, cfg, ws, bytes, NULL), CRPFB_E_NULL);
        assert_int_equal(crpfb_init(&det, NULL, ws, bytes, NULL), CRPFB_E_NULL);
    }
    /* a refused init writes nothing into the workspace either */
    assert_memory_equal(ws, snap, bytes);

    /* exactly the size, aligned to CRPFB_ALIGN but not to the segment size:
     * accepted (segments are aligned relative to the base) */
    {
        crpfb_detector det;
        unsigned char *b2;
        unsigned char *w2 = aligned_buffer(bytes + CRPFB_ALIGN, &b2) + CRPFB_ALIGN;
        assert_int_equal(crpfb_init(&det, cfg, w2, bytes, NULL), CRPFB_OK);
        assert_int_equal(crpfb_init(&det, cfg, ws, bytes, NULL), CRPFB_OK);
        assert_int_equal(crpfb_init(&det, cfg, ws, bytes + 1000, NULL), CRPFB_OK);
        free(b2);
    }
    free(snap);
    free(base);
}

static void small_config(crpfb_config *cfg)
{
    crpfb_config_default(cfg);
    cfg->samples_per_sub = 16;
    cfg->subs_per_block = 5;
    cfg->blocks = 2;
    cfg->prior = CRPFB_PRIOR_COND3;
    cfg->filters = 3;
    cfg->particles = 17;
    cfg->q = 5;
}

static void test_refusals(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim2(&cfg);
    check_refusals(&cfg);
    small_config(&cfg);
    check_refusals(&cfg);
    crpfb_config_sim3(&cfg);
    check_refusals(&cfg);
}

/* ---- canary: nothing is written outside [ws, ws + size) ---------------------- */

#define GUARD 4096u

static unsigned char pattern(size_t i)
{
    return (unsigned char)(0xa5u ^ (i * 131u + (i >> 8) * 7u));
}

static void canary_run(const crpfb_config *cfg, unsigned threads, const char *what)
{
    size_t bytes = crpfb_workspace_size(cfg);
    size_t n = crpfb_window_length(cfg);
    size_t total, i;
    unsigned char *raw, *buf, *ws;
    crpfb_real *z;
    crpfb_detector det;
    crpfb_result res;
    int w;

    assert_true(bytes > 0 && n > 0);
    total = GUARD + bytes + GUARD;
    raw = (unsigned char *)malloc(total + 64);
    assert_non_null(raw);
    /* ws aligned to CRPFB_ALIGN but deliberately not to 64 */
    buf = (unsigned char *)(((uintptr_t)raw + 63u) & ~(uintptr_t)63u);
    ws = buf + GUARD + CRPFB_ALIGN;
    for (i = 0; i < total - CRPFB_ALIGN; i++)
        buf[i] = pattern(i);
    z = (crpfb_real *)malloc(2 * n * sizeof(crpfb_real));
    assert_non_null(z);

    assert_int_equal(crpfb_init(&det, cfg, ws, bytes, NULL), CRPFB_OK);
    if (threads > 1)
        assert_int_equal(crpfb_set_threads(&det, threads), CRPFB_OK);
    for (w = 0; w < 3; w++) {
        make_window(z, n, cfg->sample_rate, 100u + (uint64_t)w);
        assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
        assert_true(isfinite(res.metric));
    }
    for (i = 0; i < total - CRPFB_ALIGN; i++) {
        unsigned char *p = buf + i;
        if (p >= ws && p < ws + bytes)
            continue;
        if (*p != pattern(i))
            fail_msg("%s: byte %ld from the workspace start was written", what,
                     p < ws ? -(long)(ws - p) : (long)(p - (ws + bytes)) + (long)bytes);
    }
    free(z);
    free(raw);
}

static void test_canary(void **state)
{
    crpfb_config cfg;
    (void)state;
    crpfb_config_sim2(&cfg);
    canary_run(&cfg, 1, "sim2");
    small_config(&cfg);
    canary_run(&cfg, 1, "M=3 N=17 K=5 P=2");
    crpfb_config_sim3(&cfg);
    canary_run(&cfg, 1, "sim3");
    /* a bank that does not fill the last lane block */
    crpfb_config_sim1(&cfg);
    cfg.filters = 37;
    canary_run(&cfg, 1, "sim1 M=37");
#if CRPFB_MAX_THREADS >= 2
    crpfb_config_sim2(&cfg);
    canary_run(&cfg, 2, "sim2, 2 threads");
    small_config(&cfg);
    canary_run(&cfg, 2, "M=3 N=17 K=5 P=2, 2 threads");
#endif
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_size_matches_macro),
        cmocka_unit_test(test_size_is_order_m),
        cmocka_unit_test(test_size_zero_for_invalid),
        cmocka_unit_test(test_static_array),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_canary),
        cmocka_unit_test(test_layout_refusals),
        cmocka_unit_test(test_abi_tag_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
