/*
 * track_tv.c - total variation of a piecewise-LFM track, the FB-CRPF's
 * second feature (docs/baselines.md §1). Under H0 the estimates jump around
 * the (f, c) box, so the TV is large; a real, smooth IF gives a small one.
 *
 * CRPFB_TV_CURVE: TV of the per-sample IF f[(s L) + n] = f_s + c_s n ts,
 *   (L-1) ts Sum_s |c_s| + Sum_{s < S-1} |f_{s+1} - f_s - c_s (L-1) ts|;
 * CRPFB_TV_FREQ: Sum |f_{s+1} - f_s|;  CRPFB_TV_CHIRP: Sum |c_{s+1} - c_s|.
 */
#include <math.h>

#include "algo/algo.h"

double crpfb__track_tv(int kind, const crpfb_real *f, const crpfb_real *c, size_t S, uint32_t L,
                       double ts)
{
    const double span = (double)(L - 1) * ts; /* local time of a segment's last sample */
    double tv = 0;
    size_t s;
    for (s = 0; s < S; s++) {
        const int last = s + 1 == S;
        if (kind == CRPFB_TV_FREQ) {
            if (!last)
                tv += fabs((double)f[s + 1] - (double)f[s]);
        } else if (kind == CRPFB_TV_CHIRP) {
            if (!last)
                tv += fabs((double)c[s + 1] - (double)c[s]);
        } else {
            tv += span * fabs((double)c[s]);
            if (!last)
                tv += fabs((double)f[s + 1] - (double)f[s] - (double)c[s] * span);
        }
    }
    return tv;
}
