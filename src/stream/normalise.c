/*
 * normalise.c - the noise power a stream divides Psi by (crpfb_stream.h):
 * none, the window's own energy per sample, or a running per-channel floor
 * that only windows without detection move. A window of tiny samples runs
 * rescaled by an exact power of two: the detector's sums of squares in
 * crpfb_real would otherwise reach subnormals (float: samples near 1e-19)
 * and Psi / noise_power would no longer be scale-invariant.
 */
#include <math.h>

#include "stream/stream_internal.h"
#include "math/mathx.h"

int crpfb__window_shift(const crpfb_real *z, size_t n)
{
    double m = 0;
    size_t i;
    int ex;
    for (i = 0; i < 2 * n; i++) {
        double a = fabs((double)z[i]);
        if (!crpfb__finite(a))
            return 0; /* the detector refuses the window as it is */
        m = a > m ? a : m;
    }
    if (!(m > 0 && m < CRPFB__SHIFT_BELOW))
        return 0;
    (void)frexp(m, &ex); /* m = f 2^ex, f in [0.5, 1) */
    return -ex;
}

void crpfb__scale_window(crpfb_real *z, size_t n, int shift)
{
    size_t i;
    for (i = 0; i < 2 * n; i++)
        z[i] = (crpfb_real)ldexp((double)z[i], shift);
}

/* A usable normaliser is finite and positive; anything else (an all-zero
 * window, a window the detector will refuse) falls back to 1. */
static double usable(double p)
{
    return (p > 0 && p <= HUGE_VAL / 2) ? p : 1.0;
}

double crpfb__noise_power(const crpfb_stream_config *sc, const crpfb__floor *fl, double e,
                          int shift)
{
    switch (sc->normalise) {
    case CRPFB_NORM_ENERGY:
        return usable(e);
    case CRPFB_NORM_FLOOR:
        /* before the first accepted window the window itself is the estimate */
        return usable(fl->set ? ldexp(fl->power, fl->exp2 + 2 * shift) : e);
    default:
        return 1.0;
    }
}

void crpfb__floor_update(const crpfb_stream_config *sc, crpfb__floor *fl, double e, int shift,
                         int detected)
{
    double x;
    int k;
    if (!(e > 0 && e <= HUGE_VAL / 2))
        return;
    if (!fl->set) {
        fl->power = e;
        fl->exp2 = -2 * shift;
        fl->set = 1;
        fl->run = detected ? 1u : 0u;
        return;
    }
    fl->run = detected ? fl->run + 1u : 0u;
    /* a target would pull the floor up and hide itself: windows with a
     * detection stay out, unless detections last so long that the level
     * itself has moved */
    if (detected && fl->run < sc->floor_hold)
        return;
    e = ldexp(e, -2 * shift - fl->exp2); /* in the floor's scale (exact) */
    x = e < sc->floor_clip * fl->power ? e : sc->floor_clip * fl->power;
    fl->power += sc->floor_alpha * (x - fl->power);
    if (fl->power > 0 && (fl->power < 0x1p-256 || fl->power > 0x1p256)) {
        (void)frexp(fl->power, &k); /* keep power in double's range, exactly */
        fl->power = ldexp(fl->power, -k);
        fl->exp2 += k;
    }
}
