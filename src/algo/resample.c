/*
 * resample.c - the selection step of a CRPF with N > 1 particles
 * (docs/baselines.md §0 and §2): multinomial, systematic, local (per
 * group), RNA (local, then a ring exchange) and IMH (a Metropolis chain per
 * group).
 *
 * Weights are the paper's mu(C) ~ C^-q guarded against C = 0, relative to
 * the best particle of the set being normalised so nothing overflows:
 * ((C'min + d) / (C' + d))^q, C' the cost clamped at 0 and
 * d = 1e-6 max(C'max, 1e-30) over the set. A draw u selects the first
 * particle whose cumulated weight exceeds u times the total.
 *
 * Random words (stream RESAMPLE, step counter k): multinomial draw j uses
 * counter i = j; a systematic draw over group g (g = 0 for the whole set) i = g;
 * the RNA keys of slot j i = N + j; the MH step t of IMH sampler s
 * i = s B + first slot of s + t. The copies keep their parents' costs.
 */
#include "algo/algo.h"
#include "rng/rng_map.h"

static crpfb_real pow_uint(crpfb_real x, uint32_t q)
{
    crpfb_real r = 1;
    while (q) {
        if (q & 1u)
            r *= x;
        x *= x;
        q >>= 1;
    }
    return r;
}

static crpfb_real clamp0(crpfb_real x)
{
    return x > 0 ? x : 0;
}

/* Cumulated weights of slots [a, b) into cw[a .. b-1]; returns the total. */
static crpfb_real cumulate(const crpfb_real *C, uint32_t a, uint32_t b, uint32_t q, crpfb_real *cw)
{
    crpfb_real cmin, cmax, delta, base, total = 0;
    uint32_t i;
    cmin = cmax = clamp0(C[a]);
    for (i = a + 1; i < b; i++) {
        crpfb_real x = clamp0(C[i]);
        cmin = x < cmin ? x : cmin;
        cmax = x > cmax ? x : cmax;
    }
    delta = (crpfb_real)1e-6 * (cmax > (crpfb_real)1e-30 ? cmax : (crpfb_real)1e-30);
    base = cmin + delta;
    for (i = a; i < b; i++) {
        total += pow_uint(base / (clamp0(C[i]) + delta), q);
        cw[i] = total;
    }
    return total;
}

static uint32_t word0(const crpfb__run *r, uint32_t i, uint32_t m, uint32_t k)
{
    uint32_t w[4];
    crpfb_rng_draw(&r->det->rng, r->det->cfg.seed, i, m, k, r->p, CRPFB_STREAM_RESAMPLE, w);
    return w[0];
}

static void take(const crpfb__scratch *cl, uint32_t to, uint32_t from)
{
    cl->extra[0][to] = cl->f[from];
    cl->extra[1][to] = cl->c[from];
    cl->extra[2][to] = cl->C[from];
}

static void multinomial(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                        const crpfb__scratch *cl)
{
    const crpfb_real total = cumulate(cl->C, 0, N, r->det->cfg.q, cl->extra[3]);
    uint32_t j;
    for (j = 0; j < N; j++) {
        crpfb_real target = crpfb__uniform(word0(r, j, m, k)) * total;
        uint32_t lo = 0, hi = N - 1;
        while (lo < hi) { /* first i with cw[i] > target; N - 1 if none */
            uint32_t mid = lo + (hi - lo) / 2;
            if (cl->extra[3][mid] > target)
                hi = mid;
            else
                lo = mid + 1;
        }
        take(cl, j, lo);
    }
}

/* Systematic resampling of slots [a, b) onto themselves with the uniform of
 * counter i = g: targets (j + u) / n of the total, j < n = b - a. */
static void systematic(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t g, uint32_t a,
                       uint32_t b, const crpfb__scratch *cl)
{
    const crpfb_real total = cumulate(cl->C, a, b, r->det->cfg.q, cl->extra[3]);
    const crpfb_real u = crpfb__uniform(word0(r, g, m, k));
    const crpfb_real n = (crpfb_real)(b - a);
    uint32_t j, i = a;
    for (j = 0; j < b - a; j++) {
        crpfb_real target = ((crpfb_real)j + u) / n * total;
        while (i < b - 1 && !(cl->extra[3][i] > target))
            i++;
        take(cl, a + j, i);
    }
}

/* First slot of group g of G groups over N slots. */
static uint32_t group_start(uint32_t g, uint32_t groups, uint32_t N)
{
    return (uint32_t)((uint64_t)g * N / groups);
}

/* Group g passes E randomly chosen particles (keys: the E least uniforms of
 * its slots) to group g + 1 (mod groups), which puts them in the slots it
 * passed on itself; the i-th sent slot of g goes to the i-th sent slot of g + 1. */
static void ring_exchange(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                          uint32_t groups, const crpfb__scratch *cl)
{
    const uint32_t gmin = N / groups;
    const double rho = r->det->cfg.crpf.rna_exchange != 0.0 ? r->det->cfg.crpf.rna_exchange
                                                       : CRPFB_RNA_EXCHANGE_DEFAULT;
    uint32_t E = (uint32_t)(rho * gmin + 0.5), g, j, e;
    if (E < 1)
        E = 1;
    if (E > gmin)
        E = gmin;
    for (j = 0; j < N; j++)
        cl->extra[3][j] = crpfb__uniform(word0(r, N + j, m, k));
    for (g = 0; g < groups; g++) { /* mark the E least keys of each group with -1 */
        const uint32_t a = group_start(g, groups, N), b = group_start(g + 1, groups, N);
        for (e = 0; e < E; e++) {
            uint32_t best = b;
            for (j = a; j < b; j++)
                if (cl->extra[3][j] >= 0 && (best == b || cl->extra[3][j] < cl->extra[3][best]))
                    best = j;
            cl->extra[3][best] = -1;
        }
    }
    for (g = 0; g < groups; g++) { /* sent slots of g, in order, into those of g + 1 */
        const uint32_t h = g + 1 == groups ? 0 : g + 1;
        uint32_t s = group_start(g, groups, N), t = group_start(h, groups, N);
        for (e = 0; e < E; e++, s++, t++) {
            while (cl->extra[3][s] >= 0)
                s++;
            while (cl->extra[3][t] >= 0)
                t++;
            take(cl, t, s);
        }
    }
    for (j = 0; j < N; j++)
        if (cl->extra[3][j] < 0) {
            cl->f[j] = cl->extra[0][j];
            cl->c[j] = cl->extra[1][j];
            cl->C[j] = cl->extra[2][j];
        }
}

/* Independent Metropolis-Hastings: sampler s starts at its first slot, runs
 * B burn-in steps, then one step per output slot. A step proposes a particle
 * uniformly among all N and accepts it with probability
 * min(1, mu(C_prop) / mu(C_cur)): no sum over the particles is needed. */
static void imh(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N, uint32_t groups,
                const crpfb__scratch *cl)
{
    const uint32_t B = r->det->cfg.crpf.imh_steps != 0 ? r->det->cfg.crpf.imh_steps : CRPFB_IMH_STEPS_DEFAULT;
    const uint32_t q = r->det->cfg.q;
    crpfb_real cmax = 0, delta;
    uint32_t s, j;
    for (j = 0; j < N; j++)
        cmax = clamp0(cl->C[j]) > cmax ? clamp0(cl->C[j]) : cmax;
    delta = (crpfb_real)1e-6 * (cmax > (crpfb_real)1e-30 ? cmax : (crpfb_real)1e-30);
    for (s = 0; s < groups; s++) {
        const uint32_t a = group_start(s, groups, N), b = group_start(s + 1, groups, N);
        uint32_t cur = a, t, ctr = s * B + a;
        for (t = 0; t < B + (b - a); t++) {
            uint32_t w[4], prop;
            crpfb_real cc, cp;
            crpfb_rng_draw(&r->det->rng, r->det->cfg.seed, ctr + t, m, k, r->p,
                           CRPFB_STREAM_RESAMPLE, w);
            prop = (uint32_t)(crpfb__uniform(w[0]) * (crpfb_real)N);
            prop = prop < N ? prop : N - 1;
            cc = clamp0(cl->C[cur]) + delta;
            cp = clamp0(cl->C[prop]) + delta;
            if (cp <= cc || crpfb__uniform(w[1]) < pow_uint(cc / cp, q))
                cur = prop;
            if (t >= B)
                take(cl, a + (t - B), cur);
        }
    }
}

void crpfb__resample(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                     const crpfb__scratch *cl)
{
    const int scheme = r->det->cfg.crpf.resampler;
    const uint32_t groups = crpfb__groups(&r->det->cfg);
    uint32_t g, j;
    if (scheme == CRPFB_RESAMPLE_MULTINOMIAL)
        multinomial(r, m, k, N, cl);
    else if (scheme == CRPFB_RESAMPLE_SYSTEMATIC)
        systematic(r, m, k, 0, 0, N, cl);
    else if (scheme == CRPFB_RESAMPLE_IMH)
        imh(r, m, k, N, groups, cl);
    else /* local and RNA: systematic inside every group */
        for (g = 0; g < groups; g++)
            systematic(r, m, k, g, group_start(g, groups, N), group_start(g + 1, groups, N), cl);
    for (j = 0; j < N; j++) {
        cl->f[j] = cl->extra[0][j];
        cl->c[j] = cl->extra[1][j];
        cl->C[j] = cl->extra[2][j];
    }
    if (scheme == CRPFB_RESAMPLE_RNA && groups > 1)
        ring_exchange(r, m, k, N, groups, cl);
}

uint32_t crpfb__groups(const crpfb_config *cfg)
{
    const uint32_t n = cfg->particles;
    if (cfg->crpf.groups != 0)
        return cfg->crpf.groups;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_LOCAL)
        return n;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_RNA)
        return n / 4 > 0 ? n / 4 : 1;
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_IMH)
        return n / 2 > 0 ? n / 2 : 1;
    return 1;
}
