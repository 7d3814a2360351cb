/*
 * offset_body.h - the follow-up's offset sums over one chirp row pair
 * (algo/followup_search.c). Included once by each kernels_<isa>.c.
 *
 * With chirp == NULL (row j = 0) the row is y itself: out[0..1] = the sums
 * of yr, yi, and for i = 1..nf out[4 + 8 (i-1) + 0..3] = the sums of
 * yr c_i, yi s_i, yi c_i, yr s_i (c_i, s_i = freq + 2 (i-1) Lp, + Lp).
 * Otherwise the rows +j (y e^{-j theta}) and -j (y e^{+j theta}), theta's
 * cos and sin at chirp and chirp + Lp, go to rows[0..4 Lp) (re+, im+, re-,
 * im-), and out[0..3] = their plain sums, out[4 + 8 (i-1) + 0..3] the four
 * sums of row +j and [4..7] of row -j. Lp is a multiple of 16.
 */
#ifndef CRPFB_OFFSET_BODY_H
#define CRPFB_OFFSET_BODY_H

#include <string.h>

#include "kernels/kernels.h"

#if CRPFB__ISA_VECTOR_BYTES > 0 && !defined(CRPFB_DOUBLE) /* (the double build: the plain loops) */
/* Eight lanes on every instruction set (the compiler splits them into its
 * registers), so that the eight sums of a call reduce by a fixed tree of
 * shuffles: three levels of pairwise adds instead of 8 x 7 scalar adds. */
#define CRPFB__OW 8
typedef crpfb_real crpfb__ovec __attribute__((vector_size(CRPFB__OW * sizeof(crpfb_real))));
/* two vectors' lanes picked by index (0..7 from a, 8..15 from b) */
#if defined(__clang__)
#define CRPFB__OSHUF(a, b, i0, i1, i2, i3, i4, i5, i6, i7) \
    __builtin_shufflevector((a), (b), i0, i1, i2, i3, i4, i5, i6, i7)
#else
typedef int32_t crpfb__omask __attribute__((vector_size(CRPFB__OW * sizeof(int32_t))));
#define CRPFB__OSHUF(a, b, i0, i1, i2, i3, i4, i5, i6, i7) \
    __builtin_shuffle((a), (b), ((crpfb__omask){i0, i1, i2, i3, i4, i5, i6, i7}))
#endif
#define CRPFB__OLD(v, p) memcpy(&(v), (p), sizeof(v))
/* lanes 2l and 2l+1 of (a, b) interleaved pairwise: [a0+a1, b0+b1, a2+a3, ...] */
#define CRPFB__OPAIR(a, b)                                                               \
    (CRPFB__OSHUF(a, b, 0, 8, 2, 10, 4, 12, 6, 14) + CRPFB__OSHUF(a, b, 1, 9, 3, 11, 5, 13, 7, 15))
#define CRPFB__OQUAD(a, b)                                                               \
    (CRPFB__OSHUF(a, b, 0, 1, 8, 9, 4, 5, 12, 13) + CRPFB__OSHUF(a, b, 2, 3, 10, 11, 6, 7, 14, 15))
#define CRPFB__OHALF(a, b)                                                               \
    (CRPFB__OSHUF(a, b, 0, 1, 2, 3, 8, 9, 10, 11) + CRPFB__OSHUF(a, b, 4, 5, 6, 7, 12, 13, 14, 15))
/* out[0..7] = the lane sums of v0..v7 */
#define CRPFB__OSUM8(out, v0, v1, v2, v3, v4, v5, v6, v7)                                \
    do {                                                                                 \
        const crpfb__ovec p01_ = CRPFB__OPAIR(v0, v1), p23_ = CRPFB__OPAIR(v2, v3);      \
        const crpfb__ovec p45_ = CRPFB__OPAIR(v4, v5), p67_ = CRPFB__OPAIR(v6, v7);      \
        const crpfb__ovec q_ = CRPFB__OQUAD(p01_, p23_), r_ = CRPFB__OQUAD(p45_, p67_);  \
        const crpfb__ovec t_ = CRPFB__OHALF(q_, r_);                                     \
        memcpy((out), &t_, sizeof t_);                                                   \
    } while (0)

static void offset_sums2(const crpfb_real *ar, const crpfb_real *ai, const crpfb_real *br,
                         const crpfb_real *bi, const crpfb_real *c, const crpfb_real *s,
                         uint32_t Lp, int two, crpfb_real *out)
{
    crpfb__ovec a0 = {0}, a1 = {0}, a2 = {0}, a3 = {0}, b0 = {0}, b1 = {0}, b2 = {0}, b3 = {0};
    uint32_t n;
    if (two) {
        for (n = 0; n < Lp; n += CRPFB__OW) {
            crpfb__ovec cv, sv, xr, xi, yr, yi;
            CRPFB__OLD(cv, c + n);
            CRPFB__OLD(sv, s + n);
            CRPFB__OLD(xr, ar + n);
            CRPFB__OLD(xi, ai + n);
            CRPFB__OLD(yr, br + n);
            CRPFB__OLD(yi, bi + n);
            a0 += xr * cv;
            a1 += xi * sv;
            a2 += xi * cv;
            a3 += xr * sv;
            b0 += yr * cv;
            b1 += yi * sv;
            b2 += yi * cv;
            b3 += yr * sv;
        }
    } else {
        for (n = 0; n < Lp; n += CRPFB__OW) {
            crpfb__ovec cv, sv, xr, xi;
            CRPFB__OLD(cv, c + n);
            CRPFB__OLD(sv, s + n);
            CRPFB__OLD(xr, ar + n);
            CRPFB__OLD(xi, ai + n);
            a0 += xr * cv;
            a1 += xi * sv;
            a2 += xi * cv;
            a3 += xr * sv;
        }
    }
    CRPFB__OSUM8(out, a0, a1, a2, a3, b0, b1, b2, b3);
}

static void offset_sums0(const crpfb_real *ar, const crpfb_real *ai, const crpfb_real *br,
                         const crpfb_real *bi, uint32_t Lp, crpfb_real *out)
{
    crpfb__ovec a0 = {0}, a1 = {0}, b0 = {0}, b1 = {0}, v;
    uint32_t n;
    for (n = 0; n < Lp; n += CRPFB__OW) {
        CRPFB__OLD(v, ar + n);
        a0 += v;
        CRPFB__OLD(v, ai + n);
        a1 += v;
        CRPFB__OLD(v, br + n);
        b0 += v;
        CRPFB__OLD(v, bi + n);
        b1 += v;
    }
    {
        const crpfb__ovec z0 = {0};
        crpfb_real t[8];
        CRPFB__OSUM8(t, a0, a1, b0, b1, z0, z0, z0, z0);
        memcpy(out, t, 4 * sizeof(crpfb_real));
    }
}

static void offset_rows(const crpfb_real *yr, const crpfb_real *yi, const crpfb_real *c,
                        const crpfb_real *s, uint32_t Lp, crpfb_real *rows)
{
    crpfb_real *pr = rows, *pi = rows + Lp, *mr = rows + 2 * (size_t)Lp, *mi = rows + 3 * (size_t)Lp;
    uint32_t n;
    for (n = 0; n < Lp; n += CRPFB__OW) {
        crpfb__ovec cv, sv, xr, xi, rc, is, ic, rs, v;
        CRPFB__OLD(cv, c + n);
        CRPFB__OLD(sv, s + n);
        CRPFB__OLD(xr, yr + n);
        CRPFB__OLD(xi, yi + n);
        rc = xr * cv;
        is = xi * sv;
        ic = xi * cv;
        rs = xr * sv;
        v = rc + is;
        memcpy(pr + n, &v, sizeof v);
        v = ic - rs;
        memcpy(pi + n, &v, sizeof v);
        v = rc - is;
        memcpy(mr + n, &v, sizeof v);
        v = ic + rs;
        memcpy(mi + n, &v, sizeof v);
    }
}

#else /* one sample at a time */

static void offset_sums2(const crpfb_real *ar, const crpfb_real *ai, const crpfb_real *br,
                         const crpfb_real *bi, const crpfb_real *c, const crpfb_real *s,
                         uint32_t Lp, int two, crpfb_real *out)
{
    uint32_t n;
    int k;
    for (k = 0; k < 8; k++)
        out[k] = 0;
    for (n = 0; n < Lp; n++) {
        out[0] += ar[n] * c[n];
        out[1] += ai[n] * s[n];
        out[2] += ai[n] * c[n];
        out[3] += ar[n] * s[n];
        if (two) {
            out[4] += br[n] * c[n];
            out[5] += bi[n] * s[n];
            out[6] += bi[n] * c[n];
            out[7] += br[n] * s[n];
        }
    }
}

static void offset_sums0(const crpfb_real *ar, const crpfb_real *ai, const crpfb_real *br,
                         const crpfb_real *bi, uint32_t Lp, crpfb_real *out)
{
    uint32_t n;
    out[0] = out[1] = out[2] = out[3] = 0;
    for (n = 0; n < Lp; n++) {
        out[0] += ar[n];
        out[1] += ai[n];
        out[2] += br[n];
        out[3] += bi[n];
    }
}

static void offset_rows(const crpfb_real *yr, const crpfb_real *yi, const crpfb_real *c,
                        const crpfb_real *s, uint32_t Lp, crpfb_real *rows)
{
    crpfb_real *pr = rows, *pi = rows + Lp, *mr = rows + 2 * (size_t)Lp, *mi = rows + 3 * (size_t)Lp;
    uint32_t n;
    for (n = 0; n < Lp; n++) {
        const crpfb_real rc = yr[n] * c[n], is = yi[n] * s[n], ic = yi[n] * c[n], rs = yr[n] * s[n];
        pr[n] = rc + is;
        pi[n] = ic - rs;
        mr[n] = rc - is;
        mi[n] = ic + rs;
    }
}
#endif

static void offset_sums(const crpfb_real *yr, const crpfb_real *yi, const crpfb_real *chirp,
                        const crpfb_real *freq, uint32_t nf, uint32_t Lp, crpfb_real *rows,
                        crpfb_real *out)
{
    const crpfb_real *ar = yr, *ai = yi, *br = yr, *bi = yi;
    const int two = chirp != NULL;
    uint32_t i;
    if (two) {
        offset_rows(yr, yi, chirp, chirp + Lp, Lp, rows);
        ar = rows;
        ai = rows + Lp;
        br = rows + 2 * (size_t)Lp;
        bi = rows + 3 * (size_t)Lp;
    }
    offset_sums0(ar, ai, br, bi, Lp, out);
    for (i = 0; i < nf; i++) {
        const crpfb_real *c = freq + (size_t)2 * i * Lp;
        offset_sums2(ar, ai, br, bi, c, c + Lp, Lp, two, out + 4 + 8 * (size_t)i);
    }
}

/*
 * y = z e (i), i < n, the phasor e of four interleaved chains (sample
 * 4m + r on chain r) advanced by products, y planar (the real parts, then
 * from y + n the imaginary parts; z interleaved): st holds, for levels l = 0..4
 * (e, then its stride-4 differences' phasors), the real parts of the four
 * chains then their imaginary parts (st[8 l + r], st[8 l + 4 + r]).
 */
#if CRPFB__ISA_VECTOR_BYTES > 0
typedef double crpfb__dvec4 __attribute__((vector_size(4 * sizeof(double))));
/* four lanes of two float vectors picked by index (0..3 from a, 4..7 from b) */
#if defined(__clang__)
#define CRPFB__FSHUF4(a, b, i0, i1, i2, i3) __builtin_shufflevector((a), (b), i0, i1, i2, i3)
#else
typedef int32_t crpfb__fmask4 __attribute__((vector_size(4 * sizeof(int32_t))));
#define CRPFB__FSHUF4(a, b, i0, i1, i2, i3) __builtin_shuffle((a), (b), ((crpfb__fmask4){i0, i1, i2, i3}))
#endif

static void chain_rotate(const crpfb_real *z, uint32_t n, const double *st, crpfb_real *y)
{
    crpfb__dvec4 r[5], q[5], t;
    double co[4], sn[4];
    uint32_t m;
    int l, k;
    for (l = 0; l < 5; l++) {
        memcpy(&r[l], st + 8 * l, sizeof r[l]);
        memcpy(&q[l], st + 8 * l + 4, sizeof q[l]);
    }
#ifndef CRPFB_DOUBLE
    /* whole steps of four samples in vectors: the four chains' phasors
     * rounded to float, the samples' real and imaginary parts picked from
     * two vectors of interleaved samples */
    for (m = 0; m + 4 <= n; m += 4) {
        typedef float crpfb__fvec4 __attribute__((vector_size(4 * sizeof(float))));
        crpfb__fvec4 a, b, zr, zi, c, s, v;
        memcpy(&a, z + 2 * m, sizeof a);
        memcpy(&b, z + 2 * m + 4, sizeof b);
        zr = CRPFB__FSHUF4(a, b, 0, 2, 4, 6);
        zi = CRPFB__FSHUF4(a, b, 1, 3, 5, 7);
        c = __builtin_convertvector(r[0], crpfb__fvec4);
        s = -__builtin_convertvector(q[0], crpfb__fvec4);
        v = zr * c + zi * s;
        memcpy(y + m, &v, sizeof v);
        v = zi * c - zr * s;
        memcpy(y + n + m, &v, sizeof v);
        for (l = 0; l < 4; l++) {
            t = r[l] * r[l + 1] - q[l] * q[l + 1];
            q[l] = r[l] * q[l + 1] + q[l] * r[l + 1];
            r[l] = t;
        }
    }
#else
    m = 0;
#endif
    for (; m < n; m += 4) { /* the last samples (all of them in the double build) */
        memcpy(co, &r[0], sizeof co);
        memcpy(sn, &q[0], sizeof sn);
        for (k = 0; k < 4 && m + (uint32_t)k < n; k++) {
            const uint32_t i = m + (uint32_t)k;
            const crpfb_real zr = z[2 * i], zi = z[2 * i + 1];
            const crpfb_real c = (crpfb_real)co[k], s = (crpfb_real)-sn[k];
            y[i] = zr * c + zi * s;
            y[n + i] = zi * c - zr * s;
        }
        for (l = 0; l < 4; l++) {
            t = r[l] * r[l + 1] - q[l] * q[l + 1];
            q[l] = r[l] * q[l + 1] + q[l] * r[l + 1];
            r[l] = t;
        }
    }
}
#else
static void chain_rotate(const crpfb_real *z, uint32_t n, const double *st, crpfb_real *y)
{
    double r[5][4], q[5][4], t;
    uint32_t m;
    int l, k;
    for (l = 0; l < 5; l++)
        for (k = 0; k < 4; k++) {
            r[l][k] = st[8 * l + k];
            q[l][k] = st[8 * l + 4 + k];
        }
    for (m = 0; m < n; m += 4)
        for (k = 0; k < 4; k++) {
            const uint32_t i = m + (uint32_t)k;
            if (i < n) {
                const crpfb_real zr = z[2 * i], zi = z[2 * i + 1];
                const crpfb_real c = (crpfb_real)r[0][k], s = (crpfb_real)-q[0][k];
                y[i] = zr * c + zi * s;
                y[n + i] = zi * c - zr * s;
            }
            for (l = 0; l < 4; l++) {
                t = r[l][k] * r[l + 1][k] - q[l][k] * q[l + 1][k];
                q[l][k] = r[l][k] * q[l + 1][k] + q[l][k] * r[l + 1][k];
                r[l][k] = t;
            }
        }
}
#endif

#endif /* CRPFB_OFFSET_BODY_H */
