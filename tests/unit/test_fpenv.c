/*
 * test_fpenv.c - the bank runs with subnormals flushed to zero, and the
 * caller's floating-point mode is restored afterwards.
 *
 * Subnormal operands cost a microcode assist per operation on x86: data
 * scaled by 1e-40 made a window 33 times slower before the flush (the time
 * itself is measured by `make bench`: sim2.subnormal_vs_normal). A pluggable
 * generator runs inside the bank, so it can see the mode the kernels run in.
 */
#include "test_common.h"

#if defined(__x86_64__) && defined(__SSE2__)
#include <xmmintrin.h>
#define FTZ_DAZ 0x8040u
/* the control bits of MXCSR (the low six are sticky exception flags) */
static unsigned int mode_now(void) { return _mm_getcsr() & ~0x3fu; }
static void mode_set(unsigned int m) { _mm_setcsr(m); }
#define HAVE_MODE 1
#elif defined(__aarch64__)
#define FTZ_DAZ (1u << 24)
static unsigned int mode_now(void)
{
    unsigned long v;
    __asm__ __volatile__("mrs %0, fpcr" : "=r"(v));
    return (unsigned int)v; /* (FPCR holds control bits only) */
}
static void mode_set(unsigned int m)
{
    unsigned long v = m;
    __asm__ __volatile__("msr fpcr, %0" : : "r"(v));
}
#define HAVE_MODE 1
#endif

#ifdef HAVE_MODE
static unsigned int seen_inside;
static unsigned long calls;

/* Philox through the pluggable interface, recording the mode it runs in. */
static void spy(void *ctx, const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    (void)ctx;
    seen_inside &= mode_now();
    calls++;
    crpfb_philox4x32_10(key, ctr, out);
}

static double ws[1 << 16];
static crpfb_real z[2 * 512];

static void test_flush_inside_restored_after(void **state)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    crpfb_rng rng;
    const unsigned int caller = mode_now() & ~FTZ_DAZ; /* the caller keeps subnormals */
    size_t n, i;
    (void)state;
    crpfb_config_sim2(&cfg);
    cfg.filters = 64;
    n = crpfb_window_length(&cfg);
    for (i = 0; i < 2 * n; i++)
        z[i] = (crpfb_real)((i % 7) - 3) * (crpfb_real)1e-20 * (crpfb_real)1e-20; /* subnormal */
    rng.generate = spy;
    rng.ctx = NULL;
    assert_int_equal(crpfb_init(&det, &cfg, ws, sizeof ws, &rng), CRPFB_OK);
    mode_set(caller);
    seen_inside = ~0u;
    calls = 0;
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_true(calls > 0);
    if ((seen_inside & FTZ_DAZ) != FTZ_DAZ)
        fail_msg("the bank ran with mode %#x: subnormals not flushed", seen_inside);
    assert_int_equal(mode_now(), caller); /* restored */
    assert_true(res.metric == 0.0); /* flushed input: nothing to find */
    mode_set(caller | FTZ_DAZ);       /* a caller that flushes already keeps its mode */
    assert_int_equal(crpfb_process(&det, z, n, &res), CRPFB_OK);
    assert_int_equal(mode_now(), caller | FTZ_DAZ);
    mode_set(caller);
}
#endif

int main(void)
{
#ifdef HAVE_MODE
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flush_inside_restored_after),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
#else
    printf("test_fpenv: no floating-point mode register on this target; nothing to test\n");
    return 0;
#endif
}
