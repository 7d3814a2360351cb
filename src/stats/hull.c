/*
 * hull.c - convex-hull H0 region by greedy area peeling (crpfb_hull.h).
 *
 * Points are sorted once by (x, y); every hull is Andrew's monotone chain
 * over a sorted subset (collinear points are not vertices). The first R + 1
 * convex layers are the candidates. Removing hull vertex v, with neighbours
 * u and x, only changes the hull inside the triangle u-v-x: the new chain is
 * the hull of u, x and the points left inside that triangle, so the area
 * lost is area(u, v, x) - area(that hull). Every vertex keeps its loss; a
 * removal changes only the losses of u, x and the new chain between them.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb_hull.h"

typedef struct pt {
    double x, y;
} pt;

enum { ALIVE = 0, VERTEX = 1, GONE = 2 };

/* The work buffer; arrays are n long, stk n + 2. Candidates are addressed by
 * their position in cand (sorted order). */
typedef struct hull_work {
    pt *p;                 /* the points, sorted */
    double *loss;          /* area lost by removing candidate vertex i */
    uint32_t *cand;        /* candidate position -> point */
    uint32_t *next, *prev; /* the hull as a counter-clockwise ring of candidates */
    uint32_t *ids, *pos;   /* a subset: its points and their candidate positions */
    uint32_t *stk;         /* hull of a subset: positions into ids */
    unsigned char *state;  /* ALIVE, VERTEX, GONE */
    uint32_t m;            /* candidates */
} hull_work;

size_t crpfb_hull_work_bytes(size_t n)
{
    if (n > (SIZE_MAX - 64) / 64)
        return 0;
    /* 16 (point) + 8 (loss) + 4 x 6 (index arrays) + 1 (state), + stack tail and alignment */
    return 49 * n + 64;
}

size_t crpfb_hull_peel_count(size_t n, double pfa)
{
    if (!(pfa >= 0.0 && pfa < 1.0))
        return 0;
    return (size_t)(pfa * (double)n);
}

static void carve(void *work, size_t n, hull_work *w)
{
    unsigned char *b = (unsigned char *)work;
    b += (8u - ((uintptr_t)b & 7u)) & 7u;
    w->p = (pt *)(void *)b;
    w->loss = (double *)(void *)(b + 16 * n);
    w->cand = (uint32_t *)(void *)(b + 24 * n);
    w->next = w->cand + n;
    w->prev = w->next + n;
    w->ids = w->prev + n;
    w->pos = w->ids + n;
    w->stk = w->pos + n;
    w->state = (unsigned char *)(w->stk + n + 2);
}

static int by_xy(const void *a, const void *b)
{
    const pt *p = (const pt *)a, *q = (const pt *)b;
    if (p->x != q->x)
        return p->x < q->x ? -1 : 1;
    if (p->y != q->y)
        return p->y < q->y ? -1 : 1;
    return 0;
}

/* > 0 when a, b, c turn counter-clockwise (twice the signed area). */
static double cross(pt a, pt b, pt c)
{
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

static int same(pt a, pt b)
{
    return a.x == b.x && a.y == b.y;
}

/* Hull of p[ids[0..k)], ids in sorted order: positions into ids,
 * counter-clockwise from the first, into out; returns the vertex count.
 * Of equal points only the first (adjacent, being sorted) can be a vertex. */
static uint32_t chain(const pt *p, const uint32_t *ids, uint32_t k, uint32_t *out)
{
    uint32_t h = 0, t, i, last = 0;
    if (k < 2) {
        out[0] = 0;
        return k;
    }
    for (i = 0; i < k; i++) {
        if (i > 0 && same(p[ids[i]], p[ids[i - 1]]))
            continue;
        while (h >= 2 && cross(p[ids[out[h - 2]]], p[ids[out[h - 1]]], p[ids[i]]) <= 0)
            h--;
        out[h++] = i;
        last = i;
    }
    if (last == 0) /* one point, repeated */
        return 1;
    for (t = h + 1, i = last; i-- > 0;) {
        if (i > 0 && same(p[ids[i]], p[ids[i - 1]]))
            continue;
        while (h >= t && cross(p[ids[out[h - 2]]], p[ids[out[h - 1]]], p[ids[i]]) <= 0)
            h--;
        out[h++] = i;
    }
    return h - 1; /* the last repeats the first */
}

/* The first `layers` convex layers of the n sorted points become the candidates. */
static void onion(hull_work *w, uint32_t n, size_t layers)
{
    uint32_t i, k, h;
    size_t l;
    memset(w->state, ALIVE, n);
    for (l = 0; l < layers; l++) {
        for (i = k = 0; i < n; i++)
            if (w->state[i] == ALIVE)
                w->ids[k++] = i;
        if (k == 0)
            break;
        h = chain(w->p, w->ids, k, w->stk);
        if (h < 3) /* the rest is collinear: all of it lies on this layer */
            for (i = 0; i < k; i++)
                w->state[w->ids[i]] = VERTEX;
        for (i = 0; i < h; i++)
            w->state[w->ids[w->stk[i]]] = VERTEX;
    }
    for (i = w->m = 0; i < n; i++)
        if (w->state[i] == VERTEX)
            w->cand[w->m++] = i;
    memset(w->state, ALIVE, w->m);
}

static pt cpt(const hull_work *w, uint32_t c)
{
    return w->p[w->cand[c]];
}

/* Hull of the candidates u, x and those ALIVE inside the closed triangle
 * u-v-x, in sorted order, into ids/pos; its hull into stk. Returns the hull's
 * vertex count; *area its area. Copies of u and x are left out so that u and
 * x themselves are the hull's vertices there. */
static uint32_t triangle_hull(hull_work *w, uint32_t u, uint32_t v, uint32_t x, double *area)
{
    const pt a = cpt(w, u), b = cpt(w, v), c = cpt(w, x);
    double xmin = a.x < b.x ? a.x : b.x, xmax = a.x > b.x ? a.x : b.x;
    uint32_t lo = 0, hi = w->m, i, k = 0, h;
    xmin = c.x < xmin ? c.x : xmin;
    xmax = c.x > xmax ? c.x : xmax;
    while (lo < hi) { /* first candidate with x >= xmin */
        uint32_t mid = lo + (hi - lo) / 2;
        if (cpt(w, mid).x < xmin)
            lo = mid + 1;
        else
            hi = mid;
    }
    for (i = lo; i < w->m && cpt(w, i).x <= xmax; i++) {
        pt q = cpt(w, i);
        if (i == u || i == x ||
            (w->state[i] == ALIVE && !same(q, a) && !same(q, c) && cross(a, b, q) >= 0 &&
             cross(b, c, q) >= 0 && cross(c, a, q) >= 0)) {
            w->pos[k] = i;
            w->ids[k++] = w->cand[i];
        }
    }
    h = chain(w->p, w->ids, k, w->stk);
    *area = 0;
    if (h >= 3)
        for (i = 0; i < h; i++) {
            pt s = w->p[w->ids[w->stk[i]]], e = w->p[w->ids[w->stk[(i + 1) % h]]];
            *area += 0.5 * (s.x * e.y - e.x * s.y);
        }
    return h;
}

static double loss_of(hull_work *w, uint32_t v)
{
    double small;
    (void)triangle_hull(w, w->prev[v], v, w->next[v], &small);
    return 0.5 * cross(cpt(w, w->prev[v]), cpt(w, v), cpt(w, w->next[v])) - small;
}

/* Ring vertex a when it no longer turns (the new chain left it on a straight
 * edge): it stays a point, not a vertex. Returns 1 when dropped. */
static int straighten(hull_work *w, uint32_t a)
{
    const uint32_t u = w->prev[a], x = w->next[a];
    if (cross(cpt(w, u), cpt(w, a), cpt(w, x)) > 0)
        return 0;
    w->state[a] = ALIVE;
    w->next[u] = x;
    w->prev[x] = u;
    return 1;
}

/* Remove vertex v of a ring of h >= 3, link the new chain from u to x and
 * refresh the losses that changed; returns the new vertex count, or 0 when
 * the chain does not run from u to x (rounding on nearly collinear points):
 * the caller then rebuilds the ring from scratch. */
static uint32_t remove_vertex(hull_work *w, uint32_t v, uint32_t h)
{
    uint32_t u = w->prev[v], x = w->next[v];
    double small;
    uint32_t k = triangle_hull(w, u, v, x, &small), s, i, a, steps;
    w->state[v] = GONE;
    for (s = 0; s < k && w->pos[w->stk[s]] != u; s++)
        ;
    for (i = 0; i < k && s < k; i++) /* the chain must reach x */
        if (w->pos[w->stk[(s + i) % k]] == x)
            break;
    if (s == k || i == k)
        return 0;
    h = h - 1 + (i - 1);
    for (i = 0; i < k; i++) { /* counter-clockwise from u to x */
        uint32_t b;
        a = w->pos[w->stk[(s + i) % k]];
        b = w->pos[w->stk[(s + i + 1) % k]];
        w->state[b] = VERTEX;
        w->next[a] = b;
        w->prev[b] = a;
        if (b == x)
            break;
    }
    if (h < 3)
        return h;
    if (straighten(w, u)) {
        u = w->prev[u];
        h--;
    }
    if (h >= 3 && straighten(w, x)) {
        x = w->next[x];
        h--;
    }
    if (h < 3)
        return h;
    for (a = u, steps = 0; steps <= h; a = w->next[a], steps++) {
        w->loss[a] = loss_of(w, a);
        if (a == x)
            break;
    }
    return steps <= h ? h : 0;
}

/* Hull of the candidates not GONE as the ring; every vertex's loss. */
static uint32_t rebuild(hull_work *w)
{
    uint32_t i, k, h;
    for (i = k = 0; i < w->m; i++)
        if (w->state[i] != GONE) {
            w->state[i] = ALIVE;
            w->pos[k] = i;
            w->ids[k++] = w->cand[i];
        }
    h = chain(w->p, w->ids, k, w->stk);
    for (i = 0; i < h; i++) /* stk to candidate positions, in place */
        w->stk[i] = w->pos[w->stk[i]];
    for (i = 0; i < h; i++) {
        uint32_t v = w->stk[i];
        w->state[v] = VERTEX;
        w->next[v] = w->stk[(i + 1) % h];
        w->prev[v] = w->stk[(i + h - 1) % h];
    }
    if (h >= 3)
        for (i = 0; i < w->m; i++)
            if (w->state[i] == VERTEX)
                w->loss[i] = loss_of(w, i);
    return h;
}

static uint32_t first_vertex(const hull_work *w)
{
    uint32_t v = 0;
    while (w->state[v] != VERTEX)
        v++;
    return v;
}

crpfb_status crpfb_hull_learn(const double *x, const double *y, size_t n, size_t peel,
                              void *work, size_t work_bytes, double *vx, double *vy,
                              size_t cap, size_t *count)
{
    hull_work w;
    size_t i, r, need = crpfb_hull_work_bytes(n);
    uint32_t h, v;
    if (x == NULL || y == NULL || work == NULL || vx == NULL || vy == NULL || count == NULL)
        return CRPFB_E_NULL;
    for (i = 0; i < n; i++)
        if (!(x[i] - x[i] == 0) || !(y[i] - y[i] == 0))
            return CRPFB_E_NONFINITE_INPUT;
    if (n < 3 || n > 0x7fffffffu || peel > n - 3)
        return CRPFB_E_ARGUMENT;
    if (need == 0 || work_bytes < need)
        return CRPFB_E_HULL_WORK_SMALL;
    carve(work, n, &w);
    for (i = 0; i < n; i++) {
        w.p[i].x = x[i];
        w.p[i].y = y[i];
    }
    qsort(w.p, n, sizeof(pt), by_xy);
    onion(&w, (uint32_t)n, peel + 1);
    h = rebuild(&w);
    for (r = 0; r < peel; r++) {
        uint32_t best = UINT32_MAX;
        if (h < 3) { /* collinear hull: no area to lose; drop its first vertex */
            w.state[first_vertex(&w)] = GONE;
            h = rebuild(&w);
            continue;
        }
        for (v = 0; v < w.m; v++) /* largest loss, lowest (x, y) on ties */
            if (w.state[v] == VERTEX && (best == UINT32_MAX || w.loss[v] > w.loss[best]))
                best = v;
        h = remove_vertex(&w, best, h);
        if (h == 0)
            h = rebuild(&w);
    }
    if (cap < h)
        return CRPFB_E_ARGUMENT;
    v = first_vertex(&w);
    for (i = 0; i < h; i++, v = w.next[v]) {
        vx[i] = cpt(&w, v).x;
        vy[i] = cpt(&w, v).y;
    }
    *count = h;
    return CRPFB_OK;
}

/* Held-out points outside the hull of x, y after `peel`: the hull into vx, vy. */
static crpfb_status outside_count(const double *x, const double *y, size_t n, const double *hx,
                                  const double *hy, size_t nh, size_t peel, void *work,
                                  size_t work_bytes, double *vx, double *vy, size_t cap,
                                  size_t *count, size_t *out)
{
    size_t i, k = 0;
    crpfb_status st = crpfb_hull_learn(x, y, n, peel, work, work_bytes, vx, vy, cap, count);
    if (st != CRPFB_OK)
        return st;
    for (i = 0; i < nh; i++)
        k += (size_t)crpfb_hull_outside(vx, vy, *count, hx[i], hy[i]);
    *out = k;
    return CRPFB_OK;
}

crpfb_status crpfb_hull_calibrate(const double *x, const double *y, size_t n, const double *hx,
                                  const double *hy, size_t nh, double pfa, void *work,
                                  size_t work_bytes, double *vx, double *vy, size_t cap,
                                  size_t *count, size_t *peel, size_t *held_out)
{
    /* The greedy hulls are nested (each is the hull of a subset of the last),
     * so the held-out count grows with the depth: search for the deepest
     * depth lo whose count is <= pfa nh, doubling then bisecting. */
    size_t lo, hi, i, k, klo, khi = 0, c = 0;
    const size_t top = n >= 3 ? n - 3 : 0;
    double limit;
    crpfb_status st;
    if (x == NULL || y == NULL || hx == NULL || hy == NULL || work == NULL || vx == NULL ||
        vy == NULL || count == NULL || peel == NULL || held_out == NULL)
        return CRPFB_E_NULL;
    if (!(pfa > 0.0 && pfa < 1.0))
        return CRPFB_E_PFA;
    for (i = 0; i < nh; i++)
        if (!(hx[i] - hx[i] == 0) || !(hy[i] - hy[i] == 0))
            return CRPFB_E_NONFINITE_INPUT;
    if (nh == 0 || pfa * (double)nh < 1.0) /* no held-out point may leave: no rate to meet */
        return CRPFB_E_ARGUMENT;
    limit = pfa * (double)nh;
    st = outside_count(x, y, n, hx, hy, nh, 0, work, work_bytes, vx, vy, cap, &c, &klo);
    if (st != CRPFB_OK)
        return st;
    if ((double)klo > limit)
        return CRPFB_E_HULL_PFA;
    lo = 0;
    hi = top + 1; /* count(hi) > limit, or hi past the last depth */
    for (k = crpfb_hull_peel_count(n, pfa) + 1; k <= top; k *= 2) {
        st = outside_count(x, y, n, hx, hy, nh, k, work, work_bytes, vx, vy, cap, &c, &i);
        if (st != CRPFB_OK)
            return st;
        if ((double)i > limit) {
            hi = k;
            khi = i;
            break;
        }
        lo = k;
        klo = i;
    }
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        st = outside_count(x, y, n, hx, hy, nh, mid, work, work_bytes, vx, vy, cap, &c, &i);
        if (st != CRPFB_OK)
            return st;
        if ((double)i > limit) {
            hi = mid;
            khi = i;
        } else {
            lo = mid;
            klo = i;
        }
    }
    /* the nearer of the two depths around the rate (the shallower on a tie) */
    if (hi <= top && (double)khi - limit < limit - (double)klo) {
        lo = hi;
        klo = khi;
    }
    st = outside_count(x, y, n, hx, hy, nh, lo, work, work_bytes, vx, vy, cap, &c, &i);
    if (st != CRPFB_OK)
        return st;
    *count = c;
    *peel = lo;
    *held_out = klo;
    return CRPFB_OK;
}

/* 1 when q lies to the right of a -> b by more than the rounding of the
 * cross product itself (a relative 1e-12 of its terms): points the chain
 * took as on an edge, nearly collinear ones, stay inside. */
static int right_of(pt a, pt b, pt q)
{
    const double l = (b.x - a.x) * (q.y - a.y), r = (b.y - a.y) * (q.x - a.x);
    return l - r < -1e-12 * (fabs(l) + fabs(r));
}

int crpfb_hull_outside(const double *vx, const double *vy, size_t count, double px, double py)
{
    size_t i;
    pt q;
    q.x = px;
    q.y = py;
    if (vx == NULL || vy == NULL || count == 0 || !(px - px == 0) || !(py - py == 0))
        return 1;
    if (count < 3) { /* a point or a segment: inside only on it */
        pt a, b;
        a.x = vx[0];
        a.y = vy[0];
        b.x = vx[count - 1];
        b.y = vy[count - 1];
        if (right_of(a, b, q) || right_of(b, a, q))
            return 1;
        return !((q.x - a.x) * (q.x - b.x) <= 0 && (q.y - a.y) * (q.y - b.y) <= 0);
    }
    for (i = 0; i < count; i++) {
        pt a, b;
        a.x = vx[i];
        a.y = vy[i];
        b.x = vx[(i + 1) % count];
        b.y = vy[(i + 1) % count];
        if (right_of(a, b, q))
            return 1;
    }
    return 0;
}

double crpfb_hull_area(const double *vx, const double *vy, size_t count)
{
    double a = 0;
    size_t i;
    if (vx == NULL || vy == NULL)
        return 0;
    for (i = 0; i < count; i++) {
        size_t j = (i + 1) % count;
        a += vx[i] * vy[j] - vx[j] * vy[i];
    }
    return 0.5 * a;
}
