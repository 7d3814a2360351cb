/*
 * powermap_body.h - |<z, h(f, c)>|^2 over a grid of (c, f) for one
 * subinterval: one dechirp per chirp value, then a batch of small FFTs.
 * Included once by each kernels_<isa>.c (the compiler vectorises the lane
 * loops for that instruction set); the tables come from powermap.c.
 *
 * The zero-padded R L-point DFT of a length-L sequence splits into R
 * L-point DFTs of its residues, z_n d_n exp(-j 2 pi r n / (R L)), so nothing
 * is spent on the padding. All the FFTs of a batch (R residues x
 * CRPFB__PM_BATCH chirp values) share their butterflies: the data are stored
 * sample-major, lanes innermost, and every butterfly is a loop across the
 * lanes. Portable C: no intrinsics.
 */
#ifndef CRPFB_POWERMAP_BODY_H
#define CRPFB_POWERMAP_BODY_H

#include "kernels/powermap.h"
#include "math/mathx.h"

/* Phase in turns of c tau_n^2 / 2, wrapped. */
static crpfb_real pm_chirp_turns(crpfb_real half_ts2, uint32_t n, crpfb_real c)
{
    return crpfb__wrap_turns(c * (half_ts2 * (crpfb_real)n * (crpfb_real)n));
}

/* A radix-2 stage of size 2 (w = 1): (a, b) <- (a + b, a - b). */
static void butterfly1(crpfb_real *restrict ar, crpfb_real *restrict ai, crpfb_real *restrict br,
                       crpfb_real *restrict bi, size_t lanes)
{
    size_t l;
    for (l = 0; l < lanes; l++) {
        const crpfb_real tr = br[l], ti = bi[l];
        br[l] = ar[l] - tr;
        bi[l] = ai[l] - ti;
        ar[l] = ar[l] + tr;
        ai[l] = ai[l] + ti;
    }
}

/* Two radix-2 stages at once (sizes s/2 and s) on the rows x0..x3 =
 * g + k + {0, 1, 2, 3} s/4: W = exp(-j 2 pi k / (s/2)), V = exp(-j 2 pi k / s),
 * and the second pair's twiddle is -j V. Four loads and four stores for
 * two stages. */
static void butterfly4(crpfb_real *restrict r0, crpfb_real *restrict i0, crpfb_real *restrict r1,
                       crpfb_real *restrict i1, crpfb_real *restrict r2, crpfb_real *restrict i2,
                       crpfb_real *restrict r3, crpfb_real *restrict i3, crpfb_real wr,
                       crpfb_real wi, crpfb_real vr, crpfb_real vi, size_t lanes)
{
    size_t l;
    for (l = 0; l < lanes; l++) {
        const crpfb_real tr = r1[l] * wr - i1[l] * wi, ti = r1[l] * wi + i1[l] * wr;
        const crpfb_real ur = r3[l] * wr - i3[l] * wi, ui = r3[l] * wi + i3[l] * wr;
        const crpfb_real a0r = r0[l] + tr, a0i = i0[l] + ti, a1r = r0[l] - tr, a1i = i0[l] - ti;
        const crpfb_real a2r = r2[l] + ur, a2i = i2[l] + ui, a3r = r2[l] - ur, a3i = i2[l] - ui;
        const crpfb_real br = a2r * vr - a2i * vi, bi = a2r * vi + a2i * vr;
        /* (-j V) a3 = (V a3) rotated by -90 degrees: (im, -re) */
        const crpfb_real cr = a3r * vi + a3i * vr, ci = -(a3r * vr - a3i * vi);
        r0[l] = a0r + br;
        i0[l] = a0i + bi;
        r2[l] = a0r - br;
        i2[l] = a0i - bi;
        r1[l] = a1r + cr;
        i1[l] = a1i + ci;
        r3[l] = a1r - cr;
        i3[l] = a1i - ci;
    }
}

/* In-place DIT FFT (forward, exp(-j...)) of length L (a power of two) over
 * rows of `lanes` reals, input rows in bit-reversed order; tc, ts: cos, sin
 * of 2 pi k / L. Stages are fused in pairs (an odd one first, alone). */
static void fft_rows(crpfb_real *yr, crpfb_real *yi, uint32_t L, size_t lanes,
                     const crpfb_real *tc, const crpfb_real *ts)
{
    uint32_t half = 1, s, g, k, lg = 0;
    while ((1u << lg) < L)
        lg++;
    if (lg & 1u) {
        for (g = 0; g + 1 < L; g += 2)
            butterfly1(yr + g * lanes, yi + g * lanes, yr + (g + 1) * lanes,
                       yi + (g + 1) * lanes, lanes);
        half = 2;
    }
    for (s = half * 4; s <= L; s *= 4) { /* stages s/2 and s */
        const uint32_t q = s / 4, sw = L / (s / 2), sv = L / s;
        for (g = 0; g < L; g += s)
            for (k = 0; k < q; k++) {
                const size_t a = (size_t)(g + k) * lanes, d = (size_t)q * lanes;
                butterfly4(yr + a, yi + a, yr + a + d, yi + a + d, yr + a + 2 * d, yi + a + 2 * d,
                           yr + a + 3 * d, yi + a + 3 * d, tc[k * sw], -ts[k * sw], tc[k * sv],
                           -ts[k * sv], lanes);
            }
    }
}

/* Direct DFT of length L (any L): X[q] into xr, xi (lanes each), one q. */
static void dft_bin(const crpfb_real *restrict yr, const crpfb_real *restrict yi, uint32_t L,
                    size_t lanes, uint32_t q, const crpfb_real *tc, const crpfb_real *ts,
                    crpfb_real *restrict xr, crpfb_real *restrict xi)
{
    uint32_t n, e = 0;
    size_t l;
    for (l = 0; l < lanes; l++)
        xr[l] = xi[l] = 0;
    for (n = 0; n < L; n++) {
        const crpfb_real wr = tc[e], wi = -ts[e]; /* exp(-j 2 pi q n / L) */
        const crpfb_real *ar = yr + (size_t)n * lanes, *ai = yi + (size_t)n * lanes;
        for (l = 0; l < lanes; l++) {
            xr[l] += ar[l] * wr - ai[l] * wi;
            xi[l] += ar[l] * wi + ai[l] * wr;
        }
        e += q;
        if (e >= L)
            e %= L;
    }
}

/* e[n] = z_n exp(-j 2 pi j0 dc tau_n^2 / 2): the batch's first row */
static void dechirp(const crpfb_real *restrict z, uint32_t L, crpfb_real ts, crpfb_real c0,
                    crpfb_real *restrict er, crpfb_real *restrict ei)
{
    const crpfb_real half_ts2 = ts * ts * (crpfb_real)0.5;
    uint32_t n;
    for (n = 0; n < L; n++) {
        const crpfb_real zr = z[2 * n], zi = z[2 * n + 1];
        crpfb_real s, c;
        crpfb__sincos_turns(pm_chirp_turns(half_ts2, n, c0), &s, &c);
        er[n] = zr * c + zi * s;
        ei[n] = zi * c - zr * s;
    }
}

/* y[lane] = e * u[lane] across the lanes of one sample */
static void spread(crpfb_real er, crpfb_real ei, const crpfb_real *restrict ur,
                   const crpfb_real *restrict ui, size_t lanes, crpfb_real *restrict yr,
                   crpfb_real *restrict yi)
{
    size_t l;
    for (l = 0; l < lanes; l++) {
        yr[l] = er * ur[l] - ei * ui[l];
        yi[l] = er * ui[l] + ei * ur[l];
    }
}

/* |x|^2 / L across the lanes of one bin */
static void power(const crpfb_real *restrict xr, const crpfb_real *restrict xi, size_t lanes,
                  crpfb_real inv_L, crpfb_real *restrict out)
{
    size_t l;
    for (l = 0; l < lanes; l++)
        out[l] = (xr[l] * xr[l] + xi[l] * xi[l]) * inv_L;
}

#if CRPFB_WITH_CMSIS_FFT
/* One chirp row with arm_cfft_f32 (CRPFB_WITH_CMSIS_FFT == L): residue r's
 * sequence interleaved in y + 2 L r, one in-place transform per residue
 * without the bit-reversal pass; bin q read from entry g[q]. */
static void pm_row_cmsis(const crpfb_real *restrict er, const crpfb_real *restrict ei, uint32_t L,
                         uint32_t R, const crpfb_real *restrict ur, const crpfb_real *restrict ui,
                         const uint32_t *restrict g, crpfb_real inv_L,
                         const arm_cfft_instance_f32 *S, crpfb_real *restrict y,
                         crpfb_real *restrict out)
{
    uint32_t n, r, q;
    for (n = 0; n < L; n++)
        for (r = 0; r < R; r++) {
            const size_t l = (size_t)n * R + r, at = 2 * ((size_t)r * L + n);
            y[at] = er[n] * ur[l] - ei[n] * ui[l];
            y[at + 1] = er[n] * ui[l] + ei[n] * ur[l];
        }
    for (r = 0; r < R; r++)
        arm_cfft_f32(S, y + (size_t)2 * L * r, 0, 0);
    for (q = 0; q < L; q++)
        for (r = 0; r < R; r++) {
            const crpfb_real *x = y + 2 * ((size_t)r * L + g[q]);
            out[(size_t)q * R + r] = (x[0] * x[0] + x[1] * x[1]) * inv_L;
        }
}
#endif

static void powermap(const crpfb_real *z, uint32_t L, uint32_t R, crpfb_real ts, crpfb_real dc,
                     int32_t j0, uint32_t rows, const crpfb_real *tab, crpfb_real *map,
                     crpfb_real *work)
{
    const size_t lanes = (size_t)R * CRPFB__PM_BATCH;
    const uint32_t nf = R * L;
    const crpfb_real inv_L = (crpfb_real)1 / (crpfb_real)L;
    const int pow2 = crpfb__is_pow2(L);
    const crpfb_real *ur = tab, *ui = ur + (size_t)L * lanes, *tc = ui + (size_t)L * lanes;
    const crpfb_real *tsn = tc + L;
    const uint32_t *perm = (const uint32_t *)(const void *)(tsn + L);
    crpfb_real *yr = work, *yi = yr + (size_t)L * lanes;
    crpfb_real *xr = yi + (size_t)L * lanes, *xi = xr + lanes, *er = xi + lanes, *ei = er + L;
    uint32_t n, q, row;
#if CRPFB_WITH_CMSIS_FFT
    CRPFB__PM_CMSIS_INSTANCE(cfft);
#endif

    for (row = 0; row < rows; row += CRPFB__PM_BATCH) {
        crpfb_real *out = map + (size_t)row * nf;
        dechirp(z, L, ts, (crpfb_real)(j0 + (int32_t)row) * dc, er, ei);
#if CRPFB_WITH_CMSIS_FFT
        if (L == CRPFB_WITH_CMSIS_FFT) {
            pm_row_cmsis(er, ei, L, R, ur, ui, perm, inv_L, cfft, yr, out);
            continue;
        }
#endif
        for (n = 0; n < L; n++) {
            const size_t at = (size_t)perm[n] * lanes;
            spread(er[n], ei[n], ur + (size_t)n * lanes, ui + (size_t)n * lanes, lanes, yr + at,
                   yi + at);
        }
        if (pow2) {
            fft_rows(yr, yi, L, lanes, tc, tsn);
            power(yr, yi, (size_t)L * lanes, inv_L, out);
        } else {
            for (q = 0; q < L; q++) { /* one bin at a time */
                dft_bin(yr, yi, L, lanes, q, tc, tsn, xr, xi);
                power(xr, xi, lanes, inv_L, out + (size_t)q * lanes);
            }
        }
    }
}

/* Every filter's look-up in the map (a gather where the ISA has one). */
static void map_costs(const uint32_t *restrict idx, size_t M, const crpfb_real *restrict map,
                      crpfb_real E, crpfb_real *restrict cost)
{
    size_t j;
    for (j = 0; j < M; j++)
        cost[j] += E - map[idx[j]];
}

#endif /* CRPFB_POWERMAP_BODY_H */
