/*
 * grid_agree.c - the grid in little memory (CRPFB_GRID_SMALL) against the
 * default grid: the same windows through two builds of the library, the
 * default one's decisions written to a file, the small one's compared.
 *
 *   grid_agree write FILE     (linked with the default build)
 *   grid_agree compare FILE   (linked with a CRPFB_GRID_SMALL build)
 *
 * sim2 on the grid evaluation, WINDOWS windows: noise only and chirps at
 * -12 .. -4 dB. The small variant's states are the exact trajectory's within
 * its 16-bit rounding (docs/grid.md), so a filter's grid cost may differ
 * only where a state lies that close to a cell boundary, and a winner only
 * between filters whose costs are that close. Pass: winners the same in at
 * least 90 % of the windows, with the same metric (the same exact replay);
 * where they differ, the other's winner within 1 % of the window's energy of
 * the best in each build's own costs; every filter's cost the default's
 * within 1e-4 of the energy for at least 90 % of the filters.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb.h"
#include "test_common.h"

#define WINDOWS 40
#define M 2000

static crpfb_real z[2 * 512];
static double ws[(1u << 19) / sizeof(double)];

typedef struct record {
    uint32_t winner;
    double metric, energy;
    crpfb_real cost[M];
} record;

static record rec[WINDOWS];

static void window(int w, size_t n)
{
    const double amp = w < 8 ? 0.0 : pow(10.0, (-12.0 + 0.25 * (w - 8)) / 20.0);
    crpfb_test_chirp_window(z, n, 512.0, 1000 + (uint64_t)w, -50.0 + 2.5 * w, 80.0 - 4.0 * w, amp);
}

static int run(void)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_result res;
    const crpfb_real *costs;
    size_t n, i;
    int w;
    crpfb_config_sim2(&cfg);
    cfg.evaluation = CRPFB_EVAL_GRID;
    n = crpfb_window_length(&cfg);
    if (crpfb_workspace_size(&cfg) > sizeof ws ||
        crpfb_init(&det, &cfg, ws, crpfb_workspace_size(&cfg), NULL) != CRPFB_OK)
        return 1;
    for (w = 0; w < WINDOWS; w++) {
        window(w, n);
        if (crpfb_process(&det, z, n, &res) != CRPFB_OK ||
            crpfb_filter_costs(&det, 0, &costs) != CRPFB_OK)
            return 1;
        rec[w].winner = res.winner[0];
        rec[w].metric = res.metric;
        rec[w].energy = 0;
        for (i = 0; i < 2 * n; i++)
            rec[w].energy += (double)z[i] * z[i];
        memcpy(rec[w].cost, costs, sizeof rec[w].cost);
    }
    return 0;
}

int main(int argc, char **argv)
{
    static record ref[WINDOWS];
    FILE *f;
    int w, agree = 0, bad = 0;
    size_t m, close_costs = 0;
    if (argc != 3 || (strcmp(argv[1], "write") && strcmp(argv[1], "compare"))) {
        fprintf(stderr, "usage: grid_agree write|compare FILE\n");
        return 2;
    }
    if (run()) {
        fprintf(stderr, "grid_agree: the detector failed\n");
        return 1;
    }
    if (!strcmp(argv[1], "write")) {
        f = fopen(argv[2], "wb");
        if (f == NULL || fwrite(rec, sizeof rec, 1, f) != 1 || fclose(f) != 0) {
            fprintf(stderr, "grid_agree: cannot write %s\n", argv[2]);
            return 1;
        }
        return 0;
    }
    f = fopen(argv[2], "rb");
    if (f == NULL || fread(ref, sizeof ref, 1, f) != 1) {
        fprintf(stderr, "grid_agree: cannot read %s\n", argv[2]);
        return 1;
    }
    fclose(f);
    for (w = 0; w < WINDOWS; w++) {
        const uint32_t a = ref[w].winner, b = rec[w].winner;
        const double E = ref[w].energy;
        for (m = 0; m < M; m++)
            close_costs += fabs((double)rec[w].cost[m] - ref[w].cost[m]) <= 1e-4 * E;
        if (a == b) {
            agree++;
            if (fabs(rec[w].metric - ref[w].metric) > 1e-6 * fabs(ref[w].metric)) {
                printf("window %d: winner %u, metric %.9g, default %.9g\n", w, b, rec[w].metric,
                       ref[w].metric);
                bad = 1;
            }
            continue;
        }
        printf("window %d: winner %u (metric %.7g), default %u (%.7g); cost gaps %.3g, %.3g of the energy\n",
               w, b, rec[w].metric, a, ref[w].metric, (ref[w].cost[b] - ref[w].cost[a]) / E,
               (rec[w].cost[a] - rec[w].cost[b]) / E);
        if (ref[w].cost[b] - ref[w].cost[a] > 0.01 * E || rec[w].cost[a] - rec[w].cost[b] > 0.01 * E)
            bad = 1;
    }
    printf("grid_small.winners_agree=%d/%d\n", agree, WINDOWS);
    printf("grid_small.costs_within_1e-4=%.4f\n", (double)close_costs / (WINDOWS * (double)M));
    if (agree < WINDOWS * 9 / 10 || close_costs < (size_t)(0.9 * WINDOWS * M))
        bad = 1;
    printf("%s\n", bad ? "FAILED" : "PASSED");
    return bad;
}
