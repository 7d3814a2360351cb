/*
 * crpfb_hull.h - the FB-CRPF's H0 region: a convex hull of noise-only
 * feature points (Psi, TV) at a given false-alarm rate (docs/baselines.md §1).
 *
 * Learning peels R = floor(pfa n) points greedily, each time the hull vertex
 * whose removal shrinks the hull's area the most, and returns the hull of
 * the rest (counter-clockwise). Only points of the first R + 1 convex layers
 * can ever become vertices, so the peeling runs on those (exact). The areas
 * scale alike when an axis is rescaled, so the features need no
 * normalisation. A test point strictly outside the hull is a detection.
 * R = floor(pfa n) is a nominal depth only: the realised rate is higher
 * (crpfb_hull_calibrate chooses the depth on held-out points instead).
 * Repeated points: one copy is a vertex, the others lie on it (removing a
 * copy loses no area); collinear boundary points are not vertices. Learning
 * always ends (every loop is bounded; a chain that rounding breaks is
 * rebuilt from scratch). The side tests are floating point: for points
 * collinear only up to rounding (a hull thinner than ~1e-12 of its length)
 * a training point may test outside; exact on points whose cross products
 * are exact (small integers, dyadic lattices) and in general position.
 *
 * Memory: the caller's work buffer of crpfb_hull_work_bytes(n) bytes (any
 * alignment) and the output vertex arrays; nothing is allocated.
 */
#ifndef CRPFB_HULL_H
#define CRPFB_HULL_H

#include "crpfb_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Work bytes for n points; 0 when n is so large the size overflows. */
size_t crpfb_hull_work_bytes(size_t n);

/* R = floor(pfa n) for pfa in [0, 1) (0 for a bad pfa). */
size_t crpfb_hull_peel_count(size_t n, double pfa);

/*
 * Hull of the n points (x[i], y[i]) after peeling `peel` of them. The
 * vertices go counter-clockwise (from the lowest-x, then lowest-y vertex)
 * into vx, vy of capacity cap; their number into *count.
 * Errors (nothing written): CRPFB_E_NULL; CRPFB_E_NONFINITE_INPUT (a NaN or
 * infinite coordinate); CRPFB_E_ARGUMENT (n < 3, peel > n - 3, or cap below
 * the number of vertices); CRPFB_E_HULL_WORK_SMALL.
 */
crpfb_status crpfb_hull_learn(const double *x, const double *y, size_t n, size_t peel,
                              void *work, size_t work_bytes, double *vx, double *vy,
                              size_t cap, size_t *count);

/*
 * The hull of the n training points whose peel depth is chosen on nh
 * held-out H0 points (hx[i], hy[i]) from the same distribution, so that the
 * realised false-alarm rate meets pfa. Peeling floor(pfa n) points does
 * not: the hull's own vertices already lie on its boundary, so a fresh H0
 * point leaves it more often than pfa (about 2.5-3.3x at pfa = 1e-3).
 * The hulls of growing depth are nested, so the held-out fraction outside
 * grows with the depth; the depth returned (*peel) is the one whose fraction
 * is nearest pfa, of the two around it (the shallower on a tie); *held_out
 * is its count of held-out points outside. The held-out points resolve the
 * rate to about 1/sqrt(pfa nh) relative: use nh >= 100 / pfa for ~10%.
 * Vertices, cap, count and work as crpfb_hull_learn (work for n points).
 * Errors: those of crpfb_hull_learn; CRPFB_E_PFA (pfa not in (0, 1));
 * CRPFB_E_NONFINITE_INPUT (a held-out coordinate); CRPFB_E_ARGUMENT also
 * when pfa nh < 1; CRPFB_E_HULL_PFA when even the unpeeled hull lets more
 * than pfa nh held-out points out (too few training points for this pfa:
 * a hull of n Gaussian-like points lets out ~ 2 sqrt(2 pi ln n) / n).
 */
crpfb_status crpfb_hull_calibrate(const double *x, const double *y, size_t n, const double *hx,
                                  const double *hy, size_t nh, double pfa, void *work,
                                  size_t work_bytes, double *vx, double *vy, size_t cap,
                                  size_t *count, size_t *peel, size_t *held_out);

/* 1 when (px, py) lies strictly outside the counter-clockwise polygon of
 * count vertices (or a coordinate is not finite), 0 inside or on it. "On"
 * allows the rounding of the side test (a relative 1e-12 of its terms), so
 * that nearly collinear training points the learning left off the boundary
 * are not outside. */
int crpfb_hull_outside(const double *vx, const double *vy, size_t count, double px, double py);

/* Area of the counter-clockwise polygon (shoelace). */
double crpfb_hull_area(const double *vx, const double *vy, size_t count);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_HULL_H */
