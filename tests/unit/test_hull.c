/*
 * test_hull.c - the convex-hull H0 region on known geometry: hulls whose
 * vertices and areas are known by construction, the greedy peel's order on
 * outliers of known area, the point test, and the refusals.
 */
#include "test_common.h"

#define MAXN 64

static unsigned char work[49 * MAXN + 64];

static size_t learn(const double *x, const double *y, size_t n, size_t peel, double *vx,
                    double *vy)
{
    size_t count = 0;
    assert_int_equal(crpfb_hull_learn(x, y, n, peel, work, sizeof work, vx, vy, MAXN, &count),
                     CRPFB_OK);
    return count;
}

/* The unit square's corners, points inside and on an edge: the hull is the
 * square, counter-clockwise from (0, 0). */
static void test_square(void **state)
{
    const double x[] = {0.5, 1, 0, 1, 0.2, 0, 0.5, 0.7};
    const double y[] = {0.5, 0, 0, 1, 0.9, 1, 0.0, 0.1};
    double vx[MAXN], vy[MAXN];
    size_t n;
    (void)state;
    n = learn(x, y, 8, 0, vx, vy);
    assert_int_equal(n, 4);
    assert_true(vx[0] == 0 && vy[0] == 0 && vx[1] == 1 && vy[1] == 0);
    assert_true(vx[2] == 1 && vy[2] == 1 && vx[3] == 0 && vy[3] == 1);
    assert_close(crpfb_hull_area(vx, vy, n), 1.0, 1e-15);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0.5, 0.5), 0);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 1.0, 0.5), 0); /* on an edge: inside */
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0.0, 0.0), 0); /* a vertex */
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 1.0 + 1e-12, 0.5), 1);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0.5, -1e-12), 1);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, NAN, 0.5), 1);
}

/* Outliers below and above the unit square, adding triangles of area 5 and
 * 1.5 (the corners stay vertices): the greedy peel takes the larger first. */
static void test_peel_order(void **state)
{
    const double x[] = {0, 1, 1, 0, 0.5, 0.7, 0.2, 0.5, 0.5};
    const double y[] = {0, 0, 1, 1, 0.5, 0.1, 0.8, -10.0, 4.0};
    static const double area_after[] = {1 + 5 + 1.5, 1 + 1.5, 1};
    double vx[MAXN], vy[MAXN];
    size_t r, n;
    (void)state;
    for (r = 0; r <= 2; r++) {
        n = learn(x, y, 9, r, vx, vy);
        assert_close(crpfb_hull_area(vx, vy, n), area_after[r], 1e-12);
        assert_int_equal(n, r == 0 ? 6 : r == 1 ? 5 : 4);
    }
    n = learn(x, y, 9, 1, vx, vy);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0.5, -10.0), 1);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0.5, 4.0), 0);
    for (r = 0; r < 7; r++)
        assert_int_equal(crpfb_hull_outside(vx, vy, n, x[r], y[r]), 0);
}

/* Two nested regular octagons and a centre: peeling 8 points leaves
 * the inner octagon exactly when each removal is of the outer ring. */
static void test_rings(void **state)
{
    double x[17], y[17], vx[MAXN], vy[MAXN];
    size_t i, n;
    (void)state;
    for (i = 0; i < 8; i++) {
        double a = 2 * M_PI * (double)i / 8;
        x[i] = 3 * cos(a);
        y[i] = 3 * sin(a);
        x[8 + i] = cos(a + 0.1);
        y[8 + i] = sin(a + 0.1);
    }
    x[16] = y[16] = 0;
    n = learn(x, y, 17, 8, vx, vy);
    assert_int_equal(n, 8);
    assert_close(crpfb_hull_area(vx, vy, n), 2 * sqrt(2.0), 1e-12); /* octagon of radius 1 */
}

static void test_collinear(void **state)
{
    const double x[] = {0, 1, 2, 3, 4};
    const double y[] = {0, 1, 2, 3, 4};
    double vx[MAXN], vy[MAXN];
    size_t n;
    (void)state;
    n = learn(x, y, 5, 1, vx, vy);
    assert_int_equal(n, 2);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 2.5, 2.5), 0);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 2.5, 2.6), 1);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 5, 5), 1);
    /* no area to lose: the first vertex in (x, y) order goes */
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 0, 0), 1);
    assert_int_equal(crpfb_hull_outside(vx, vy, n, 4, 4), 0);
}

static void test_refusals(void **state)
{
    double x[] = {0, 1, 0, 1}, y[] = {0, 0, 1, 1}, vx[4] = {7, 7, 7, 7}, vy[4] = {7, 7, 7, 7};
    size_t count = 99;
    (void)state;
    assert_int_equal(crpfb_hull_learn(NULL, y, 4, 0, work, sizeof work, vx, vy, 4, &count),
                     CRPFB_E_NULL);
    assert_int_equal(crpfb_hull_learn(x, y, 2, 0, work, sizeof work, vx, vy, 4, &count),
                     CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_hull_learn(x, y, 4, 2, work, sizeof work, vx, vy, 4, &count),
                     CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_hull_learn(x, y, 4, 0, work, sizeof work, vx, vy, 3, &count),
                     CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_hull_learn(x, y, 4, 0, work, crpfb_hull_work_bytes(4) - 1, vx, vy, 4,
                                      &count),
                     CRPFB_E_HULL_WORK_SMALL);
    y[2] = INFINITY;
    assert_int_equal(crpfb_hull_learn(x, y, 4, 0, work, sizeof work, vx, vy, 4, &count),
                     CRPFB_E_NONFINITE_INPUT);
    assert_true(count == 99 && vx[0] == 7 && vy[3] == 7); /* nothing written */
    assert_int_equal(crpfb_hull_peel_count(100000, 1e-3), 100);
    assert_int_equal(crpfb_hull_peel_count(999, 1e-2), 9);
    assert_int_equal(crpfb_hull_peel_count(10, -0.1), 0);
    assert_string_equal(crpfb_status_str(CRPFB_E_HULL_WORK_SMALL), "CRPFB_E_HULL_WORK_SMALL");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_square),     cmocka_unit_test(test_peel_order),
        cmocka_unit_test(test_rings),      cmocka_unit_test(test_collinear),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
