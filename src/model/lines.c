/*
 * lines.c - the stationary lines of a background, for the whitening stage
 * (whiten.c; docs/whiten.md).
 *
 * A prediction-error filter of order p notches a line over about fs / p
 * (64 Hz for p = 8 at 512 Hz): a chirp whose IF stays near the line's
 * frequency for a while loses much of its power in that notch. A line known
 * to a fraction of a bin is removed instead by subtracting its least-squares
 * fit from each window: a notch one bin (1 / window) wide, through which a
 * chirp sweeps quickly. A line is found where the background's own PEF
 * notches (|A(w)|^2 below LINE_DEPTH), placed at the window's periodogram
 * peak near there (a half-bin grid, then golden-section search), and kept
 * when the periodogram there is LINE_RATIO times its mean 3 to 6 bins away
 * (a colour's spectrum is smooth on that scale, a line's is not).
 */
#include <math.h>

#include "core/descriptor.h"
#include "model/model.h"

#define LINE_DEPTH 0.25 /* |A(w)|^2 of a candidate: a notch of 6 dB or more */
#define LINE_RATIO 100.0 /* lines from about -7 dB under white noise (512-sample window);
                           below that, and pink noise's peaks near 0 Hz, the PEF's */
#define GRID_PER_ORDER 32u
#define GOLDEN_STEPS 40
#define TWO_PI 6.283185307179586

/* |sum_k z[k] e^{-j w k}|^2 / n (the phasor re-anchored every 64 samples) */
double crpfb__periodogram(const crpfb_real *z, size_t n, double w)
{
    const double cr = cos(w), ci = -sin(w);
    double pr = 1.0, pi = 0.0, sr = 0.0, si = 0.0;
    size_t k;
    for (k = 0; k < n; k++) {
        const double zr = (double)z[2 * k], zi = (double)z[2 * k + 1];
        double t;
        if ((k & 63u) == 0) {
            pr = cos(w * (double)k);
            pi = -sin(w * (double)k);
        }
        sr += zr * pr - zi * pi;
        si += zr * pi + zi * pr;
        t = pr * cr - pi * ci;
        pi = pr * ci + pi * cr;
        pr = t;
    }
    return (sr * sr + si * si) / (double)n;
}

/* |A(e^{jw})|^2 of a[0..order] (complex) */
static double response(const double *a, uint32_t order, double w)
{
    double re = 0.0, im = 0.0;
    uint32_t j;
    for (j = 0; j <= order; j++) { /* a_j e^{-j w j} */
        const double c = cos(w * (double)j), s = -sin(w * (double)j);
        re += a[2 * j] * c - a[2 * j + 1] * s;
        im += a[2 * j] * s + a[2 * j + 1] * c;
    }
    return re * re + im * im;
}

/* The periodogram's peak near w0: a half-bin grid over +-half, then golden
 * section over the best grid point's half-bin neighbourhood. */
static double peak_near(const crpfb_real *z, size_t n, double w0, double half)
{
    const double step = TWO_PI / (2.0 * (double)n);
    const long steps = (long)(half / step);
    double best = w0, best_i = -1.0, lo, hi, x1, x2, f1, f2;
    const double g = 0.6180339887498949;
    long s;
    int it;
    for (s = -steps; s <= steps; s++) {
        const double w = w0 + (double)s * step, v = crpfb__periodogram(z, n, w);
        if (v > best_i) {
            best_i = v;
            best = w;
        }
    }
    lo = best - step;
    hi = best + step;
    x1 = hi - g * (hi - lo);
    x2 = lo + g * (hi - lo);
    f1 = crpfb__periodogram(z, n, x1);
    f2 = crpfb__periodogram(z, n, x2);
    for (it = 0; it < GOLDEN_STEPS; it++) {
        if (f1 > f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = crpfb__periodogram(z, n, x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = crpfb__periodogram(z, n, x2);
        }
    }
    return 0.5 * (lo + hi);
}

/* w reduced to [-pi, pi) */
static double wrap(double w)
{
    return w - TWO_PI * floor((w + 0.5 * TWO_PI) / TWO_PI);
}

uint32_t crpfb__lines_find(const crpfb_real *z, size_t n, const double *a, uint32_t order,
                           double *w, uint32_t max)
{
    const uint32_t G = GRID_PER_ORDER * (order > 2 ? order : 2);
    const double bin = TWO_PI / (double)n;
    double cand[CRPFB_WHITEN_MAX / 2], depth[CRPFB_WHITEN_MAX / 2];
    double prev, cur, next;
    uint32_t nc = 0, g, i, j, found = 0;
    if (max > CRPFB_WHITEN_MAX / 2)
        max = CRPFB_WHITEN_MAX / 2;
    if (max == 0 || order == 0)
        return 0;
    /* the deepest local minima of |A|^2 on the grid, at most max of them */
    prev = response(a, order, -TWO_PI / (double)G);
    cur = response(a, order, 0.0);
    for (g = 0; g < G; g++) {
        const double wg = TWO_PI * (double)g / (double)G;
        next = response(a, order, TWO_PI * (double)(g + 1) / (double)G);
        if (cur < LINE_DEPTH && cur <= prev && cur < next) {
            uint32_t at = nc < max ? nc : max;
            while (at > 0 && depth[at - 1] > cur) { /* insertion by depth */
                if (at < max) {
                    depth[at] = depth[at - 1];
                    cand[at] = cand[at - 1];
                }
                at--;
            }
            if (at < max) {
                depth[at] = cur;
                cand[at] = wg;
                if (nc < max)
                    nc++;
            }
        }
        prev = cur;
        cur = next;
    }
    /* each candidate placed at the window's peak and kept if it is a line */
    for (i = 0; i < nc; i++) {
        const double wl = wrap(peak_near(z, n, cand[i], 0.5 * TWO_PI / (double)order));
        double nb = 0.0;
        int k, dup = 0;
        for (j = 0; j < found; j++)
            dup |= fabs(wrap(wl - w[j])) < 2.0 * bin;
        if (dup)
            continue;
        for (k = 3; k <= 6; k++)
            nb += crpfb__periodogram(z, n, wl + k * bin) + crpfb__periodogram(z, n, wl - k * bin);
        if (crpfb__periodogram(z, n, wl) > LINE_RATIO * nb / 8.0)
            w[found++] = wl;
    }
    return found;
}

void crpfb__lines_remove(const crpfb_real *z, size_t n, const double *w, uint32_t count,
                         crpfb_real *out)
{
    uint32_t i;
    size_t k;
    if (out != z)
        for (k = 0; k < 2 * n; k++)
            out[k] = z[k];
    for (i = 0; i < count; i++) { /* one line at a time: c = <x, e^{jwk}> / n */
        const double cr = cos(w[i]), ci = sin(w[i]);
        double pr = 1.0, pi = 0.0, sr = 0.0, si = 0.0, t;
        for (k = 0; k < n; k++) { /* x[k] e^{-jwk} */
            const double xr = (double)out[2 * k], xi = (double)out[2 * k + 1];
            if ((k & 63u) == 0) {
                pr = cos(w[i] * (double)k);
                pi = sin(w[i] * (double)k);
            }
            sr += xr * pr + xi * pi;
            si += xi * pr - xr * pi;
            t = pr * cr - pi * ci;
            pi = pr * ci + pi * cr;
            pr = t;
        }
        sr /= (double)n;
        si /= (double)n;
        pr = 1.0;
        pi = 0.0;
        for (k = 0; k < n; k++) { /* x[k] -= c e^{jwk} */
            if ((k & 63u) == 0) {
                pr = cos(w[i] * (double)k);
                pi = sin(w[i] * (double)k);
            }
            out[2 * k] = (crpfb_real)((double)out[2 * k] - (sr * pr - si * pi));
            out[2 * k + 1] = (crpfb_real)((double)out[2 * k + 1] - (sr * pi + si * pr));
            t = pr * cr - pi * ci;
            pi = pr * ci + pi * cr;
            pr = t;
        }
    }
}
