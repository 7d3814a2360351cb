/*
 * golden_gen.c - write golden vectors for the firmware runner
 * (tests/target/golden_runner.c): input windows and the host library's
 * results for sim1-, sim2- and sim3-shaped windows at several SNRs and for
 * noise only, plus windows the detector must refuse.
 *
 *   golden_gen out.c
 *
 * Signals follow docs/spec.md §7: s1 (polynomial-phase with amplitude
 * modulation b = 0.6) for sim1/sim2, s2 (sinusoidal IF) for sim3, in
 * unit-variance circular complex generalized Gaussian noise of shape 0.5
 * (crpfb_noise_cgg). The output is C source with hexadecimal float literals,
 * so the firmware sees exactly the host's input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_noise.h"

#define TWO_PI 6.28318530717958647692
#define NOISE_SHAPE 0.5
#define TOOL_SEED 0x676f6c64656e3031ull /* "golden01" */

enum { SIG_NONE = 0, SIG_S1 = 1, SIG_S2 = 2 };
enum { POISON_NONE = 0, POISON_NAN = 1, POISON_PINF = 2, POISON_NINF = 3, LEN_SHORT = 4, LEN_LONG = 5 };

typedef struct spec {
    const char *shape;  /* sim1, sim2, sim3 */
    uint32_t filters;   /* 0: the paper's M */
    uint32_t particles; /* 0: the paper's N = 1 */
    int prior;          /* -1: the shape's prior */
    int signal;
    double snr_db;
    int poison;
    int measure;    /* instructions of the sim2 window: 1 exact, 2 grid, 3 the best detector */
    int evaluation; /* crpfb_evaluation, or SPEC_BEST: the best detector's preset */
} spec;

/* crpfb_config_beyond_paper: the front end and the follow-up */
#define SPEC_BEST 9

static const spec specs[] = {
    /* the paper's configurations, full bank */
    {"sim1", 0, 0, -1, SIG_NONE, 0.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim1", 0, 0, -1, SIG_S1, -13.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim1", 0, 0, -1, SIG_S1, -7.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim1", 0, 0, -1, SIG_S1, 0.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim2", 0, 0, -1, SIG_NONE, 0.0, POISON_NONE, 1, CRPFB_EVAL_EXACT},
    {"sim2", 0, 0, -1, SIG_S1, -13.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim2", 0, 0, -1, SIG_S1, -10.0, POISON_NONE, 1, CRPFB_EVAL_EXACT},
    {"sim2", 0, 0, -1, SIG_S1, -7.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim2", 0, 0, -1, SIG_S1, 0.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim3", 0, 0, -1, SIG_NONE, 0.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim3", 0, 0, -1, SIG_S2, -10.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim3", 0, 0, -1, SIG_S2, -4.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim3", 0, 0, -1, SIG_S2, 3.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    /* smaller banks with resampling (N > 1) and the other priors */
    {"sim2", 64, 8, -1, SIG_NONE, 0.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim2", 64, 8, -1, SIG_S1, -7.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim1", 32, 16, CRPFB_PRIOR_FULL, SIG_S1, -4.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim3", 100, 1, -1, SIG_S2, -7.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    {"sim2", 200, 1, CRPFB_PRIOR_COND1, SIG_S1, -7.0, POISON_NONE, 0, CRPFB_EVAL_EXACT},
    /* refusals: nothing may be written */
    {"sim2", 128, 1, -1, SIG_S1, -7.0, POISON_NAN, 0, CRPFB_EVAL_EXACT},
    {"sim2", 128, 1, -1, SIG_S1, -7.0, POISON_PINF, 0, CRPFB_EVAL_EXACT},
    {"sim3", 128, 1, -1, SIG_S2, -7.0, POISON_NINF, 0, CRPFB_EVAL_EXACT},
    {"sim1", 128, 1, -1, SIG_S1, -7.0, LEN_SHORT, 0, CRPFB_EVAL_EXACT},
    {"sim1", 128, 1, -1, SIG_S1, -7.0, LEN_LONG, 0, CRPFB_EVAL_EXACT},
    /* the grid evaluation (the track and metric are the exact replay's) */
    {"sim2", 0, 0, -1, SIG_NONE, 0.0, POISON_NONE, 2, CRPFB_EVAL_GRID},
    {"sim2", 0, 0, -1, SIG_S1, -10.0, POISON_NONE, 2, CRPFB_EVAL_GRID},
    {"sim2", 0, 0, -1, SIG_S1, -7.0, POISON_NONE, 0, CRPFB_EVAL_GRID},
    {"sim3", 0, 0, -1, SIG_S2, -4.0, POISON_NONE, 0, CRPFB_EVAL_GRID},
    /* the best detector (front end, bank, follow-up) */
    {"sim2", 0, 0, -1, SIG_NONE, 0.0, POISON_NONE, 3, SPEC_BEST},
    {"sim2", 0, 0, -1, SIG_S1, -13.0, POISON_NONE, 3, SPEC_BEST},
    {"sim2", 0, 0, -1, SIG_S1, -10.0, POISON_NONE, 0, SPEC_BEST},
};

/* uniform in [lo, hi) from the tool's own Philox stream */
static double tool_uniform(uint32_t a, uint32_t b, double lo, double hi)
{
    uint32_t w[4];
    crpfb_rng_draw(NULL, TOOL_SEED, a, b, 0, 0, 0, w);
    return lo + (hi - lo) * ((double)w[0] + 0.5) * 2.3283064365386962890625e-10;
}

static void die(const char *what)
{
    fprintf(stderr, "golden_gen: %s\n", what);
    exit(1);
}

static void check(crpfb_status s, const char *what)
{
    if (s != CRPFB_OK) {
        fprintf(stderr, "golden_gen: %s: %s\n", what, crpfb_status_str(s));
        exit(1);
    }
}

static void put_real(FILE *o, crpfb_real x)
{
    /* non-finite values as GCC/Clang builtins (constant expressions) */
    if (x != x) { fputs("__builtin_nan(\"\")", o); return; }
    if (x > 0 && x - x != 0) { fputs("__builtin_inf()", o); return; }
    if (x < 0 && x - x != 0) { fputs("-__builtin_inf()", o); return; }
    if (sizeof(crpfb_real) == sizeof(float))
        fprintf(o, "%af", (double)x);
    else
        fprintf(o, "%a", (double)x);
}

static void put_reals(FILE *o, const char *name, const crpfb_real *x, size_t n)
{
    size_t i;
    fprintf(o, "static const crpfb_real %s[%zu] = {", name, n);
    for (i = 0; i < n; i++) {
        if (i % 6 == 0) fputs("\n   ", o);
        fputc(' ', o);
        put_real(o, x[i]);
        fputc(',', o);
    }
    fputs("\n};\n", o);
}

static void put_u32s(FILE *o, const char *name, const uint32_t *x, size_t n)
{
    size_t i;
    fprintf(o, "static const uint32_t %s[%zu] = {", name, n);
    for (i = 0; i < n; i++) fprintf(o, "%s%u,", i % 12 == 0 ? "\n    " : " ", (unsigned)x[i]);
    fputs("\n};\n", o);
}

static const char *prior_name(int p)
{
    switch (p) {
    case CRPFB_PRIOR_FULL: return "CRPFB_PRIOR_FULL";
    case CRPFB_PRIOR_COND1: return "CRPFB_PRIOR_COND1";
    case CRPFB_PRIOR_COND2: return "CRPFB_PRIOR_COND2";
    default: return "CRPFB_PRIOR_COND3";
    }
}

/* Add the signal to z (n complex samples, t = j / fs from the window start). */
static void add_signal(const spec *sp, size_t idx, const crpfb_config *cfg, crpfb_real *z, size_t n)
{
    size_t j;
    double ts = 1.0 / cfg->sample_rate;
    if (sp->signal == SIG_S1) {
        const double b = 0.6;
        double a = sqrt(pow(10.0, sp->snr_db / 10.0) / (1.0 + b * b / 2.0));
        double a1 = tool_uniform((uint32_t)idx, 1, -20.0, 20.0);
        double a2 = tool_uniform((uint32_t)idx, 2, -20.0, 20.0);
        double a3 = tool_uniform((uint32_t)idx, 3, -20.0, 20.0);
        double a4 = tool_uniform((uint32_t)idx, 4, -20.0, 20.0);
        for (j = 0; j < n; j++) {
            double t = (double)j * ts;
            double ph = TWO_PI * (a1 * t + a2 * t * t / 2 + a3 * t * t * t / 3 + a4 * t * t * t * t / 4);
            double amp = a * (1.0 + b * cos(12.0 * 3.14159265358979323846 * t));
            z[2 * j] = (crpfb_real)((double)z[2 * j] + amp * cos(ph));
            z[2 * j + 1] = (crpfb_real)((double)z[2 * j + 1] + amp * sin(ph));
        }
    } else if (sp->signal == SIG_S2) {
        double a = pow(10.0, sp->snr_db / 20.0);
        double bb = tool_uniform((uint32_t)idx, 5, -40.0, 40.0);
        for (j = 0; j < n; j++) {
            double t = (double)j * ts;
            double ph = -bb * cos(TWO_PI * t);
            z[2 * j] = (crpfb_real)((double)z[2 * j] + a * cos(ph));
            z[2 * j + 1] = (crpfb_real)((double)z[2 * j + 1] + a * sin(ph));
        }
    }
}

int main(int argc, char **argv)
{
    FILE *o;
    size_t i, nspecs = sizeof specs / sizeof specs[0];
    static crpfb_detector det;
    void *ws = NULL;
    size_t ws_cap = 0;

    if (argc != 2) die("usage: golden_gen out.c");
    o = fopen(argv[1], "w");
    if (o == NULL) die("cannot open output");

    fputs("/* Generated by tools/golden/golden_gen from the host build: do not edit. */\n"
          "#include \"golden.h\"\n\n",
          o);

    for (i = 0; i < nspecs; i++) {
        const spec *sp = &specs[i];
        crpfb_config cfg;
        crpfb_result res;
        size_t n, nz, nwin, ws_bytes, p, K, P;
        crpfb_real *z;
        crpfb_status st;
        char nm[32];
        double gap = 1e300;

        if (strcmp(sp->shape, "sim1") == 0) crpfb_config_sim1(&cfg);
        else if (strcmp(sp->shape, "sim2") == 0) crpfb_config_sim2(&cfg);
        else crpfb_config_sim3(&cfg);
        if (sp->filters) cfg.filters = sp->filters;
        if (sp->particles) cfg.particles = sp->particles;
        if (sp->prior >= 0) cfg.prior = sp->prior;
        cfg.seed = 1000u + i;
        if (sp->evaluation == SPEC_BEST) {
            crpfb_config_beyond_paper(&cfg);
            cfg.seed = 1000u + i;
        } else
            cfg.evaluation = sp->evaluation;
        check(crpfb_config_check(&cfg), "config");

        nwin = crpfb_window_length(&cfg);
        n = nwin;
        if (sp->poison == LEN_SHORT) n = nwin - 1;
        if (sp->poison == LEN_LONG) n = nwin + 1;
        nz = n > nwin ? n : nwin;
        z = calloc(2 * nz, sizeof *z);
        if (z == NULL) die("out of memory");
        check(crpfb_noise_cgg(TOOL_SEED, i, NOISE_SHAPE, z, nz), "noise");
        add_signal(sp, i, &cfg, z, nz);
        if (sp->poison == POISON_NAN) z[2 * (nwin / 3) + 1] = (crpfb_real)NAN;
        if (sp->poison == POISON_PINF) z[2 * (nwin / 2)] = (crpfb_real)INFINITY;
        if (sp->poison == POISON_NINF) z[2 * nwin - 1] = -(crpfb_real)INFINITY;

        ws_bytes = crpfb_workspace_size(&cfg);
        if (ws_bytes > ws_cap) {
            free(ws);
            ws = malloc(ws_bytes); /* malloc alignment >= CRPFB_ALIGN */
            ws_cap = ws_bytes;
            if (ws == NULL) die("out of memory");
        }
        check(crpfb_init(&det, &cfg, ws, ws_bytes, NULL), "init");
        st = crpfb_process(&det, z, n, &res);

        K = cfg.subs_per_block;
        P = cfg.blocks;
        snprintf(nm, sizeof nm, "g%zu", i);
        if (sp->poison == POISON_NONE) {
            char an[40];
            check(st, "process");
            for (p = 0; p < P; p++) {
                const crpfb_real *c;
                crpfb_real c1 = (crpfb_real)INFINITY, c2 = (crpfb_real)INFINITY;
                uint32_t m;
                check(crpfb_filter_costs(&det, (uint32_t)p, &c), "filter_costs");
                for (m = 0; m < cfg.filters; m++) {
                    if (c[m] < c1) { c2 = c1; c1 = c[m]; }
                    else if (c[m] < c2) c2 = c[m];
                }
                if (cfg.filters > 1 && c1 > 0) {
                    double g = ((double)c2 - (double)c1) / (double)c1;
                    if (g < gap) gap = g;
                }
            }
            snprintf(an, sizeof an, "%s_winner", nm); put_u32s(o, an, res.winner, P);
            snprintf(an, sizeof an, "%s_freq", nm); put_reals(o, an, res.freq, P * K);
            snprintf(an, sizeof an, "%s_chirp", nm); put_reals(o, an, res.chirp, P * K);
            snprintf(an, sizeof an, "%s_local", nm); put_reals(o, an, res.local, P * K);
        } else {
            if (st == CRPFB_OK) die("a poisoned window was accepted by the host");
        }
        {
            char an[40];
            snprintf(an, sizeof an, "%s_z", nm);
            put_reals(o, an, z, 2 * nz);
        }
        fprintf(stderr, "golden_gen: %-6s M=%-5u N=%-3u snr=%6.1f %-12s metric=%.9g gap=%.3g\n",
                sp->shape, (unsigned)cfg.filters, (unsigned)cfg.particles,
                sp->signal == SIG_NONE ? -INFINITY : sp->snr_db, crpfb_status_str(st),
                st == CRPFB_OK ? res.metric : 0.0, st == CRPFB_OK ? gap : 0.0);
        fprintf(o, "#define %s_STATUS %d\n", nm, (int)st);
        fprintf(o, "#define %s_N %zu\n", nm, n);
        fprintf(o, "#define %s_METRIC %a\n", nm, st == CRPFB_OK ? res.metric : 0.0);
        fprintf(o, "#define %s_GAP %a\n", nm, st == CRPFB_OK && gap < 1e300 ? gap : 0.0);
        /* designated: the options not written keep their zero defaults */
        fprintf(o, "#define %s_CFG {.sample_rate = %a, .samples_per_sub = %uu, .subs_per_block = %uu, "
                   ".blocks = %uu, .filters = %uu, .particles = %uu, .f_min = %a, .f_max = %a, "
                   ".c_min = %a, .c_max = %a, .prior = %s, .sigma_v = %a, .q = %uu, "
                   ".seed = %lluull, .followup.candidates = %uu, .followup.spans = %uu, "
                   ".followup.freq_cells = %uu, .followup.chirp_cells = %uu, "
                   ".followup.levels = %uu, .followup.bank_weight = %a, .evaluation = %d, "
                   ".grid.df = %a, .grid.dc = %a, .front_end.shape = %a, .followup.whole = %uu}\n\n",
                nm, cfg.sample_rate, (unsigned)cfg.samples_per_sub, (unsigned)cfg.subs_per_block,
                (unsigned)cfg.blocks, (unsigned)cfg.filters, (unsigned)cfg.particles, cfg.f_min,
                cfg.f_max, cfg.c_min, cfg.c_max, prior_name(cfg.prior), cfg.sigma_v, (unsigned)cfg.q,
                (unsigned long long)cfg.seed, (unsigned)cfg.followup.candidates,
                (unsigned)cfg.followup.spans, (unsigned)cfg.followup.freq_cells,
                (unsigned)cfg.followup.chirp_cells, (unsigned)cfg.followup.levels,
                cfg.followup.bank_weight, (int)cfg.evaluation, cfg.grid.df, cfg.grid.dc,
                cfg.front_end.shape, (unsigned)cfg.followup.whole);
        free(z);
    }

    fputs("const golden_case golden_cases[] = {\n", o);
    for (i = 0; i < nspecs; i++) {
        const spec *sp = &specs[i];
        int ok = sp->poison == POISON_NONE;
        char name[48];
        const char *ev = sp->evaluation == CRPFB_EVAL_GRID ? "grid_" : sp->evaluation == SPEC_BEST ? "best_" : "";
        if (sp->poison != POISON_NONE) {
            static const char *const pn[] = {"", "nan", "+inf", "-inf", "short", "long"};
            snprintf(name, sizeof name, "%s_M%u_%s", sp->shape, sp->filters, pn[sp->poison]);
        } else if (sp->signal == SIG_NONE) {
            snprintf(name, sizeof name, "%s%s_M%u_N%u_noise", ev, sp->shape, sp->filters ? sp->filters : 2000u,
                     sp->particles ? sp->particles : 1u);
        } else {
            snprintf(name, sizeof name, "%s%s_M%u_N%u_snr%+g", ev, sp->shape, sp->filters ? sp->filters : 2000u,
                     sp->particles ? sp->particles : 1u, sp->snr_db);
        }
        fprintf(o, "    {\"%s\", g%zu_CFG, %d, g%zu_N, g%zu_z, g%zu_STATUS, g%zu_METRIC, ", name, i,
                sp->measure, i, i, i, i);
        if (ok)
            fprintf(o, "g%zu_winner, g%zu_freq, g%zu_chirp, g%zu_local, g%zu_GAP},\n", i, i, i, i, i);
        else
            fprintf(o, "NULL, NULL, NULL, NULL, g%zu_GAP},\n", i);
    }
    fputs("};\n", o);
    fprintf(o, "const size_t golden_case_count = %zu;\n", nspecs);
    fclose(o);
    free(ws);
    return 0;
}
