/*
 * test_hull.c - the convex-hull H0 region on known geometry: hulls whose
 * vertices and areas are known by construction, the greedy peel's order on
 * outliers of known area, the point test, and the refusals; repeated and
 * collinear points against a brute-force greedy peel in exact arithmetic.
 * Every test runs under alarm(): a peel that does not end fails.
 */
#define _POSIX_C_SOURCE 200809L
#include <unistd.h>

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

/* Three points, each twice: every peel depth up to n - 3 must end. A first
 * copy goes for nothing (the lowest (x, y) on the tie at loss 0); then the
 * lone (0, 2) loses the whole area; then the segment's lower end goes. */
static void test_repeated_points(void **state)
{
    const double x[] = {0, 0, 2, 2, 2, 2};
    const double y[] = {2, 2, 0, 0, 1, 1};
    double vx[MAXN], vy[MAXN];
    size_t r, n;
    (void)state;
    for (r = 0; r <= 3; r++) {
        n = learn(x, y, 6, r, vx, vy);
        assert_int_equal(n, r < 2 ? 3 : 2);
        assert_close(crpfb_hull_area(vx, vy, n), r < 2 ? 1.0 : 0.0, 1e-15);
        assert_int_equal(crpfb_hull_outside(vx, vy, n, 0, 2), r < 2 ? 0 : 1);
        assert_int_equal(crpfb_hull_outside(vx, vy, n, 2, 0.5), 0);
    }
    /* one point six times, and two points three times each */
    {
        const double px[] = {1, 1, 1, 1, 1, 1}, py[] = {5, 5, 5, 5, 5, 5};
        const double qx[] = {0, 3, 0, 3, 0, 3}, qy[] = {1, 1, 1, 1, 1, 1};
        for (r = 0; r <= 3; r++) {
            n = learn(px, py, 6, r, vx, vy);
            assert_int_equal(n, 1);
            assert_true(vx[0] == 1 && vy[0] == 5);
            n = learn(qx, qy, 6, r, vx, vy);
            assert_true(n >= 1 && n <= 2);
            assert_int_equal(crpfb_hull_outside(vx, vy, n, 3, 1), 0);
        }
    }
}

/* ---- brute-force reference: greedy peel by recomputing every hull ---- */

typedef struct ipt {
    long x, y;
} ipt;

static long icross(ipt a, ipt b, ipt c)
{
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/* 1 when q is a vertex of the hull of s[0..k) (an extreme point): no two
 * points of the set other than q's copies hold it in their closed segment
 * or triangle. Twice the hull's area by gift wrapping. */
static int extreme(const ipt *s, size_t k, ipt q)
{
    size_t i, j, l;
    for (i = 0; i < k; i++) {
        if (s[i].x == q.x && s[i].y == q.y)
            continue;
        for (j = i; j < k; j++) {
            ipt a = s[i], b = s[j];
            if (b.x == q.x && b.y == q.y)
                continue;
            if (icross(a, b, q) == 0 && (q.x - a.x) * (q.x - b.x) <= 0 &&
                (q.y - a.y) * (q.y - b.y) <= 0)
                return 0;
            for (l = j; l < k; l++) {
                ipt c = s[l];
                long d1, d2, d3;
                if (c.x == q.x && c.y == q.y)
                    continue;
                d1 = icross(a, b, q);
                d2 = icross(b, c, q);
                d3 = icross(c, a, q);
                if (icross(a, b, c) != 0 &&
                    ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)))
                    return 0;
            }
        }
    }
    return 1;
}

static long area2(const ipt *s, size_t k)
{
    ipt v[MAXN];
    size_t h = 0, i, j;
    long a = 0;
    for (i = 0; i < k; i++) { /* distinct extreme points, sorted by angle around the centroid */
        int dup = 0;
        for (j = 0; j < h; j++)
            dup |= v[j].x == s[i].x && v[j].y == s[i].y;
        if (!dup && extreme(s, k, s[i]))
            v[h++] = s[i];
    }
    if (h < 3)
        return 0;
    for (i = 1; i < h; i++) /* sort counter-clockwise about v[0] after making it the lowest */
        if (v[i].x < v[0].x || (v[i].x == v[0].x && v[i].y < v[0].y)) {
            ipt t = v[0];
            v[0] = v[i];
            v[i] = t;
        }
    for (i = 1; i < h; i++)
        for (j = i + 1; j < h; j++)
            if (icross(v[0], v[i], v[j]) < 0) {
                ipt t = v[i];
                v[i] = v[j];
                v[j] = t;
            }
    for (i = 0; i < h; i++)
        a += v[i].x * v[(i + 1) % h].y - v[(i + 1) % h].x * v[i].y;
    return a;
}

/* One greedy removal: the hull vertex whose removal loses the most area,
 * the lowest (x, y) on ties; returns the survivors' count in s. */
static size_t reference_step(ipt *s, size_t k)
{
    long whole = area2(s, k), best_loss = -1;
    size_t best = k, i;
    for (i = 0; i < k; i++) {
        ipt t;
        long loss;
        if (!extreme(s, k, s[i]))
            continue;
        t = s[i];
        s[i] = s[k - 1];
        loss = whole - area2(s, k - 1);
        s[k - 1] = s[i];
        s[i] = t;
        if (loss > best_loss ||
            (loss == best_loss && (t.x < s[best].x || (t.x == s[best].x && t.y < s[best].y)))) {
            best_loss = loss;
            best = i;
        }
    }
    s[best] = s[--k];
    return k;
}

/* Points on a small integer grid (many repeats and collinear triples), all
 * peel depths: the learned hull has the reference survivors' extreme points
 * as its vertices, is convex and counter-clockwise, and holds every survivor. */
static void test_random_against_reference(void **state)
{
    static const int sides[] = {2, 3, 4, 7};
    uint64_t seed = 12345;
    int trial;
    (void)state;
    for (trial = 0; trial < 2000; trial++) {
        const int side = sides[trial % 4];
        const size_t n = 3 + (size_t)(trial % 14);
        double x[MAXN], y[MAXN], vx[MAXN], vy[MAXN];
        ipt s[MAXN], t[MAXN];
        size_t i, j, peel, count, k, ext;
        for (i = 0; i < n; i++) {
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            s[i].x = (long)((seed >> 33) % (uint64_t)side);
            s[i].y = (long)((seed >> 45) % (uint64_t)side);
            if (trial % 5 == 0)
                s[i].y = s[i].x; /* all on one line */
            x[i] = (double)s[i].x;
            y[i] = (double)s[i].y;
        }
        memcpy(t, s, n * sizeof *s);
        for (peel = 0, k = n; peel <= n - 3; peel++) {
            if (peel > 0)
                k = reference_step(t, k);
            count = learn(x, y, n, peel, vx, vy);
            assert_close(crpfb_hull_area(vx, vy, count), 0.5 * (double)area2(t, k), 0);
            for (i = ext = 0; i < k; i++) { /* survivors inside; distinct extreme ones are vertices */
                int dup = 0, found = 0;
                assert_int_equal(crpfb_hull_outside(vx, vy, count, (double)t[i].x,
                                                    (double)t[i].y), 0);
                for (j = 0; j < i; j++)
                    dup |= t[j].x == t[i].x && t[j].y == t[i].y;
                if (dup || !extreme(t, k, t[i]))
                    continue;
                ext++;
                for (j = 0; j < count; j++)
                    found |= vx[j] == (double)t[i].x && vy[j] == (double)t[i].y;
                assert_true(found);
            }
            assert_int_equal(count, ext);
            for (i = 0; count >= 3 && i < count; i++) { /* strictly convex, counter-clockwise */
                ipt a = {(long)vx[i], (long)vy[i]}, b = {(long)vx[(i + 1) % count],
                                                          (long)vy[(i + 1) % count]},
                    c = {(long)vx[(i + 2) % count], (long)vy[(i + 2) % count]};
                assert_true(icross(a, b, c) > 0);
            }
        }
    }
}

/* The depth chosen on held-out points: the unit square's corners and 40
 * interior points learn; 90 held-out points lie inside the square near its
 * corners and 10 far above it. The bare hull (the square) lets exactly the
 * 10 out, a first peel cuts a corner and more: pfa 0.1 (10 of 100) keeps
 * depth 0; pfa 0.05 cannot be met (CRPFB_E_HULL_PFA). Then the refusals. */
static void test_calibrate(void **state)
{
    double x[44], y[44], hx[100], hy[100], vx[MAXN], vy[MAXN];
    size_t i, count = 99, peel = 99, out = 99;
    (void)state;
    x[0] = 0, y[0] = 0, x[1] = 1, y[1] = 0, x[2] = 1, y[2] = 1, x[3] = 0, y[3] = 1;
    for (i = 4; i < 44; i++) { /* a grid strictly inside */
        x[i] = 0.1 + 0.8 * (double)((i - 4) % 8) / 7.0;
        y[i] = 0.1 + 0.8 * (double)((i - 4) / 8) / 4.0;
    }
    for (i = 0; i < 100; i++) {
        hx[i] = 0.05 + 0.9 * (double)(i % 10) / 9.0;
        hy[i] = i < 90 ? 0.05 + 0.9 * (double)(i / 10) / 8.0 : 2.0; /* the last 10 above */
    }
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, hx, hy, 100, 0.1, work, sizeof work, vx, vy,
                                          MAXN, &count, &peel, &out),
                     CRPFB_OK);
    /* depth 1 already cuts a corner off, letting some held-out points out of 0.1 nh = 10 */
    assert_int_equal(peel, 0);
    assert_int_equal(out, 10);
    assert_int_equal(count, 4);
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, hx, hy, 100, 0.05, work, sizeof work, vx, vy,
                                          MAXN, &count, &peel, &out),
                     CRPFB_E_HULL_PFA);
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, hx, hy, 100, 0.0, work, sizeof work, vx, vy,
                                          MAXN, &count, &peel, &out),
                     CRPFB_E_PFA);
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, hx, hy, 100, 0.005, work, sizeof work, vx,
                                          vy, MAXN, &count, &peel, &out),
                     CRPFB_E_ARGUMENT); /* pfa nh < 1 */
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, NULL, hy, 100, 0.1, work, sizeof work, vx,
                                          vy, MAXN, &count, &peel, &out),
                     CRPFB_E_NULL);
    hy[3] = NAN;
    assert_int_equal(crpfb_hull_calibrate(x, y, 44, hx, hy, 100, 0.1, work, sizeof work, vx, vy,
                                          MAXN, &count, &peel, &out),
                     CRPFB_E_NONFINITE_INPUT);
    assert_string_equal(crpfb_status_str(CRPFB_E_HULL_PFA), "CRPFB_E_HULL_PFA");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_square),     cmocka_unit_test(test_peel_order),
        cmocka_unit_test(test_rings),      cmocka_unit_test(test_collinear),
        cmocka_unit_test(test_refusals),   cmocka_unit_test(test_repeated_points),
        cmocka_unit_test(test_random_against_reference),
        cmocka_unit_test(test_calibrate),
    };
    alarm(30); /* a peel that loops fails the run instead of hanging it */
    return cmocka_run_group_tests(tests, NULL, NULL);
}
