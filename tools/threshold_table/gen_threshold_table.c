/*
 * gen_threshold_table - compute the precomputed thresholds of crpfb and write
 * them as C source (src/stats/threshold_table.c).
 *
 *   gen_threshold_table [--out FILE] [--threads T] [--only NAME] [--scale S]
 *                       [--log FILE] [--psi-dir DIR] [--check NAME]
 *
 * For each entry: run the detector of the configuration (crpfb_config_sim1/2/3,
 * M = 2000, N = 1, default sigma_v and seed) on `windows` noise-only windows
 * of crpfb_noise_cgg(TABLE_NOISE_SEED, w, shape) (shape 0: crpfb_noise_cgg_mix)
 * through crpfb_calibrate, fit
 * the GEV to all metrics, and keep the GEV thresholds for
 * pfa = 1e-2 .. 1e-6 and the empirical ones where windows * pfa >= 100.
 * The run is deterministic (the detector's result does not depend on its
 * thread count), so the same library gives the same bits.
 *
 *   --out FILE     write the table there (default: stdout)
 *   --threads T    detector threads (default 1)
 *   --only NAME    compute only this entry (the others are not written)
 *   --scale S      divide the window counts of the big entries by S (trial runs)
 *   --psi-dir DIR  also write the metrics of each entry to DIR/NAME.f32
 *                  (raw float32, window order), for the paper scripts
 *   --kernel NAME  run the detector with this kernel (crpfb_kernels.h; default
 *                  scalar: the committed table is made with a kernel that
 *                  does not fuse multiply-adds, so scalar and SSE2 reproduce it
 *                  bit for bit on every CPU, and FMA kernels within rounding)
 *   --check NAME   recompute entry NAME and compare it bit for bit with the
 *                  table linked into the library; exit status 0 when equal
 *   --frag-dir DIR write each computed entry to DIR/NAME.inc as well
 *   --assemble DIR write the table from the fragments in DIR (no runs)
 *   --fig14        after sim2/cgg0.5: GEV thresholds from disjoint groups of
 *                  m metrics against the empirical threshold of all (the
 *                  paper's Fig. 14), printed on stderr
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "crpfb/crpfb.h"

#define TABLE_NOISE_SEED 0x5EEDC0DEull
#define N_PFA 5

/* the kernel every entry is computed with (--kernel) */
static crpfb_kernel table_kernel = CRPFB_KERNEL_SCALAR;

static const double table_pfa[N_PFA] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};

typedef struct spec {
    const char *name;
    int sim;          /* 1, 2, 3 */
    uint32_t filters; /* 0: the sim's default */
    double shape;
    uint32_t windows;
    int evaluation;   /* crpfb_evaluation */
    int best;         /* 1: crpfb_config_best_simN (adaptive front end, follow-up;
                       * told the noise power it takes the same entries, its
                       * linear windows mapped onto them: crpfb_front_end_options) */
} spec;

static const spec specs[] = {
    {"sim1/gauss", 1, 0, 1.0, 100000, CRPFB_EVAL_EXACT, 0},
    {"sim1/cgg0.5", 1, 0, 0.5, 100000, CRPFB_EVAL_EXACT, 0},
    {"sim2/gauss", 2, 0, 1.0, 100000, CRPFB_EVAL_EXACT, 0},
    {"sim2/cgg0.5", 2, 0, 0.5, 100000, CRPFB_EVAL_EXACT, 0},
    {"sim3/gauss", 3, 0, 1.0, 100000, CRPFB_EVAL_EXACT, 0},
    {"sim3/cgg0.5", 3, 0, 0.5, 100000, CRPFB_EVAL_EXACT, 0},
    /* small entry, regenerated bit for bit by the tests */
    {"sim2-m64/gauss", 2, 64, 1.0, 20000, CRPFB_EVAL_EXACT, 0},
    /* the grid evaluation (its own thresholds: the grid winner's metric is lower) */
    {"sim1-grid/gauss", 1, 0, 1.0, 100000, CRPFB_EVAL_GRID, 0},
    {"sim1-grid/cgg0.5", 1, 0, 0.5, 100000, CRPFB_EVAL_GRID, 0},
    {"sim2-grid/gauss", 2, 0, 1.0, 100000, CRPFB_EVAL_GRID, 0},
    {"sim2-grid/cgg0.5", 2, 0, 0.5, 100000, CRPFB_EVAL_GRID, 0},
    {"sim3-grid/gauss", 3, 0, 1.0, 100000, CRPFB_EVAL_GRID, 0},
    {"sim3-grid/cgg0.5", 3, 0, 0.5, 100000, CRPFB_EVAL_GRID, 0},
    /* the best detectors: made on Gaussian noise, and on CGG(0.5) to show
     * the adaptive front end's metric barely depends on the noise, and on
     * the shape family (crpfb_noise_cgg_mix), the entry the lookup takes */
    {"best-sim1/gauss", 1, 0, 1.0, 100000, CRPFB_EVAL_EXACT, 1},
    {"best-sim1/cgg0.5", 1, 0, 0.5, 100000, CRPFB_EVAL_EXACT, 1},
    {"best-sim2/gauss", 2, 0, 1.0, 100000, CRPFB_EVAL_GRID, 1},
    {"best-sim2/cgg0.5", 2, 0, 0.5, 100000, CRPFB_EVAL_GRID, 1},
    {"best-sim3/gauss", 3, 0, 1.0, 100000, CRPFB_EVAL_EXACT, 1},
    {"best-sim3/cgg0.5", 3, 0, 0.5, 100000, CRPFB_EVAL_EXACT, 1},
    {"best-sim1/mix", 1, 0, CRPFB_NOISE_MIX, 400000, CRPFB_EVAL_EXACT, 1},
    {"best-sim2/mix", 2, 0, CRPFB_NOISE_MIX, 400000, CRPFB_EVAL_GRID, 1},
    {"best-sim3/mix", 3, 0, CRPFB_NOISE_MIX, 400000, CRPFB_EVAL_EXACT, 1},
};
#define N_SPECS (sizeof(specs) / sizeof(specs[0]))

static FILE *logf_;

static void logmsg(const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 1, 2)))
#endif
    ;

#include <stdarg.h>
static void logmsg(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    if (logf_ != NULL) {
        va_start(ap, fmt);
        vfprintf(logf_, fmt, ap);
        va_end(ap);
        fflush(logf_);
    }
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct progress_state {
    const char *name;
    double t0;
} progress_state;

static int progress(void *ctx, size_t done, size_t total)
{
    progress_state *p = (progress_state *)ctx;
    double dt = now() - p->t0;
    logmsg("  %s: %zu / %zu windows, %.1f s, %.3f ms/window\n", p->name, done, total, dt,
           1e3 * dt / (double)done);
    return 0;
}

static void config_of(const spec *s, crpfb_config *cfg)
{
    if (s->best) {
        if (s->sim == 1)
            crpfb_config_best_sim1(cfg);
        else if (s->sim == 2)
            crpfb_config_best_sim2(cfg);
        else
            crpfb_config_best_sim3(cfg);
    } else if (s->sim == 1)
        crpfb_config_sim1(cfg);
    else if (s->sim == 2)
        crpfb_config_sim2(cfg);
    else
        crpfb_config_sim3(cfg);
    if (s->filters != 0) cfg->filters = s->filters;
    cfg->evaluation = s->evaluation;
}

typedef struct result {
    crpfb_threshold_entry e;
    crpfb_real *metrics;
    size_t n;
} result;

/* run one entry; 0 on success */
static int run_entry(const spec *s, uint32_t windows, unsigned threads, result *r)
{
    crpfb_config cfg;
    crpfb_detector det;
    crpfb_calibration cal;
    crpfb_cgg_noise noise;
    crpfb_gev gev;
    crpfb_real gthr[N_PFA], ethr[N_PFA];
    progress_state ps;
    size_t wsb, wlen, workb, i;
    void *ws, *work;
    crpfb_real *win;
    crpfb_status st;

    config_of(s, &cfg);
    wsb = crpfb_workspace_size(&cfg);
    wlen = crpfb_window_length(&cfg);
    ws = malloc(wsb + 64);
    win = malloc(2 * wlen * sizeof(crpfb_real));
    r->metrics = malloc((size_t)windows * sizeof(crpfb_real));
    workb = crpfb_calibrate_work_bytes(windows);
    work = malloc(workb);
    if (!ws || !win || !r->metrics || !work) {
        logmsg("out of memory\n");
        return 1;
    }
    st = crpfb_init(&det, &cfg, ws, wsb, NULL);
    if (st == CRPFB_OK) st = crpfb_set_threads(&det, threads);
    if (st == CRPFB_OK) st = crpfb_set_kernel(&det, table_kernel);
    if (st != CRPFB_OK) {
        logmsg("%s: init: %s\n", s->name, crpfb_status_str(st));
        return 1;
    }
    noise.seed = TABLE_NOISE_SEED;
    noise.shape = s->shape;
    memset(&cal, 0, sizeof cal);
    cal.noise = crpfb_noise_cgg_source;
    cal.noise_ctx = &noise;
    cal.first_window = 0;
    cal.windows = windows;
    cal.gev_windows = 0;
    cal.pfa = table_pfa;
    cal.n_pfa = N_PFA;
    cal.progress = progress;
    ps.name = s->name;
    ps.t0 = now();
    cal.progress_ctx = &ps;
    cal.progress_every = windows >= 10000 ? 5000 : windows;
    st = crpfb_calibrate(&det, &cal, win, wlen, r->metrics, work, workb, &gev, gthr, ethr);
    if (st != CRPFB_OK) {
        logmsg("%s: calibrate: %s\n", s->name, crpfb_status_str(st));
        return 1;
    }
    memset(&r->e, 0, sizeof r->e);
    r->e.name = s->name;
    r->e.cfg = cfg;
    r->e.noise_shape = s->shape;
    r->e.noise_seed = TABLE_NOISE_SEED;
    r->e.first_window = 0;
    r->e.windows = windows;
    r->e.gev_windows = windows;
    r->e.real_size = (uint32_t)sizeof(crpfb_real);
    r->e.mu = (float)gev.mu;
    r->e.sigma = (float)gev.sigma;
    r->e.xi = (float)gev.xi;
    r->e.nll = gev.nll;
    memcpy(r->e.cov, gev.cov, sizeof r->e.cov);
    r->e.n_pfa = N_PFA;
    for (i = 0; i < N_PFA; i++) {
        r->e.pfa[i] = table_pfa[i];
        r->e.gev[i] = (float)gthr[i];
        r->e.emp[i] = (double)windows * table_pfa[i] >= 100.0 * (1 - 1e-12) ? (float)ethr[i] : NAN;
    }
    r->e.n_check = CRPFB_TABLE_CHECK;
    for (i = 0; i < CRPFB_TABLE_CHECK; i++) r->e.check[i] = (float)r->metrics[i];
    r->n = windows;
    logmsg("%s: mu %.6f sigma %.6f xi %.6f (se %.2g %.2g %.2g) nll %.6f, %u windows, %.1f s\n",
           s->name, (double)gev.mu, (double)gev.sigma, (double)gev.xi, gev.se_mu, gev.se_sigma,
           gev.se_xi, gev.nll, windows, now() - ps.t0);
    for (i = 0; i < N_PFA; i++)
        logmsg("  pfa %g: GEV %.6f  empirical %.6f\n", table_pfa[i], (double)r->e.gev[i],
               (double)r->e.emp[i]);
    free(ws);
    free(win);
    free(work);
    return 0;
}

/* Fig. 14: GEV thresholds from disjoint groups of m metrics */
static void fig14(const result *r)
{
    static const size_t sizes[] = {100, 200, 500, 1000, 1500, 3000, 5000, 10000};
    size_t si;
    void *work = malloc(crpfb_gev_fit_work_bytes(10000));
    logmsg("Fig. 14 (%s, %zu windows): empirical threshold of all windows: pfa 1e-2 %.6f, "
           "1e-3 %.6f\n",
           r->e.name, r->n, (double)r->e.emp[0], (double)r->e.emp[1]);
    for (si = 0; si < sizeof(sizes) / sizeof(sizes[0]); si++) {
        size_t m = sizes[si], groups = r->n / m, g, ok = 0, nc = 0;
        double s2 = 0, s3 = 0, q2 = 0, q3 = 0;
        for (g = 0; g < groups; g++) {
            crpfb_gev gev;
            crpfb_real v2, v3;
            crpfb_status st =
                crpfb_gev_fit(r->metrics + g * m, m, work, crpfb_gev_fit_work_bytes(m), &gev);
            if (st == CRPFB_E_GEV_NO_CONVERGENCE) nc++;
            if (st != CRPFB_OK) continue;
            crpfb_gev_threshold(&gev, 1e-2, &v2);
            crpfb_gev_threshold(&gev, 1e-3, &v3);
            s2 += v2;
            s3 += v3;
            q2 += (double)v2 * v2;
            q3 += (double)v3 * v3;
            ok++;
        }
        if (ok == 0) continue;
        s2 /= (double)ok;
        s3 /= (double)ok;
        logmsg("  m = %5zu: %3zu fits (%zu not converged): GEV pfa 1e-2 mean %.6f sd %.6f | "
               "1e-3 mean %.6f sd %.6f\n",
               m, ok, nc, s2, sqrt(fmax(q2 / (double)ok - s2 * s2, 0)), s3,
               sqrt(fmax(q3 / (double)ok - s3 * s3, 0)));
    }
    free(work);
}

static void print_hexf(FILE *f, float v)
{
    if (isnan(v))
        fputs("NAN", f);
    else
        fprintf(f, "%af", (double)v);
}

static void write_entry(FILE *f, const crpfb_threshold_entry *e)
{
    const crpfb_config *c = &e->cfg;
    uint32_t i;
    int a, b;
    fprintf(f, "    {\"%s\",\n", e->name);
    fprintf(f, "     {.sample_rate = %a, .samples_per_sub = %u, .subs_per_block = %u, .blocks = %u,\n",
            c->sample_rate, c->samples_per_sub, c->subs_per_block, c->blocks);
    fprintf(f, "      .filters = %u, .particles = %u, .f_min = %a, .f_max = %a,\n", c->filters,
            c->particles, c->f_min, c->f_max);
    fprintf(f, "      .c_min = %a, .c_max = %a, .prior = %d, .sigma_v = %a, .q = %u,\n", c->c_min,
            c->c_max, (int)c->prior, c->sigma_v, c->q);
    fprintf(f, "      .seed = %lluu", (unsigned long long)c->seed);
    if (c->evaluation != CRPFB_EVAL_EXACT || c->grid.df != 0 || c->grid.dc != 0)
        fprintf(f, ", .evaluation = %d, .grid.df = %a, .grid.dc = %a", (int)c->evaluation,
                c->grid.df, c->grid.dc);
    if (c->front_end.shape != 0)
        fprintf(f, ", .front_end.shape = %a", c->front_end.shape);
    if (c->front_end.adaptive != 0)
        fprintf(f, ",\n      .front_end.adaptive = %u", c->front_end.adaptive);
    if (c->followup.candidates != 0) {
        fprintf(f, ",\n      .followup = {.candidates = %u, .spans = %u, .freq_cells = %u, "
                   ".chirp_cells = %u, .levels = %u, .whole = %u, .bank_weight = %a",
                c->followup.candidates, c->followup.spans, c->followup.freq_cells,
                c->followup.chirp_cells, c->followup.levels, c->followup.whole,
                c->followup.bank_weight);
        if (c->followup.keep != 0) /* (older entries: no pruning, no field) */
            fprintf(f, ", .keep = %u", c->followup.keep);
        fputc('}', f);
    }
    fputs("},\n", f);
    fprintf(f, "     %a, 0x%llxu, %lluu, %uu, %uu, %uu,\n", e->noise_shape,
            (unsigned long long)e->noise_seed, (unsigned long long)e->first_window, e->windows,
            e->gev_windows, e->real_size);
    fprintf(f, "     /* mu %.7g sigma %.7g xi %.7g nll %.10g */\n     ", (double)e->mu,
            (double)e->sigma, (double)e->xi, e->nll);
    print_hexf(f, e->mu);
    fputs(", ", f);
    print_hexf(f, e->sigma);
    fputs(", ", f);
    print_hexf(f, e->xi);
    fprintf(f, ", %a,\n     {", e->nll);
    for (a = 0; a < 3; a++) {
        fputs("{", f);
        for (b = 0; b < 3; b++) fprintf(f, "%a%s", e->cov[a][b], b < 2 ? ", " : "");
        fputs(a < 2 ? "}, " : "}},\n", f);
    }
    fprintf(f, "     %u,\n     {", e->n_pfa);
    for (i = 0; i < e->n_pfa; i++) fprintf(f, "%g%s", e->pfa[i], i + 1 < e->n_pfa ? ", " : "},\n");
    fputs("     /* GEV:", f);
    for (i = 0; i < e->n_pfa; i++) fprintf(f, " %.7g", (double)e->gev[i]);
    fputs(" */\n     {", f);
    for (i = 0; i < e->n_pfa; i++) {
        print_hexf(f, e->gev[i]);
        fputs(i + 1 < e->n_pfa ? ", " : "},\n", f);
    }
    fputs("     /* empirical:", f);
    for (i = 0; i < e->n_pfa; i++) fprintf(f, " %.7g", (double)e->emp[i]);
    fputs(" */\n     {", f);
    for (i = 0; i < e->n_pfa; i++) {
        print_hexf(f, e->emp[i]);
        fputs(i + 1 < e->n_pfa ? ", " : "},\n", f);
    }
    fprintf(f, "     %u,\n     {", e->n_check);
    for (i = 0; i < e->n_check; i++) {
        print_hexf(f, e->check[i]);
        fputs(i + 1 < e->n_check ? ", " : "}},\n", f);
    }
}

static char *frag_text[N_SPECS];
static size_t frag_len[N_SPECS], frag_text_n;

static void frag_path(char *path, size_t size, const char *dir, const char *name)
{
    char nm[64];
    size_t j;
    for (j = 0; name[j] && j < sizeof nm - 1; j++) nm[j] = name[j] == '/' ? '_' : name[j];
    nm[j] = 0;
    snprintf(path, size, "%s/%s.inc", dir, nm);
}

static int same_bits_f(float a, float b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static int compare_entry(const crpfb_threshold_entry *a, const crpfb_threshold_entry *t)
{
    uint32_t i;
    int bad = 0;
    bad |= !same_bits_f(a->mu, t->mu) || !same_bits_f(a->sigma, t->sigma) ||
           !same_bits_f(a->xi, t->xi);
    bad |= a->nll != t->nll || a->windows != t->windows || a->n_pfa != t->n_pfa;
    for (i = 0; i < a->n_pfa && i < CRPFB_TABLE_MAX_PFA; i++)
        bad |= !same_bits_f(a->gev[i], t->gev[i]) || !same_bits_f(a->emp[i], t->emp[i]);
    for (i = 0; i < CRPFB_TABLE_CHECK; i++) bad |= !same_bits_f(a->check[i], t->check[i]);
    return bad;
}

int main(int argc, char **argv)
{
    const char *out = NULL, *only = NULL, *check = NULL, *psi_dir = NULL, *logpath = NULL;
    const char *frag_dir = NULL;
    int assemble = 0;
    unsigned threads = 1, scale = 1;
    int do_fig14 = 0, i;
    size_t k, n_done = 0;
    static result res[N_SPECS];
    FILE *f;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc)
            threads = (unsigned)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else if (!strcmp(argv[i], "--scale") && i + 1 < argc)
            scale = (unsigned)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--check") && i + 1 < argc)
            check = argv[++i];
        else if (!strcmp(argv[i], "--kernel") && i + 1 < argc) {
            const char *name = argv[++i];
            int kk;
            for (kk = 1; kk < CRPFB_KERNEL_COUNT; kk++)
                if (!strcmp(name, crpfb_kernel_name((crpfb_kernel)kk))) break;
            if (kk == CRPFB_KERNEL_COUNT || !crpfb_kernel_available((crpfb_kernel)kk)) {
                fprintf(stderr, "--kernel %s: not a kernel this CPU and build have\n", name);
                return 2;
            }
            table_kernel = (crpfb_kernel)kk;
        }
        else if (!strcmp(argv[i], "--psi-dir") && i + 1 < argc)
            psi_dir = argv[++i];
        else if (!strcmp(argv[i], "--log") && i + 1 < argc)
            logpath = argv[++i];
        else if (!strcmp(argv[i], "--fig14"))
            do_fig14 = 1;
        else if (!strcmp(argv[i], "--frag-dir") && i + 1 < argc)
            frag_dir = argv[++i];
        else if (!strcmp(argv[i], "--assemble") && i + 1 < argc) {
            frag_dir = argv[++i];
            assemble = 1;
        }
        else {
            fprintf(stderr, "usage: %s [--out FILE] [--threads T] [--only NAME] [--scale S] "
                            "[--log FILE] [--psi-dir DIR] [--check NAME] [--kernel NAME] [--fig14] [--frag-dir DIR] "
                            "[--assemble DIR]\n", argv[0]);
            return 2;
        }
    }
    if (scale < 1) scale = 1;
    if (logpath != NULL) logf_ = fopen(logpath, "a");

    if (check != NULL) {
        const crpfb_threshold_entry *t = NULL;
        for (k = 0; k < crpfb_threshold_table_size(); k++)
            if (!strcmp(crpfb_threshold_table_entry(k)->name, check)) t = crpfb_threshold_table_entry(k);
        for (k = 0; k < N_SPECS; k++)
            if (!strcmp(specs[k].name, check)) break;
        if (t == NULL || k == N_SPECS) {
            fprintf(stderr, "no entry %s\n", check);
            return 1;
        }
        if (t->real_size != sizeof(crpfb_real)) {
            printf("threshold table check %s: skipped (table made with %u-byte reals)\n", check,
                   t->real_size);
            return 0;
        }
        if (run_entry(&specs[k], t->windows, threads, &res[0])) return 1;
        if (compare_entry(&res[0].e, t)) {
            printf("threshold table check %s: DIFFERS from the committed table\n", check);
            write_entry(stdout, &res[0].e);
            return 1;
        }
        printf("threshold table check %s: identical to the committed table\n", check);
        return 0;
    }

    for (k = 0; k < N_SPECS; k++) {
        if (assemble) break;
        if (only != NULL && strcmp(only, specs[k].name)) continue;
        /* --scale shortens the big entries only; the small one stays as the tests check it */
        if (run_entry(&specs[k], specs[k].windows >= 50000 ? specs[k].windows / scale : specs[k].windows,
                      threads, &res[k]))
            return 1;
        n_done++;
        if (psi_dir != NULL) {
            char path[1024], name[64];
            size_t j;
            FILE *pf;
            for (j = 0; specs[k].name[j] && j < sizeof name - 1; j++)
                name[j] = specs[k].name[j] == '/' ? '_' : specs[k].name[j];
            name[j] = 0;
            snprintf(path, sizeof path, "%s/%s.f32", psi_dir, name);
            pf = fopen(path, "wb");
            if (pf != NULL) {
                for (j = 0; j < res[k].n; j++) {
                    float v = (float)res[k].metrics[j];
                    fwrite(&v, sizeof v, 1, pf);
                }
                fclose(pf);
            } else {
                logmsg("cannot write %s: %s\n", path, strerror(errno));
            }
        }
        if (do_fig14 && !strcmp(specs[k].name, "sim2/cgg0.5")) fig14(&res[k]);
        if (frag_dir != NULL) {
            char path[1024];
            FILE *ff;
            frag_path(path, sizeof path, frag_dir, specs[k].name);
            ff = fopen(path, "w");
            if (ff == NULL) {
                logmsg("cannot write %s\n", path);
                return 1;
            }
            {
                int a;
                fputs("    /* computed by:", ff);
                for (a = 0; a < argc; a++) fprintf(ff, " %s", argv[a]);
                fputs(" */\n", ff);
            }
            write_entry(ff, &res[k].e);
            fclose(ff);
        }
    }
    /* entries computed by earlier runs (--frag-dir / --assemble) */
    frag_text_n = 0;
    if (frag_dir != NULL)
        for (k = 0; k < N_SPECS; k++) {
            char path[1024];
            FILE *ff;
            if (res[k].metrics != NULL) continue;
            if (only != NULL && !assemble) continue;
            frag_path(path, sizeof path, frag_dir, specs[k].name);
            ff = fopen(path, "r");
            if (ff == NULL) continue;
            frag_text[k] = malloc(1 << 16);
            frag_len[k] = fread(frag_text[k], 1, (1 << 16) - 1, ff);
            frag_text[k][frag_len[k]] = 0;
            fclose(ff);
            frag_text_n++;
        }
    n_done += frag_text_n;
    if (only != NULL && !assemble && frag_dir != NULL) return 0; /* fragment only */

    f = out != NULL ? fopen(out, "w") : stdout;
    if (f == NULL) {
        fprintf(stderr, "cannot write %s\n", out);
        return 1;
    }
    fputs("/*\n * threshold_table.c - precomputed detection thresholds (generated, do not edit).\n *\n"
          " * Made by:  make threshold-table\n"
          " * which runs: gen_threshold_table --threads 1 --fig14 --log LOG --out src/stats/threshold_table.c\n"
          " * (or, entry by entry, gen_threshold_table --only NAME --frag-dir DIR for each\n"
          " * entry, then gen_threshold_table --assemble DIR --out src/stats/threshold_table.c:\n"
          " * the same bits). This file was written by: ", f);
    for (i = 0; i < argc; i++) fprintf(f, "%s%s", i ? " " : "", argv[i]);
    fprintf(f, "\n *\n * Each entry: the detector configuration, run on noise-only windows\n"
               " * 0 .. windows-1 of crpfb_noise_cgg(0x%llx, window, shape) (shape 0:\n"
               " * crpfb_noise_cgg_mix) by crpfb_calibrate;\n"
               " * GEV fitted to all metrics; GEV thresholds for pfa 1e-2 .. 1e-6; empirical\n"
               " * ones (crpfb_threshold_empirical) where windows * pfa >= 100, else NAN;\n"
               " * check = metrics of the first %d windows. Values are hexadecimal floats of\n"
               " * the float build (real_size %u), decimal in the comments.\n */\n",
            TABLE_NOISE_SEED, CRPFB_TABLE_CHECK, (unsigned)sizeof(crpfb_real));
    fputs("#include <math.h>\n\n#include \"crpfb/crpfb_threshold.h\"\n#include \"stats/threshold_table.h\"\n\n", f);
    fprintf(f, "const crpfb_threshold_entry crpfb__threshold_table[%zu] = {\n", n_done ? n_done : 1);
    for (k = 0; k < N_SPECS; k++) {
        if (res[k].metrics != NULL)
            write_entry(f, &res[k].e);
        else if (frag_text[k] != NULL)
            fputs(frag_text[k], f);
    }
    if (n_done == 0) fputs("    {0}\n", f);
    fprintf(f, "};\n\nconst size_t crpfb__threshold_table_n = %zu;\n", n_done);
    if (f != stdout) fclose(f);
    return 0;
}
