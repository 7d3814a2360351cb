/*
 * followup.c - coherent follow-up of the bank's best candidates (N = 1).
 *
 * The bank's filters follow random piecewise-LFM trajectories, so the best of
 * them lies near the signal's IF but each subinterval is scored on its own
 * (incoherently). The follow-up takes the R filters of least cost, fits a
 * quadratic to each one's IF over a span of several subintervals, removes
 * that phase from the data and searches a small grid of LFM offsets
 * coherently over the whole span: the span's power integrates the signal
 * coherently over K/S subintervals instead of one, while the small grid (a
 * few hundred cells per span instead of the bank's whole (f, c) plane) keeps
 * the look-elsewhere cost of the noise-only maximum low. Candidates are
 * independent, so threads take whole candidates, each with its own buffers
 * and scratch; the statistic does not depend on the thread count.
 *
 * The best candidate's refined model (the whole block's cubic with
 * followup.whole, else the first level's quadratic per span, each with its
 * best grid offset) then replaces the block's track, local metrics and
 * winner: it is the IF the statistic was scored along, and far closer to
 * the signal's than the bank winner's random walk.
 */
#include <float.h>
#include <math.h>

#include "algo/algo.h"
#include "algo/followup_search.h"
#include "core/limits.h"
#include "kernels/fpenv.h"
#include "math/mathx.h"

#ifdef CRPFB_OPENMP
#include <omp.h>
#endif

/* The follow-up's segment (CRPFB_FOLLOWUP_BYTES): the candidates' indices,
 * costs (then scores) and refined models, and per thread one trajectory,
 * the refined span centres and one dechirped span. */
typedef struct followup_mem {
    uint32_t *idx;       /* R candidates, least cost first */
    crpfb_real *best;    /* their costs, then their scores */
    crpfb_real *model;   /* their refined models, 4 S' reals each (model_spans) */
    crpfb_real *slot;    /* the model of the candidate being scored */
    crpfb_real *f, *c;   /* one candidate's trajectory, K each */
    crpfb_real *fc, *cc; /* the first level's refined IF and chirp at its span centres, K each */
    crpfb_real *y;       /* one dechirped span, 2 Ls reals (the whole block with followup.whole) */
    crpfb_real *scratch; /* the thread's bank scratch (the grid's atoms) */
} followup_mem;

/* Spans S' of the refined model: the whole block (one cubic) with
 * followup.whole, else the first level's spans (a quadratic each). A model
 * is 4 S' reals: per span the IF's polynomial a0 + a1 x + a2 x^2 + a3 x^3,
 * x the time from the span's centre sample. */
static uint32_t model_spans(const crpfb_config *cfg)
{
    return cfg->followup.whole ? 1u : cfg->followup.spans;
}

/* Thread t's view of the segment (placed by crpfb_init). R reals hold the
 * R uint32 indices (a real has at least 4 bytes). */
static followup_mem followup_carve(const crpfb_detector *det, unsigned t)
{
    const crpfb_config *cfg = &det->cfg;
    const size_t R = cfg->followup.candidates, K = cfg->subs_per_block, S = model_spans(cfg);
    const size_t span = (size_t)K * cfg->samples_per_sub / S;
    crpfb_real *const a = (crpfb_real *)det->seg[CRPFB_SEG_FOLLOWUP];
    followup_mem m;
    m.idx = (uint32_t *)(void *)a;
    m.best = a + R;
    m.model = m.slot = a + 2 * R;
    m.f = a + (2 + 4 * S) * R + (size_t)t * (4 * K + 2 * span);
    m.c = m.f + K;
    m.fc = m.c + K;
    m.cc = m.fc + K;
    m.y = m.cc + K;
    m.scratch = crpfb__thread_scratch(det, t);
    return m;
}

/* The R least costs of the block, ascending, lowest index first on ties. */
static uint32_t select_candidates(const crpfb_real *cost, uint32_t M, uint32_t R, uint32_t *idx,
                                  crpfb_real *best)
{
    uint32_t m, n = 0;
    for (m = 0; m < M; m++) {
        uint32_t j;
        if (n == R && !(cost[m] < best[R - 1]))
            continue;
        j = n < R ? n++ : R - 1;
        while (j > 0 && cost[m] < best[j - 1]) { /* insertion keeps ties in index order */
            best[j] = best[j - 1];
            idx[j] = idx[j - 1];
            j--;
        }
        best[j] = cost[m];
        idx[j] = m;
    }
    return n;
}

/* The dechirp's fit and rotation keep many doubles live: kept out of their
 * callers' frames (Cortex-M4 stacks are counted in 512 bytes). */
#if defined(__GNUC__)
#define FOLLOWUP_OWN_FRAME __attribute__((noinline))
#else
#define FOLLOWUP_OWN_FRAME
#endif

/* c = a b for complex doubles (re, im) */
static void cmul(double ar, double ai, double br, double bi, double *cr, double *ci)
{
    *cr = ar * br - ai * bi;
    *ci = ar * bi + ai * br;
}

#define ROTATE_CHAINS 4 /* independent products (the kernel's vector of four doubles) */

#ifndef CRPFB_DOUBLE
/* e^(-2 pi j x) for a chain's seed, out of line: rotate's frame stays
 * within the firmware's 512 bytes. x is wrapped to [-0.5, 0.5] here without
 * libm's floor, the only libm call the M4 best image had left in rotate. */
CRPFB__NOINLINE static void phasor_seed(double x, double *re, double *im)
{
    double sn, co, r = x + 0.5, f = r;
    if (fabs(r) < 4503599627370496.0) { /* below 2^52 r may have a fraction */
        f = (double)(int64_t)r;
        if (f > r)
            f -= 1.0;
    }
    if (!(fabs(x - f) <= 1.0)) { /* x not finite: NaN out, as libm would */
        *re = *im = (x - f) - (x - f);
        return;
    }
    crpfb__sincos_turns_d(x - f, &sn, &co);
    *re = co;
    *im = -sn;
}
#endif

/*
 * y = z exp(-j 2 pi phi) over n samples (y planar: n real parts, then n
 * imaginary parts): phi(t) = the integral from the first sample of the IF
 * a0 + a1 x + a2 x^2 + a3 x^3, x the time from the centre sample (turns).
 * phi is a quartic in the sample index i, so its phasor
 * e(i) = e^{-j 2 pi phi(i)} advances by products: e(i+1) = e(i) r(i), r(i)
 * (the first difference's phasor) times d(i) (the second's), and so on to
 * the constant fourth difference, from five double sin/cos. The samples go
 * in ROTATE_CHAINS interleaved chains (i = 4m + r), each advanced by its
 * stride-4 differences, whose phasors are products of e(0 .. 19); the
 * kernel's chain_rotate runs them. All in double: over a block of 10^3
 * samples the products drift by ~1e-13 turns.
 */
FOLLOWUP_OWN_FRAME static void rotate(const crpfb_detector *det, const crpfb_real *z, uint32_t n, double ts,
                   const double a[4], crpfb_real *y)
{
    const double tc = 0.5 * (double)(n - 1) * ts, x0 = -tc;
    const double phi0 = x0 * (a[0] + x0 * (a[1] / 2 + x0 * (a[2] / 3 + x0 * a[3] / 4)));
    uint32_t i;
#ifdef CRPFB_DOUBLE
    /* the double build: each sample's phase from the polynomial (the chains'
     * rounding grows as i^4 / 24 ulps, ~1e-8 turns over a block: the float
     * build's own rounding, but not the double build's) */
    (void)det;
    (void)cmul;
    for (i = 0; i < n; i++) {
        const double x = (double)i * ts - tc;
        const double turns = x * (a[0] + x * (a[1] / 2 + x * (a[2] / 3 + x * a[3] / 4))) - phi0;
        const crpfb_real zr = z[2 * i], zi = z[2 * i + 1];
        crpfb_real sn, co;
        crpfb__sincos_turns((crpfb_real)(turns - floor(turns + 0.5)), &sn, &co);
        y[i] = zr * co + zi * sn;
        y[n + i] = zi * co - zr * sn;
    }
#else
    /* per level l (e, then its differences) the chains' real parts, then
     * imaginary: st[2 R l + r], st[2 R l + R + r] (R = ROTATE_CHAINS) */
    double u[5][2], st[5 * 2 * ROTATE_CHAINS];
    int k, l, r;
    for (k = 0; k < 5; k++) { /* phi at samples 0..4 */
        const double x = (double)k * ts - tc;
        u[k][0] = x * (a[0] + x * (a[1] / 2 + x * (a[2] / 3 + x * a[3] / 4))) - phi0;
    }
    for (l = 1; l < 5; l++) /* its unit differences at 0, in place */
        for (k = 4; k >= l; k--)
            u[k][0] -= u[k - 1][0];
    for (k = 0; k < 5; k++) { /* their phasors */
        phasor_seed(u[k][0], &u[k][0], &u[k][1]);
    }
    for (i = 0; i < 5 * ROTATE_CHAINS; i++) { /* e(i), i < 20, by unit steps, into st[i / 4] */
        st[2 * ROTATE_CHAINS * (i / ROTATE_CHAINS) + i % ROTATE_CHAINS] = u[0][0];
        st[2 * ROTATE_CHAINS * (i / ROTATE_CHAINS) + ROTATE_CHAINS + i % ROTATE_CHAINS] = u[0][1];
        for (k = 0; k < 4; k++)
            cmul(u[k][0], u[k][1], u[k + 1][0], u[k + 1][1], &u[k][0], &u[k][1]);
    }
    for (r = 0; r < ROTATE_CHAINS; r++) /* chain r: e(r + 4k) to its stride-4 differences */
        for (l = 1; l < 5; l++)
            for (k = 4; k >= l; k--) { /* level k <- level k times conj(level k - 1) */
                double *const hi = st + 2 * ROTATE_CHAINS * k + r, *const lo = hi - 2 * ROTATE_CHAINS;
                cmul(hi[0], hi[ROTATE_CHAINS], lo[0], -lo[ROTATE_CHAINS], &hi[0], &hi[ROTATE_CHAINS]);
            }
    det->kernels->chain_rotate(z, n, st, y);
#endif
}

/*
 * Least-squares quadratic IF(u) = b0 + b1 u + b2 u^2 of the trajectory's
 * per-sample IF over subintervals k0 .. k0+Ks-1, u the time from the span's
 * centre (so the odd moments vanish), then y = z exp(-j 2 pi phi) with
 * phi(t) = integral_0^t IF, t the time from the span's start.
 */
FOLLOWUP_OWN_FRAME static void dechirp(const crpfb_detector *det, const crpfb_real *z, const crpfb_real *f,
                    const crpfb_real *c, uint32_t k0, uint32_t Ks, crpfb_real *y, double fit[4])
{
    const uint32_t L = det->cfg.samples_per_sub, Ls = Ks * L;
    const double ts = 1.0 / det->cfg.sample_rate, tc = 0.5 * (double)(Ls - 1) * ts;
    /* the sums over a subinterval's samples v = m ts, m < L, of v^q
     * (Faulhaber), so that each subinterval costs O(1): its samples are
     * u = e + v from the span's centre, its IF f_k + c_k v */
    const double Lm = (double)L - 1.0, Ld = (double)L;
    const double V1 = ts * Lm * Ld / 2, V2 = ts * ts * Lm * Ld * (2 * Lm + 1) / 6;
    const double V3 = ts * ts * ts * (Lm * Ld / 2) * (Lm * Ld / 2);
    const double V4 = ts * ts * ts * ts * Lm * Ld * (2 * Lm + 1) * (3 * Lm * Lm + 3 * Lm - 1) / 30;
    double S0 = 0, S2 = 0, S4 = 0, T0 = 0, T1 = 0, T2 = 0, b0, b1, b2, d;
    uint32_t k;
    for (k = k0; k < k0 + Ks; k++) {
        const double e = (double)(k - k0) * Ld * ts - tc, fk = (double)f[k], ck = (double)c[k];
        const double u1 = Ld * e + V1;                          /* sum of u */
        const double u2 = Ld * e * e + 2 * e * V1 + V2;         /* of u^2 */
        const double w1 = e * V1 + V2, w2 = e * e * V1 + 2 * e * V2 + V3; /* of v u, v u^2 */
        S0 += Ld;
        S2 += u2;
        S4 += Ld * e * e * e * e + 4 * e * e * e * V1 + 6 * e * e * V2 + 4 * e * V3 + V4;
        T0 += Ld * fk + ck * V1;
        T1 += fk * u1 + ck * w1;
        T2 += fk * u2 + ck * w2;
    }
    d = S0 * S4 - S2 * S2;
    b1 = S2 > 0.0 ? T1 / S2 : 0.0; /* spans of 1 or 2 samples fit a line or a constant */
    if (d > 0.0) {
        b0 = (T0 * S4 - S2 * T2) / d;
        b2 = (S0 * T2 - S2 * T0) / d;
    } else {
        b0 = T0 / S0;
        b2 = 0.0;
    }
    fit[0] = b0; /* the fit's IF, slope and curvature at the span's centre */
    fit[1] = b1;
    fit[2] = b2;
    fit[3] = 0.0;
    rotate(det, z, Ls, ts, fit, y);
}

/* The largest |<y, h(df - dc T_s/2, dc)>|^2 over the grid (tabled:
 * followup_search.c); the best cell's IF offset at the span's centre
 * sample, df - dc ts/2, and its dc go to *df_c, *dc_c. */
static crpfb_real grid_max(const crpfb_detector *det, const crpfb_real *scratch, const crpfb_real *y,
                           uint32_t Ls, double *df_c, double *dc_c)
{
    const crpfb_config *cfg = &det->cfg;
    const crpfb_real ts = det->ts;
    const double Ts = (double)Ls / cfg->sample_rate;
    const double step_f = 0.5 / Ts, step_c = 1.0 / (Ts * Ts);
    const int32_t nf = (int32_t)cfg->followup.freq_cells, nc = (int32_t)cfg->followup.chirp_cells;
    /* the thread: whose bank scratch this is */
    const unsigned t = (unsigned)((size_t)(scratch - det->scratch) / (det->lanes * CRPFB__SCRATCH_ARRAYS));
    uint32_t arg;
    const crpfb_real best = crpfb__followup_search(det, t, y, Ls, &arg);
    *dc_c = step_c * (double)((int32_t)(arg / (uint32_t)(2 * nf + 1)) - nc);
    *df_c = step_f * (double)((int32_t)(arg % (uint32_t)(2 * nf + 1)) - nf) - 0.5 * *dc_c * (double)ts;
    return best;
}

/* One candidate's score at one level: the sum over S spans of the span's
 * best power. With record (the first level), each span's refined IF and
 * chirp at its centre (the fit's plus the best cell's offsets) go to
 * mem->fc, mem->cc, and its refined quadratic to mem->slot[4 s ..] unless
 * the whole block's cubic is the model. */
static crpfb_real level_score(const crpfb_detector *det, const crpfb_real *zb,
                              const followup_mem *mem, uint32_t S, int record)
{
    const uint32_t Ks = det->cfg.subs_per_block / S, Ls = Ks * det->cfg.samples_per_sub;
    crpfb_real sum = 0;
    uint32_t s;
    for (s = 0; s < S; s++) {
        double fit[4], df, dc;
        dechirp(det, zb + (size_t)2 * s * Ls, mem->f, mem->c, s * Ks, Ks, mem->y, fit);
        sum += grid_max(det, mem->scratch, mem->y, Ls, &df, &dc);
        if (record) {
            mem->fc[s] = (crpfb_real)(fit[0] + df);
            mem->cc[s] = (crpfb_real)(fit[1] + dc);
            if (!det->cfg.followup.whole) {
                crpfb_real *const q = mem->slot + 4 * s;
                q[0] = mem->fc[s];
                q[1] = mem->cc[s];
                q[2] = (crpfb_real)fit[2];
                q[3] = 0;
            }
        }
    }
    return sum;
}

/* Solves the n x n system a x = b (n <= 4) by elimination with partial
 * pivoting; returns 0 when it is singular. */
static int solve(double a[4][4], double b[4], int n)
{
    int i, j, k;
    for (k = 0; k < n; k++) {
        int piv = k;
        for (i = k + 1; i < n; i++)
            if (fabs(a[i][k]) > fabs(a[piv][k]))
                piv = i;
        if (!(fabs(a[piv][k]) > 0.0))
            return 0;
        for (j = 0; j < n; j++) {
            double t = a[k][j];
            a[k][j] = a[piv][j];
            a[piv][j] = t;
        }
        {
            double t = b[k];
            b[k] = b[piv];
            b[piv] = t;
        }
        for (i = k + 1; i < n; i++) {
            const double m = a[i][k] / a[k][k];
            for (j = k; j < n; j++)
                a[i][j] -= m * a[k][j];
            b[i] -= m * b[k];
        }
    }
    for (k = n - 1; k >= 0; k--) {
        for (j = k + 1; j < n; j++)
            b[k] -= a[k][j] * b[j];
        b[k] /= a[k][k];
    }
    return 1;
}

/*
 * The whole-block level (followup.whole): the cubic IF a0 + a1 x + a2 x^2 +
 * a3 x^3, x the time from the block's centre, fitted by least squares to the
 * S spans' refined IF values fc and slopes cc at their centres (slopes
 * weighted by half a span, so both are in Hz; S = 2 is Hermite
 * interpolation, S = 1 a straight line), the block dechirped by its
 * integral, and the same grid searched coherently over the whole block.
 * The cubic plus the best cell's offsets goes to mem->slot[0 .. 3] (a
 * singular fit, which scores 0: the first span's IF).
 */
CRPFB__NOINLINE /* its frame (the normal equations) apart from the levels' */
static crpfb_real whole_score(const crpfb_detector *det, const crpfb_real *zb,
                              const followup_mem *mem, uint32_t S)
{
    const uint32_t N = det->cfg.subs_per_block * det->cfg.samples_per_sub, Ls = N / S;
    const double ts = 1.0 / det->cfg.sample_rate, tc = 0.5 * (double)(N - 1) * ts;
    const double w = 0.5 * (double)Ls * ts;
    const int np = S == 1 ? 2 : 4;
    double a[4][4] = {{0}}, b[4] = {0}, df, dc;
    uint32_t s;
    int i, j;
    for (s = 0; s < S; s++) { /* rows x^i (the value) and w i x^(i-1) (the slope) */
        const double x = ((double)s * Ls + 0.5 * (double)(Ls - 1)) * ts - tc;
        double vi = 1.0, di = 0.0;
        for (i = 0; i < np; i++) {
            double vj = 1.0, dj = 0.0;
            for (j = 0; j < np; j++) {
                a[i][j] += vi * vj + di * dj;
                dj = (double)(j + 1) * w * vj;
                vj *= x;
            }
            b[i] += vi * (double)mem->fc[s] + di * w * (double)mem->cc[s];
            di = (double)(i + 1) * w * vi;
            vi *= x;
        }
    }
    if (!solve(a, b, np)) {
        mem->slot[0] = mem->fc[0];
        mem->slot[1] = mem->slot[2] = mem->slot[3] = 0;
        return 0;
    }
    if (np == 2)
        b[2] = b[3] = 0.0;
    rotate(det, zb, N, ts, b, mem->y);
    {
        const crpfb_real score = grid_max(det, mem->scratch, mem->y, N, &df, &dc);
        mem->slot[0] = (crpfb_real)(b[0] + df);
        mem->slot[1] = (crpfb_real)(b[1] + dc);
        mem->slot[2] = (crpfb_real)b[2];
        mem->slot[3] = (crpfb_real)b[3];
        return score;
    }
}

/* With followup.whole the first level's refined span centres (fc, cc) are
 * what the whole level needs of it; a pruned block keeps them in the
 * candidate's model slot (4 reals) between its first level and the rest,
 * when they fit (spans <= 2). Without whole the slot holds the first
 * level's model already. */
static int first_level_kept(const crpfb_config *cfg)
{
    return !cfg->followup.whole || cfg->followup.spans <= 2u;
}

enum { SCORE_FULL, SCORE_FIRST, SCORE_REST };

/* One candidate's score: its levels, and the whole block with
 * followup.whole; its refined model goes to mem->slot (4 S' reals).
 * SCORE_FIRST: the first level alone (followup.keep's ranking), its span
 * centres to the slot when first_level_kept; SCORE_REST: the rest, after
 * that first level whose sum is first (the same total as SCORE_FULL). */
static crpfb_real candidate_score(const crpfb_detector *det, const crpfb_real *zb, uint32_t p,
                                  uint32_t m, const followup_mem *mem, int mode, crpfb_real first)
{
    const crpfb_config *cfg = &det->cfg;
    const uint32_t levels = cfg->followup.levels == 0 ? 1u : cfg->followup.levels, S = cfg->followup.spans;
    const int whole = cfg->followup.whole != 0;
    crpfb_real sum = 0;
    uint32_t l = 0, s;
    crpfb__trajectory(det, p, m, mem->f, mem->c);
    if (mode == SCORE_REST) {
        sum += first;
        for (s = 0; whole && s < S; s++) {
            mem->fc[s] = mem->slot[s];
            mem->cc[s] = mem->slot[S + s];
        }
        l = 1;
    }
    for (; l < levels; l++) { /* spans S, 2S, 4S, ...: coherent lengths T/S, T/2S, ... */
        sum += level_score(det, zb, mem, S << l, l == 0);
        if (mode == SCORE_FIRST) {
            for (s = 0; whole && first_level_kept(cfg) && s < S; s++) {
                mem->slot[s] = mem->fc[s];
                mem->slot[S + s] = mem->cc[s];
            }
            return sum;
        }
    }
    if (whole)
        sum += whole_score(det, zb, mem, S);
    return sum;
}

/* Subinterval k's tangent (f_k, c_k) of a refined model (model_track). */
static void model_tangent(const crpfb_config *cfg, const crpfb_real *model, uint32_t k,
                          double *f, double *c)
{
    const uint32_t L = cfg->samples_per_sub, Ks = cfg->subs_per_block / model_spans(cfg);
    const double ts = 1.0 / cfg->sample_rate, half = 0.5 * (double)(L - 1) * ts;
    const crpfb_real *a = model + 4 * (k / Ks);
    /* the subinterval's centre sample, from the span's */
    const double x = (double)((k % Ks) * L) * ts + half - 0.5 * (double)(Ks * L - 1) * ts;
    const double v = (double)a[0] + x * ((double)a[1] + x * ((double)a[2] + x * (double)a[3]));
    *c = (double)a[1] + x * (2.0 * (double)a[2] + 3.0 * x * (double)a[3]);
    *f = v - *c * half;
}

/*
 * Block p's track from a refined model: in subinterval k, the tangent of
 * the model's IF at the subinterval's centre sample (f_k its value at the
 * first sample, c_k its slope; within max|IF''| ((L-1) ts / 2)^2 / 2 of the
 * model), then the local metric and cost increment along it, as the bank's
 * replay computes them. Returns 0, the bank's track left as it is, when the
 * track would leave the state bounds the configuration's check holds in the
 * real type (crpfb__state_bounds: hundreds of Hz beyond the prior for sim2;
 * only absurd scales reach them).
 */
static int model_track(crpfb_detector *det, const crpfb_real *zb, uint32_t p,
                       const crpfb_real *model, crpfb_real *scratch)
{
    const crpfb_config *cfg = &det->cfg;
    const uint32_t K = cfg->subs_per_block, L = cfg->samples_per_sub;
    crpfb_real *const freq = det->freq + (size_t)p * K, *const chirp = det->chirp + (size_t)p * K;
    crpfb__scratch sc;
    double C, F, f, c;
    uint32_t k;
    size_t j;
    crpfb__state_bounds(cfg, &C, &F);
    for (k = 0; k < K; k++) { /* (NaN fails the comparisons too) */
        model_tangent(cfg, model, k, &f, &c);
        if (!(fabs(f) <= F) || !(fabs(c) <= C))
            return 0;
    }
    crpfb__scratch_at(scratch, det->lanes, &sc);
    for (k = 0; k < K; k++) {
        const crpfb_real E = det->energy[(size_t)p * K + k];
        model_tangent(cfg, model, k, &f, &c);
        freq[k] = (crpfb_real)f;
        chirp[k] = (crpfb_real)c;
        for (j = 0; j < CRPFB_LANES; j++) { /* one whole vector; lane 0 is the track's */
            sc.f[j] = freq[k];
            sc.c[j] = chirp[k];
        }
        det->kernels->lfm_correlate(zb + (size_t)2 * k * L, L, det->ts, sc.f, sc.c, sc.loc,
                                    CRPFB_LANES, &sc.lfm);
        det->local[(size_t)p * K + k] = sc.loc[0];
        det->dcost[(size_t)p * K + k] = E - sc.loc[0];
    }
    return 1;
}

/* The `keep` largest of best[0 .. n) as bits of the result (ties: the lower
 * index), best[] of the others set to 0: they are scored no further. */
static uint64_t keep_best(crpfb_real *best, uint32_t n, uint32_t keep)
{
    uint64_t kept = 0;
    uint32_t k, i, arg;
    for (k = 0; k < keep; k++) { /* (keep < n) */
        for (arg = n, i = 0; i < n; i++)
            if (!(kept >> i & 1u) && (arg == n || best[i] > best[arg]))
                arg = i;
        kept |= (uint64_t)1 << arg;
    }
    for (i = 0; i < n; i++)
        if (!(kept >> i & 1u))
            best[i] = 0;
    return kept;
}

/* Candidate i of the block, in pass 0 (its first level, followup.keep) or
 * pass 1 (the rest when known, else all of it), when kept */
static void score_one(const crpfb_detector *det, const crpfb_real *zb, uint32_t p,
                      const followup_mem *shared, followup_mem *own, long i, int pass, int known,
                      uint64_t kept)
{
    /* (a build without the pruning scores every candidate in full: no mask) */
    if (CRPFB_WITH_FOLLOWUP_KEEP && !(kept >> i & 1u))
        return;
    own->slot = shared->model + (size_t)i * 4u * model_spans(&det->cfg);
    /* the candidate's cost is no longer needed: its score goes there */
    shared->best[i] = candidate_score(det, zb, p, shared->idx[i], own,
                                      !CRPFB_WITH_FOLLOWUP_KEEP ? SCORE_FULL
                                      : pass == 0               ? SCORE_FIRST
                                      : known                   ? SCORE_REST
                                                                : SCORE_FULL,
                                      shared->best[i]);
}

/* Block p's statistic: the best candidate's score over the spans and
 * levels (the R scores and models stay for followup_track). With
 * followup.keep = P < R, all R are scored on the first level and only the P
 * best of them on the other levels. */
static double followup_block(const crpfb_detector *det, const crpfb_real *zb, uint32_t p)
{
    const crpfb_config *cfg = &det->cfg;
    followup_mem shared = followup_carve(det, 0);
    const long n = (long)select_candidates(det->cost + (size_t)p * cfg->filters, cfg->filters,
                                           cfg->followup.candidates, shared.idx, shared.best);
    const int prune = CRPFB_WITH_FOLLOWUP_KEEP && cfg->followup.keep > 0 &&
                      cfg->followup.keep < (uint32_t)n;
    const int known = prune && first_level_kept(cfg); /* the kept candidates' first level is scored */
    uint64_t kept = ~(uint64_t)0;
    crpfb_real top = 0;
    long r;
    int pass;
    for (pass = !prune; pass < 2; pass++) {
#ifdef CRPFB_OPENMP
#pragma omp parallel num_threads(det->threads)
        {
            /* every thread flushes subnormals, like the bank's (the mode is per thread) */
            const crpfb__fpenv env = crpfb__fpenv_enter();
            followup_mem own = followup_carve(det, (unsigned)omp_get_thread_num());
            long i;
#pragma omp for schedule(dynamic, 1)
            for (i = 0; i < n; i++)
                score_one(det, zb, p, &shared, &own, i, pass, known, kept);
            crpfb__fpenv_leave(env);
        }
#else
        for (r = 0; r < n; r++) /* (crpfb_process set this thread's mode) */
            score_one(det, zb, p, &shared, &shared, r, pass, known, kept);
#endif
        if (CRPFB_WITH_FOLLOWUP_KEEP && pass == 0)
            kept = keep_best(shared.best, (uint32_t)n, cfg->followup.keep);
    }
    for (r = 0; r < n; r++)
        if (shared.best[r] > top)
            top = shared.best[r];
    return top;
}

/* The best candidate of block p's followup_block (the first of the
 * largest score) gives the block's track, from its refined model, and its
 * filter is the winner; when every score is 0 (an all-zero block), or the
 * model's track would leave the state bounds, the bank's track stays. (A
 * stage function of its own, apart from the statistic: the two frames
 * together would exceed the Cortex-M4 build's stack budget.) */
static void followup_track(crpfb_detector *det, const crpfb_real *zb, uint32_t p)
{
    const followup_mem shared = followup_carve(det, 0);
    const uint32_t R = det->cfg.followup.candidates; /* all selected: R <= filters */
    crpfb_real top = 0;
    uint32_t r, arg = 0;
    for (r = 0; r < R; r++)
        if (shared.best[r] > top) {
            top = shared.best[r];
            arg = r;
        }
    if (top > 0 &&
        model_track(det, zb, p, shared.model + (size_t)arg * 4u * model_spans(&det->cfg), shared.scratch))
        det->winner[p] = shared.idx[arg];
}

static int followup_active(const crpfb_config *cfg)
{
    return cfg->followup.candidates > 0;
}

/* Its own options, on an algorithm whose one-particle trajectories it can
 * redraw; its grid offsets on its shortest span T_s (chirps up to
 * cells / T_s^2, frequencies up to cells / T_s) and its statistic (the bank's
 * Psi, at most P K L CRPFB_SAMPLE_MAX^2, times bank_weight) must hold in
 * the real type and in double. */
static crpfb_status followup_check(const crpfb_config *cfg, const crpfb__algo *algo)
{
    const crpfb_followup_options *o = &cfg->followup;
    const uint32_t levels = o->levels == 0 ? 1u : o->levels;
    const uint64_t finest = (uint64_t)o->spans << (levels > CRPFB__FOLLOWUP_LEVELS_MAX ? 0u : levels - 1u);
    const double T = (double)cfg->samples_per_sub * cfg->subs_per_block / cfg->sample_rate;
    const double smax = CRPFB_SAMPLE_MAX < CRPFB__REAL_MAX ? CRPFB_SAMPLE_MAX : CRPFB__REAL_MAX;
    const double psi_max = 2.0 * smax * smax * (double)cfg->samples_per_sub *
                           (double)cfg->subs_per_block * (double)cfg->blocks;
    double rate, nf, nc, C, F;
    if (!followup_active(cfg))
        return CRPFB_OK;
    if (levels > CRPFB__FOLLOWUP_LEVELS_MAX || o->spans == 0 || finest > cfg->subs_per_block ||
        cfg->subs_per_block % finest != 0 || !crpfb__finite(o->bank_weight) ||
        o->bank_weight < 0.0 || o->bank_weight > CRPFB_FOLLOWUP_WEIGHT_MAX ||
        !(o->bank_weight * psi_max <= DBL_MAX / 16) || o->candidates > cfg->filters ||
        o->candidates > CRPFB_FOLLOWUP_MAX || cfg->particles != 1 ||
        (CRPFB_WITH_FOLLOWUP_KEEP && o->keep > o->candidates) ||
        o->freq_cells > CRPFB__FOLLOWUP_CELLS_MAX || o->chirp_cells > CRPFB__FOLLOWUP_CELLS_MAX ||
        o->whole > 1u || algo == NULL || !(algo->flags & CRPFB__ALGO_TRAJECTORIES))
        return CRPFB_E_FOLLOWUP;
    if (!CRPFB_WITH_FOLLOWUP_KEEP && o->keep != 0)
        return CRPFB_E_NOT_BUILT;
    rate = (double)o->spans * (double)(1u << (levels - 1u)) / T; /* 1 / T_s */
    nf = o->freq_cells + 1.0;
    nc = o->chirp_cells + 1.0;
    crpfb__state_bounds(cfg, &C, &F);
    if (!crpfb__real_holds(nc * rate * rate) || !crpfb__real_holds((nf + nc) * rate) ||
        !crpfb__real_holds(C + nc * rate * rate))
        return CRPFB_E_REAL_RANGE;
    return CRPFB_OK;
}

/* CRPFB_FOLLOWUP_BYTES: indices, costs and refined models of R candidates,
 * and per thread a trajectory, the refined span centres and the longest
 * span (the block with whole) */
static void followup_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    const uint64_t K = cfg->subs_per_block, S = model_spans(cfg);
    bytes[CRPFB_SEG_FOLLOWUP] =
        ((2u + 4u * S) * (uint64_t)cfg->followup.candidates +
         (uint64_t)CRPFB_MAX_THREADS * (4u * K + 2u * K * cfg->samples_per_sub / S)) *
        sizeof(crpfb_real);
    if (bytes[CRPFB_SEG_FOLLOWUP] > 0) /* then the search's tables and rows (followup_search.c) */
        bytes[CRPFB_SEG_FOLLOWUP] = CRPFB__RUP(bytes[CRPFB_SEG_FOLLOWUP]) + crpfb__followup_search_bytes(cfg);
}

/* The follow-up's statistic replaces Psi. */
static double followup_metric(const crpfb_config *cfg, double stage_sum, double psi)
{
    return stage_sum + cfg->followup.bank_weight * psi;
}

const crpfb__stage crpfb__stage_followup = {
    "followup", followup_active, followup_check, followup_segments,
    NULL, followup_block, followup_metric, followup_track, crpfb__followup_search_prepare,
};
