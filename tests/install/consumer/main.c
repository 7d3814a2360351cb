/*
 * main.c - smallest real use of an installed crpfb: a static workspace sized
 * by CRPFB_WORKSPACE_BYTES, one window of a noiseless chirp, the ABI tag
 * compared with what this translation unit sees. Exit status 0 on success.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <crpfb/crpfb.h>

#define M 64u
#define N 1u
#define K 4u
#define L 32u
#define P 1u

static union {
    double align_;
    unsigned char bytes[CRPFB_WORKSPACE_BYTES(M, N, K, P)];
} ws;

static crpfb_real window[2u * K * L * P];

int main(void)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    crpfb_abi abi;
    crpfb_status st;
    size_t n, i;

    crpfb_abi_get(&abi);
    if (abi.real_size != sizeof(crpfb_real) || abi.config_size != sizeof(crpfb_config) ||
        abi.detector_size != sizeof(crpfb_detector) || abi.result_size != sizeof(crpfb_result) ||
        abi.max_threads != CRPFB_MAX_THREADS || crpfb_version() != CRPFB_VERSION) {
        fprintf(stderr, "consumer: ABI mismatch between headers and library\n");
        return 1;
    }

    crpfb_config_default(&cfg);
    cfg.filters = M;
    cfg.particles = N;
    cfg.subs_per_block = K;
    cfg.samples_per_sub = L;
    cfg.blocks = P;
    if (crpfb_workspace_size(&cfg) != sizeof ws.bytes) {
        fprintf(stderr, "consumer: workspace size %lu != macro %lu\n",
                (unsigned long)crpfb_workspace_size(&cfg), (unsigned long)sizeof ws.bytes);
        return 1;
    }
    st = crpfb_init(&det, &cfg, ws.bytes, sizeof ws.bytes, NULL);
    if (st != CRPFB_OK) {
        fprintf(stderr, "consumer: crpfb_init: %s\n", crpfb_status_str(st));
        return 1;
    }

    n = crpfb_window_length(&cfg);
    for (i = 0; i < n; i++) {
        double t = (double)i / cfg.sample_rate;
        double ph = 2.0 * 3.14159265358979323846 * (10.0 * t + 0.5 * 20.0 * t * t);
        window[2 * i] = (crpfb_real)cos(ph);
        window[2 * i + 1] = (crpfb_real)sin(ph);
    }
    st = crpfb_process(&det, window, n, &res);
    if (st != CRPFB_OK) {
        fprintf(stderr, "consumer: crpfb_process: %s\n", crpfb_status_str(st));
        return 1;
    }
    if (!(res.metric > 0.0) || !(res.metric <= (double)n * 1.0001)) {
        fprintf(stderr, "consumer: metric %g outside (0, %lu]\n", res.metric, (unsigned long)n);
        return 1;
    }
    printf("consumer: crpfb %lu.%lu.%lu metric=%g winner=%lu\n",
           (unsigned long)CRPFB_VERSION_MAJOR, (unsigned long)CRPFB_VERSION_MINOR,
           (unsigned long)CRPFB_VERSION_PATCH, res.metric, (unsigned long)res.winner[0]);
    return 0;
}
