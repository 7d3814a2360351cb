/*
 * normalise.c - the noise power a stream divides Psi by (crpfb_stream.h):
 * none, the window's own energy per sample, or a running per-channel floor
 * that only windows without detection move.
 */
#include <math.h>

#include "stream/stream_internal.h"

double crpfb__energy_per_sample(const crpfb_real *z, size_t n)
{
    double e = 0;
    size_t i;
    for (i = 0; i < 2 * n; i++)
        e += (double)z[i] * (double)z[i];
    return e / (double)n;
}

/* A usable normaliser is finite and positive; anything else (an all-zero
 * window, a window the detector will refuse) falls back to 1. */
static double usable(double p)
{
    return (p > 0 && p <= HUGE_VAL / 2) ? p : 1.0;
}

double crpfb__noise_power(const crpfb_stream_config *sc, const crpfb__floor *fl, double e)
{
    switch (sc->normalise) {
    case CRPFB_NORM_ENERGY:
        return usable(e);
    case CRPFB_NORM_FLOOR:
        /* before the first accepted window the window itself is the estimate */
        return usable(fl->set ? fl->power : e);
    default:
        return 1.0;
    }
}

void crpfb__floor_update(const crpfb_stream_config *sc, crpfb__floor *fl, double e, int detected)
{
    double x;
    if (!(e > 0 && e <= HUGE_VAL / 2))
        return;
    if (!fl->set) {
        fl->power = e;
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
    x = e < sc->floor_clip * fl->power ? e : sc->floor_clip * fl->power;
    fl->power += sc->floor_alpha * (x - fl->power);
}
