/*
 * fuzz_process.c - libFuzzer target for crpfb_process on arbitrary bytes read
 * as samples: NaN, Inf, denormals, huge values, wrong lengths.
 *
 * The first bytes pick a small valid configuration (L, K, P, M, N, prior,
 * sigma_v, q, seed); the next byte picks how the rest becomes a window:
 *   0: raw float bits, length = what is left / 8 complex samples (any length)
 *   1: raw float bits, exactly the window length (cycled, zero-padded)
 *   2: each byte picks an interesting float (NaN, +-Inf, denormals, 3.4e38, ...)
 *   3: unit-variance noise with a few samples overwritten from the bytes
 *
 * Properties (a violation aborts):
 *   - a wrong length is refused with CRPFB_E_WINDOW_LENGTH, a non-finite
 *     sample with CRPFB_E_NONFINITE_INPUT, one beyond +-CRPFB_SAMPLE_MAX
 *     with CRPFB_E_INPUT_RANGE; any other status is an error;
 *   - a window of the right length inside the workspace is refused with
 *     CRPFB_E_WINDOW_OVERLAP;
 *   - after a refusal the detector, the whole workspace and *out are
 *     byte-for-byte unchanged (snapshots), and the previous result still
 *     reads back;
 *   - an accepted window gives winners in range, a metric that is the sum of
 *     the local metrics, local <= ||z_k||^2 (Cauchy-Schwarz), all finite;
 *     processing it again gives identical output;
 *   - the accessors refuse out-of-range blocks and filters with a status.
 */
#include "fuzz_common.h"
#include "crpfb/crpfb_noise.h"

#define MAX_WIN 1024u

static unsigned char ws[1u << 16] __attribute__((aligned(64)));
static unsigned char ws_snap[sizeof ws];
static crpfb_real z[2 * (MAX_WIN + 64)];
static crpfb_real tmp[MAX_WIN + 64];

static void make_config(fz_reader *r, crpfb_config *c)
{
    static const double rates[] = {512.0, 1.0, 1000.0, 8000.0, 44100.0, 1e6};
    static const double sig[] = {0.0, 5.0, 1.0, 50.0, 1e-3};
    uint8_t a = fz_u8(r), b = fz_u8(r), d = fz_u8(r);
    memset(c, 0, sizeof *c); /* padding too: the detector keeps a copy that is compared bytewise */
    crpfb_config_sim2(c);
    c->samples_per_sub = 1u + (a & 15u);             /* 1..16 */
    c->subs_per_block = 1u + ((a >> 4) & 3u);        /* 1..4 */
    c->blocks = 1u + (b & 3u) % 3u;                  /* 1..3 */
    c->filters = 1u + ((b >> 2) & 15u);              /* 1..16 */
    c->particles = (d & 1u) ? 1u + ((d >> 1) & 3u) : 1u; /* 1..4 */
    c->prior = (int32_t)((d >> 4) & 3u);
    if (c->blocks > 1 && (d & 0x40u)) c->prior = CRPFB_PRIOR_COND3;
    c->sample_rate = rates[(a ^ b) % 6u];
    c->sigma_v = sig[d % 5u];
    c->q = 1u + (b >> 7) * 9u;                      /* 1 or 10 */
    c->seed = fz_u8(r);
    {
        const uint8_t e = fz_u8(r); /* the front end and the follow-up */
        if (e & 1u)
            c->front_end.shape = (e & 2u) ? 0.5 : 0.5 + (double)(e >> 2) / 128.0;
        if ((e & 0x80u) && c->particles == 1) {
            c->followup.candidates = 1u + ((e >> 3) & 1u) < c->filters ? 1u + ((e >> 3) & 1u) : c->filters;
            c->followup.spans = 1;
            c->followup.levels = 1u + (c->subs_per_block % 2u == 0 ? (e >> 4) & 1u : 0u);
            c->followup.whole = (e >> 5) & 1u;
            c->followup.freq_cells = 2;
            c->followup.chirp_cells = 1;
            c->followup.bank_weight = (e & 0x40u) ? 1.0 : 0.0;
        }
    }
}

static int all_finite_bounded(const crpfb_real *x, size_t n2, double bound, int *finite)
{
    size_t i;
    int bounded = 1;
    *finite = 1;
    for (i = 0; i < n2; i++) {
        if (!isfinite(x[i])) *finite = 0;
        else if (fabs((double)x[i]) > bound) bounded = 0;
    }
    return bounded && *finite;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    crpfb_config cfg;
    crpfb_detector det, det_snap;
    crpfb_result res, res_snap, res0;
    double bound = (double)CRPFB_SAMPLE_MAX;
    crpfb_status st;
    size_t wl, need, n = 0, i, P, K;
    uint8_t mode;
    int finite, bounded;

    r.p = data;
    r.n = size;
    make_config(&r, &cfg);
    if (crpfb_config_check(&cfg) != CRPFB_OK) return 0; /* config fuzzing is fuzz_config's job */
    wl = crpfb_window_length(&cfg);
    need = crpfb_workspace_size(&cfg);
    FZ_CHECK(need > 0 && need <= sizeof ws, "workspace %zu", need);
    FZ_CHECK(wl <= MAX_WIN, "window %zu", wl);
    P = cfg.blocks;
    K = cfg.subs_per_block;

    st = crpfb_init(&det, &cfg, ws, need, NULL);
    FZ_CHECK(st == CRPFB_OK, "init %s", crpfb_status_str(st));

    /* processing before any window */
    {
        const crpfb_real *costs = NULL;
        st = crpfb_filter_costs(&det, 0, &costs);
        FZ_CHECK(fz_status_defined(st), "filter_costs before a window: %d", (int)st);
    }

    mode = fz_u8(&r) & 3u;
    memset(z, 0, (2 * MAX_WIN + 64) * sizeof *z);
    switch (mode) {
    case 0:
        n = r.n / 8u;
        if (n > MAX_WIN + 32) n = MAX_WIN + 32;
        for (i = 0; i < 2 * n; i++) z[i] = fz_f32_raw(&r);
        break;
    case 1:
        n = wl;
        if (r.n > 0) {
            size_t avail = r.n / 4u;
            const uint8_t *p0 = r.p;
            for (i = 0; i < 2 * n && avail > 0; i++) {
                uint32_t bits;
                size_t k = (i % avail) * 4u;
                memcpy(&bits, p0 + k, 4);
                memcpy(&z[i], &bits, 4);
            }
        }
        break;
    case 2:
        n = wl;
        for (i = 0; i < 2 * n && r.n > 0; i++) z[i] = fz_interesting_float(fz_u8(&r));
        break;
    default:
        n = wl;
        {
            static crpfb_real noise[2 * MAX_WIN];
            static int have_noise = 0;
            if (!have_noise) {
                (void)crpfb_noise_gaussian(777u, 0, noise, MAX_WIN);
                have_noise = 1;
            }
            memcpy(z, noise, 2 * n * sizeof *z);
        }
        while (r.n >= 3) {
            size_t at = ((size_t)fz_u8(&r) << 8 | fz_u8(&r)) % (2 * n);
            z[at] = fz_interesting_float(fz_u8(&r));
        }
        break;
    }
    bounded = all_finite_bounded(z, 2 * n, bound, &finite);

    /* a first, valid window so that there is a previous result to preserve */
    {
        static crpfb_real ok_win[2 * MAX_WIN];
        static int have_ok_win = 0;
        if (!have_ok_win) {
            (void)crpfb_noise_gaussian(12345u, 0, ok_win, MAX_WIN);
            have_ok_win = 1;
        }
        st = crpfb_process(&det, ok_win, wl, &res0);
        FZ_CHECK(st == CRPFB_OK, "baseline window: %s", crpfb_status_str(st));
    }

    memcpy(ws_snap, ws, need);
    memcpy(&det_snap, &det, sizeof det);
    memset(&res, 0x3C, sizeof res);
    memcpy(&res_snap, &res, sizeof res);

    /* the same length from inside the workspace: refused, nothing changed */
    if (size > 0) {
        size_t at = ((size_t)data[size - 1] * 8u) % need & ~(sizeof(crpfb_real) - 1u);
        st = crpfb_process(&det, (const crpfb_real *)(const void *)(ws + at), wl, &res);
        FZ_CHECK(st == CRPFB_E_WINDOW_OVERLAP, "window inside the workspace: %s",
                 crpfb_status_str(st));
        FZ_CHECK(memcmp(ws_snap, ws, need) == 0, "overlap refusal changed the workspace");
        FZ_CHECK(memcmp(&det_snap, &det, sizeof det) == 0, "overlap refusal changed the detector");
        FZ_CHECK(memcmp(&res_snap, &res, sizeof res) == 0, "overlap refusal changed *out");
    }

    st = crpfb_process(&det, z, n, &res);
    FZ_CHECK(fz_status_defined(st), "status %d", (int)st);
    if (n != wl) {
        FZ_CHECK(st == CRPFB_E_WINDOW_LENGTH, "length %zu of %zu: %s", n, wl, crpfb_status_str(st));
    } else if (!finite) {
        FZ_CHECK(st == CRPFB_E_NONFINITE_INPUT, "non-finite window: %s", crpfb_status_str(st));
    } else if (!bounded) {
        FZ_CHECK(st == CRPFB_E_INPUT_RANGE, "a sample beyond CRPFB_SAMPLE_MAX: %s", crpfb_status_str(st));
    } else {
        FZ_CHECK(st == CRPFB_OK, "finite window of the right length: %s", crpfb_status_str(st));
    }

    if (st != CRPFB_OK) {
        const crpfb_real *costs = NULL;
        FZ_CHECK(memcmp(ws_snap, ws, need) == 0, "refusal %s changed the workspace", crpfb_status_str(st));
        FZ_CHECK(memcmp(&det_snap, &det, sizeof det) == 0, "refusal changed the detector");
        FZ_CHECK(memcmp(&res_snap, &res, sizeof res) == 0, "refusal changed *out");
        st = crpfb_filter_costs(&det, 0, &costs);
        FZ_CHECK(st == CRPFB_OK && costs != NULL, "previous result lost: %s", crpfb_status_str(st));
        return 0;
    }

    FZ_CHECK(res.blocks == P && res.subs_per_block == K, "shape");
    {
        double sum = 0.0;
        for (i = 0; i < P; i++)
            FZ_CHECK(res.winner[i] < cfg.filters, "winner %u", (unsigned)res.winner[i]);
        for (i = 0; i < P * K; i++) sum += (double)res.local[i];
        if (bounded) {
            size_t L = cfg.samples_per_sub, k, j;
            /* a front end scales the window to unit mean power: a subinterval
             * then holds at most the window's n */
            const int front = cfg.front_end.shape > 0.0 && cfg.front_end.shape < 1.0;
            FZ_CHECK(isfinite(res.metric), "metric %g for bounded input", res.metric);
            if (cfg.followup.candidates == 0)
                FZ_CHECK(fabs(sum - res.metric) <= 1e-4 * (fabs(res.metric) + 1e-30) + 1e-30,
                         "metric %.9g != sum of local %.9g", res.metric, sum);
            else /* the follow-up's score is a sum of powers, >= 0, plus the weighted
                  * Psi of the bank's winner; local now holds the refined track's
                  * metrics, not the bank's, so only the sign can be checked here */
                FZ_CHECK(res.metric >= 0.0, "metric %.9g below 0 with the follow-up", res.metric);
            for (k = 0; k < P * K; k++) {
                double e = 0.0;
                for (j = 0; j < L; j++) {
                    double re = z[2 * (k * L + j)], im = z[2 * (k * L + j) + 1];
                    e += re * re + im * im;
                }
                if (front)
                    e = (double)n;
                FZ_CHECK(isfinite(res.local[k]) && res.local[k] >= -1e-6 * e &&
                             res.local[k] <= e * (1.0 + 1e-3) + 1e-30,
                         "local[%zu] = %.9g, energy %.9g", k, (double)res.local[k], e);
                FZ_CHECK(isfinite(res.freq[k]) && isfinite(res.chirp[k]), "track[%zu] not finite", k);
            }
        }
    }
    /* the same window again: identical output */
    {
        double m1 = res.metric;
        uint32_t w0 = res.winner[0];
        crpfb_result res2;
        st = crpfb_process(&det, z, n, &res2);
        FZ_CHECK(st == CRPFB_OK, "second run %s", crpfb_status_str(st));
        FZ_CHECK(memcmp(&m1, &res2.metric, sizeof m1) == 0 && w0 == res2.winner[0],
                 "not deterministic: %.17g vs %.17g", m1, res2.metric);
    }
    /* accessors with fuzzed indices */
    {
        uint32_t p = fz_u8(&r), m = fz_u8(&r);
        const crpfb_real *costs;
        crpfb_real fr[8], ch[8];
        st = crpfb_filter_costs(&det, p, &costs);
        FZ_CHECK(p < P ? st == CRPFB_OK : st != CRPFB_OK, "filter_costs(%u): %s", (unsigned)p,
                 crpfb_status_str(st));
        st = crpfb_filter_trajectory(&det, p, m, fr, ch);
        FZ_CHECK(fz_status_defined(st), "trajectory status %d", (int)st);
        if (cfg.particles > 1 || p >= P || m >= cfg.filters)
            FZ_CHECK(st != CRPFB_OK, "trajectory accepted p=%u m=%u N=%u", (unsigned)p, (unsigned)m,
                     (unsigned)cfg.particles);
        st = crpfb_track_ifreq(&det, &res, tmp, wl);
        FZ_CHECK(st == CRPFB_OK, "if_curve: %s", crpfb_status_str(st));
        st = crpfb_track_ifreq(&det, &res, tmp, wl + 1);
        FZ_CHECK(st != CRPFB_OK && fz_status_defined(st), "if_curve accepted a wrong length");
    }
    return 0;
}
