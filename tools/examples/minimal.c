/*
 * minimal.c - the README's minimal example as a program: a static
 * workspace, the paper's sim2 setting, one window of noise with a chirp.
 */
#include <math.h>
#include <stdio.h>

#include "crpfb/crpfb.h"

#define M 2000
#define N 1
#define K 16
#define P 1
#define LEN (K * 32)
static double ws[CRPFB_WORKSPACE_BYTES(M, N, K, P) / sizeof(double) + 1];
static crpfb_detector det;

static int detect(const crpfb_real *z /* 2 * 512 reals: {re, im} x K*L samples */)
{
    crpfb_config cfg;
    crpfb_result res;
    crpfb_config_sim2(&cfg);                 /* M=2000, N=1, K=16, L=32, 512 Hz, condition 2 */
    if (crpfb_init(&det, &cfg, ws, sizeof ws, NULL) != CRPFB_OK) return -1;
    crpfb_set_threshold(&det, 37.2);         /* V_T, e.g. from crpfb_gev_threshold */
    if (crpfb_process(&det, z, crpfb_window_length(&cfg), &res) != CRPFB_OK) return -1;
    /* res.metric, res.detected, res.winner[p], res.freq[k], res.chirp[k], res.local[k] */
    printf("metric=%.3f detected=%d winner=%u f0=%.2f Hz\n", res.metric, res.detected,
           res.winner[0], (double)res.freq[0]);
    return res.detected;
}

int main(void)
{
    static crpfb_real z[2 * LEN];
    int n;
    for (n = 0; n < LEN; n++) { /* a chirp from 10 Hz at 20 Hz/s, -6 dB, plus a bad-luck-free "noise" */
        double t = n / 512.0, ph = 2 * 3.14159265358979 * (10 * t + 10 * t * t);
        z[2 * n] = (crpfb_real)(0.5 * cos(ph) + 0.7 * sin(1.3 * n * n));
        z[2 * n + 1] = (crpfb_real)(0.5 * sin(ph) + 0.7 * cos(0.9 * n * n + 1));
    }
    return detect(z) == 1 ? 0 : 1;
}
