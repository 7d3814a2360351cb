/*
 * whiten.c - the whitening stage (crpfb_config.whiten; docs/whiten.md).
 *
 * The bank is matched to white noise: a coloured background puts its power
 * where some atom matches it, and a stationary line is an LFM of zero
 * chirp, so either makes every window a detection. A prediction-error
 * filter (PEF) of order p, designed from the background's autocorrelation
 * by Levinson-Durbin, turns an AR(p) background into its white innovation
 * and notches lines (a line of power A^2 over white noise of power s^2 keeps
 * about s^4 / (p^2 A^2) of its power), but over about fs / p. So the
 * background's stationary lines (at most p / 2, lines.c) are first removed
 * from each window by their least-squares fit, a notch one bin wide, and
 * the PEF is designed from what remains. Everything is computed in double;
 * the segment holds the learned background, so the stage keeps fixed memory.
 */
#include <math.h>

#include "core/descriptor.h"
#include "model/model.h"

/* stop Levinson-Durbin when |k_m|^2 reaches this: the Toeplitz matrix is
 * singular to working precision there (the loading of r[0] keeps it away
 * from 1 in exact arithmetic) */
#define K2_STOP (1.0 - 1e-9)

/* The segment's parts (CRPFB_WHITEN_BYTES): the doubles first, on an 8-byte
 * boundary whatever CRPFB_ALIGN, then the two windows. */
typedef struct whiten_mem {
    double *learned; /* [0] the learned filter's gain, [1] its order, [2] the lines
                        learned, [3] the lines the last learned window held */
    double *R;       /* the background's autocorrelation r[0..p], complex */
    double *Rres;    /* the same without its lines: the filter's */
    double *a;       /* the learned filter a_0..a_p */
    double *aw;      /* one window's own filter */
    double *r;       /* one window's autocorrelation */
    double *tmp;     /* Levinson's previous order */
    double *lines;   /* the learned lines, rad/sample (p / 2 + 1 of each array) */
    double *seen;    /* the windows that have held each (their mean is lines[]) */
    double *missed;  /* the learned windows in a row that have not */
    double *prev;    /* the lines the last learned window held */
    double *own;     /* one window's own lines */
    crpfb_real *res; /* a window without its lines */
    crpfb_real *out; /* the whitened window */
} whiten_mem;

static void mem_of(const crpfb_detector *det, whiten_mem *m)
{
    const size_t p = det->cfg.whiten.order, q = 2u * (p + 1u);
    const size_t n = (size_t)det->cfg.blocks * det->cfg.subs_per_block * det->cfg.samples_per_sub;
    const uintptr_t u = (uintptr_t)det->seg[CRPFB_SEG_WHITEN];
    double *d = (double *)((u + 7u) & ~(uintptr_t)7u);
    m->learned = d;
    m->R = d + 4;
    m->Rres = m->R + q;
    m->a = m->Rres + q;
    m->aw = m->a + q;
    m->r = m->aw + q;
    m->tmp = m->r + q;
    m->lines = m->tmp + q;
    m->seen = m->lines + (p / 2 + 1);
    m->missed = m->seen + (p / 2 + 1);
    m->prev = m->missed + (p / 2 + 1);
    m->own = m->prev + (p / 2 + 1);
    m->res = (crpfb_real *)(void *)(m->own + (p / 2 + 1));
    m->out = m->res + 2 * n;
}

void crpfb__autocorr(const crpfb_real *z, size_t n, uint32_t p, double *r)
{
    uint32_t j;
    size_t k;
    for (j = 0; j <= p; j++) {
        double sr = 0.0, si = 0.0;
        for (k = j; k < n; k++) { /* z[k] conj(z[k-j]) */
            const double a = (double)z[2 * k], b = (double)z[2 * k + 1];
            const double c = (double)z[2 * (k - j)], d = (double)z[2 * (k - j) + 1];
            sr += a * c + b * d;
            si += b * c - a * d;
        }
        r[2 * j] = n > 0 ? sr / (double)n : 0.0;
        r[2 * j + 1] = n > 0 ? si / (double)n : 0.0;
    }
}

uint32_t crpfb__levinson(const double *r, uint32_t p, double *a, double *tmp, double *gain)
{
    const double E0 = r[0] * (1.0 + CRPFB_WHITEN_LOADING);
    double E = E0;
    uint32_t m, j, order = 0;
    for (j = 0; j < 2 * (p + 1); j++)
        a[j] = 0.0;
    a[0] = 1.0;
    *gain = 1.0;
    if (!(E > 0.0 && E < HUGE_VAL)) /* a zero window (or r[0] not finite): pass it through */
        return 0;
    for (m = 1; m <= p; m++) {
        double accr = r[2 * m], acci = r[2 * m + 1], kr, ki, k2, En;
        for (j = 1; j < m; j++) { /* r[m] + sum_j a_j r[m-j] */
            const double xr = r[2 * (m - j)], xi = r[2 * (m - j) + 1];
            accr += a[2 * j] * xr - a[2 * j + 1] * xi;
            acci += a[2 * j] * xi + a[2 * j + 1] * xr;
        }
        kr = -accr / E;
        ki = -acci / E;
        k2 = kr * kr + ki * ki;
        En = E * (1.0 - k2);
        if (!(k2 < K2_STOP) || !(En > 0.0)) /* (NaN fails too) */
            break;
        for (j = 0; j < 2 * m; j++)
            tmp[j] = a[j];
        for (j = 1; j < m; j++) { /* a_j += k conj(a_{m-j}) */
            const double cr = tmp[2 * (m - j)], ci = -tmp[2 * (m - j) + 1];
            a[2 * j] = tmp[2 * j] + kr * cr - ki * ci;
            a[2 * j + 1] = tmp[2 * j + 1] + kr * ci + ki * cr;
        }
        a[2 * m] = kr;
        a[2 * m + 1] = ki;
        E = En;
        order = m;
    }
    *gain = sqrt(E0 / E); /* the background keeps its power r[0] */
    return order;
}

/* e[k] = g (z[k] + sum_{j=1..p} a_j z[k-j]) for k >= p, the forward
 * prediction error, and g (z[k] + sum_{j=1..p} conj(a_j) z[k+j]) for k < p,
 * the backward one (the same filter for a stationary background, run on the
 * samples after k): so the window's first samples are whitened too, where a
 * forward filter cut short would pass the start of a line almost whole, a
 * burst the bank would track. An output beyond CRPFB_SAMPLE_MAX (only from
 * a filter learned on a very different background) is scaled down to it,
 * so that everything after the stage keeps the bounds of check.c. (The
 * check keeps 2 p <= n.) */
static void filter(const crpfb_real *z, size_t n, const double *a, uint32_t order, double g,
                   crpfb_real *out)
{
    double peak = 0.0, s;
    size_t k, i;
    for (k = 0; k < n; k++) {
        double er = (double)z[2 * k], ei = (double)z[2 * k + 1];
        size_t j;
        if (k >= order) {
            for (j = 1; j <= order; j++) {
                const double xr = (double)z[2 * (k - j)], xi = (double)z[2 * (k - j) + 1];
                er += a[2 * j] * xr - a[2 * j + 1] * xi;
                ei += a[2 * j] * xi + a[2 * j + 1] * xr;
            }
        } else {
            for (j = 1; j <= order; j++) { /* conj(a_j) z[k+j] */
                const double xr = (double)z[2 * (k + j)], xi = (double)z[2 * (k + j) + 1];
                er += a[2 * j] * xr + a[2 * j + 1] * xi;
                ei += a[2 * j] * xi - a[2 * j + 1] * xr;
            }
        }
        er *= g;
        ei *= g;
        peak = fabs(er) > peak ? fabs(er) : peak;
        peak = fabs(ei) > peak ? fabs(ei) : peak;
        out[2 * k] = (crpfb_real)er;
        out[2 * k + 1] = (crpfb_real)ei;
    }
    if (!(peak > (double)CRPFB_SAMPLE_MAX))
        return;
    s = (double)CRPFB_SAMPLE_MAX / peak;
    for (i = 0; i < 2 * n; i++) {
        const double v = (double)out[i] * s;
        out[i] = (crpfb_real)(v > (double)CRPFB_SAMPLE_MAX    ? (double)CRPFB_SAMPLE_MAX
                              : v < -(double)CRPFB_SAMPLE_MAX ? -(double)CRPFB_SAMPLE_MAX
                                                              : v);
    }
}

static uint32_t memory_of(const crpfb_config *cfg)
{
    return cfg->whiten.memory != 0 ? cfg->whiten.memory : CRPFB_WHITEN_MEMORY_DEFAULT;
}

/* acc = r (the first window), else acc += w (r - acc) */
static void accumulate(double *acc, const double *r, uint32_t p, uint32_t learned, uint32_t mem)
{
    uint32_t j;
    if (learned == 0) {
        for (j = 0; j < 2 * (p + 1); j++)
            acc[j] = r[j];
    } else { /* the mean of the first windows, then exponential forgetting */
        const double w = 1.0 / (double)(learned < mem ? learned + 1 : mem);
        for (j = 0; j < 2 * (p + 1); j++)
            acc[j] += w * (r[j] - acc[j]);
    }
}

/* The filter of a background whose line-free part has autocorrelation Rres:
 * Levinson on Rres into a, the order reached, and the gain that gives the
 * output the power Rres[0] of the background without its lines (not with
 * them: the output's scale then stays put while a new line is being learned,
 * and white noise plus lines comes out as the white noise), at most GAIN_MAX
 * (60 dB, as the loading of r[0] allows). */
#define GAIN_MAX 1e3

static uint32_t design(const double *Rres, uint32_t p, double *a, double *tmp, double *gain)
{
    const uint32_t order = crpfb__levinson(Rres, p, a, tmp, gain);
    if (!(*gain <= GAIN_MAX))
        *gain = GAIN_MAX;
    return order;
}

/* The lines of window z (at most p / 2) where the PEF of R notches, then,
 * while that finds more, where the PEF of the window without them notches
 * (strong lines take a low-order PEF's zeros, and hide weaker lines from
 * it), into lines; their count. (m->res and m->r are scratch here.) */
static uint32_t lines_of(const whiten_mem *m, const crpfb_real *z, size_t n, uint32_t p,
                         const double *R, double *lines)
{
    const double two_bins = 2.0 * 6.283185307179586 / (double)n;
    double gain, more[CRPFB_WHITEN_MAX / 2];
    uint32_t order = crpfb__levinson(R, p, m->aw, m->tmp, &gain);
    uint32_t count = crpfb__lines_find(z, n, m->aw, order, lines, p / 2);
    while (count > 0 && count < p / 2) {
        uint32_t k, j, nm, added = 0;
        crpfb__lines_remove(z, n, lines, count, m->res);
        crpfb__autocorr(m->res, n, p, m->r);
        order = crpfb__levinson(m->r, p, m->aw, m->tmp, &gain);
        nm = crpfb__lines_find(m->res, n, m->aw, order, more, p / 2 - count);
        for (k = 0; k < nm; k++) {
            int dup = 0;
            for (j = 0; j < count; j++)
                dup |= fabs(more[k] - lines[j]) < two_bins;
            if (!dup) {
                lines[count++] = more[k];
                added++;
            }
        }
        if (added == 0)
            break;
    }
    return count;
}

/* z without lines[0..count-1] into m->res, its autocorrelation into m->r */
static void without_lines(const whiten_mem *m, const crpfb_real *z, size_t n, uint32_t p,
                          const double *lines, uint32_t count)
{
    crpfb__lines_remove(z, n, lines, count, m->res);
    crpfb__autocorr(m->res, n, p, m->r);
}

/* The learned lines. A line is tracked from two learned windows in a row
 * that hold it within a quarter bin (a line's frequency holds, a peak of a
 * coloured background, pink noise near 0 Hz, wanders from window to
 * window), its frequency the mean of the windows' (exponential forgetting
 * after `memory`), and removed from the windows once LINE_CONFIRM learned
 * windows have held it (a slowly gliding whistle, a call that an undetected
 * window let in, is not removed from its own later windows), or at once when
 * the first window learned holds it (a background's line from the start);
 * it is forgotten when LINE_MISSES learned windows in a row lack it (one
 * window missing it, a weak line's, would otherwise let it through the next
 * windows). Returns the count tracked. */
#define SAME_LINE 0.25 /* bins */
#define LINE_MISSES 4.0
#define LINE_CONFIRM 8.0

static uint32_t update_lines(const whiten_mem *m, uint32_t count, const double *found,
                             uint32_t nf, uint32_t np, uint32_t max, int first, uint32_t mem,
                             size_t n)
{
    const double tol = SAME_LINE * 6.283185307179586 / (double)n;
    uint32_t i, j, c = 0;
    for (j = 0; j < count; j++)
        m->missed[j] += 1.0;
    for (i = 0; i < nf; i++) {
        int known = 0, again = first;
        for (j = 0; j < count; j++)
            if (!known && fabs(found[i] - m->lines[j]) < tol) {
                const double s = m->seen[j] < (double)mem ? m->seen[j] + 1.0 : (double)mem;
                m->lines[j] += (found[i] - m->lines[j]) / s;
                m->seen[j] += 1.0;
                m->missed[j] = 0.0;
                known = 1;
            }
        for (j = 0; j < np; j++)
            again |= fabs(found[i] - m->prev[j]) < tol;
        if (!known && again && count < max) {
            m->lines[count] = found[i];
            m->seen[count] = first ? LINE_CONFIRM : 2.0;
            m->missed[count] = 0.0;
            count++;
        }
    }
    for (j = 0; j < count; j++) /* forget the lines missed too long, in place */
        if (m->missed[j] < LINE_MISSES) {
            m->lines[c] = m->lines[j];
            m->seen[c] = m->seen[j];
            m->missed[c] = m->missed[j];
            c++;
        }
    return c;
}

/* The tracked lines that are removed (held by LINE_CONFIRM windows), into out */
static uint32_t active_lines(const whiten_mem *m, uint32_t tracked, double *out)
{
    uint32_t j, c = 0;
    for (j = 0; j < tracked; j++)
        if (m->seen[j] >= LINE_CONFIRM)
            out[c++] = m->lines[j];
    return c;
}

void crpfb__whiten_learn(crpfb_detector *det, const crpfb_real *z, size_t n)
{
    const uint32_t p = det->cfg.whiten.order, mem = memory_of(&det->cfg);
    whiten_mem m;
    double gain;
    uint32_t order, found, count, i;
    mem_of(det, &m);
    crpfb__autocorr(z, n, p, m.r);
    accumulate(m.R, m.r, p, det->background, mem);
    found = lines_of(&m, z, n, p, m.R, m.own);
    count = update_lines(&m, det->background == 0 ? 0 : (uint32_t)m.learned[2], m.own, found,
                         det->background == 0 ? 0 : (uint32_t)m.learned[3], p / 2,
                         det->background == 0, mem, n);
    for (i = 0; i < found; i++)
        m.prev[i] = m.own[i];
    without_lines(&m, z, n, p, m.own, active_lines(&m, count, m.own));
    accumulate(m.Rres, m.r, p, det->background, mem);
    if (det->background < UINT32_MAX)
        det->background++;
    order = design(m.Rres, p, m.a, m.tmp, &gain);
    m.learned[0] = gain;
    m.learned[1] = (double)order;
    m.learned[2] = (double)count;
    m.learned[3] = (double)found;
}

void crpfb__whiten_lines_of(const crpfb_detector *det, double *w, uint32_t *count)
{
    whiten_mem m;
    uint32_t i;
    mem_of(det, &m);
    *count = 0;
    for (i = 0; i < (uint32_t)m.learned[2]; i++)
        if (m.seen[i] >= LINE_CONFIRM)
            w[(*count)++] = m.lines[i];
}

void crpfb__whiten_filter_of(const crpfb_detector *det, double *a, uint32_t *order,
                             double *gain)
{
    whiten_mem m;
    uint32_t j;
    mem_of(det, &m);
    for (j = 0; j < 2 * (det->cfg.whiten.order + 1); j++)
        a[j] = m.a[j];
    *gain = m.learned[0];
    *order = (uint32_t)m.learned[1];
}

static int whiten_active(const crpfb_config *cfg)
{
    return cfg->whiten.order > 0;
}

/* order at most CRPFB_WHITEN_MAX and half the window length (the geometry
 * is valid here); every memory is fine */
static crpfb_status whiten_check(const crpfb_config *cfg, const crpfb__algo *algo)
{
    const uint64_t n = (uint64_t)cfg->samples_per_sub * cfg->subs_per_block * cfg->blocks;
    (void)algo;
    if (cfg->whiten.order > CRPFB_WHITEN_MAX || 2u * (uint64_t)cfg->whiten.order > n)
        return CRPFB_E_WHITEN;
    return CRPFB_OK;
}

static void whiten_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    const uint64_t p = cfg->whiten.order;
    bytes[CRPFB_SEG_WHITEN] =
        (5u + 12u * (p + 1u) + 5u * (p / 2u + 1u)) * sizeof(double) +
        4u * (uint64_t)cfg->blocks * cfg->subs_per_block * cfg->samples_per_sub * sizeof(crpfb_real);
}

/* With nothing learned, the window's own autocorrelation and lines are the
 * background: a stationary background is whitened from the first window
 * on, at the price of a little of a strong narrow-band signal's own power. */
static const crpfb_real *whiten_before(crpfb_detector *det, const crpfb_real *z, size_t n)
{
    const uint32_t p = det->cfg.whiten.order;
    whiten_mem m;
    mem_of(det, &m);
    if (det->background == 0) {
        double gain;
        uint32_t order;
        uint32_t count;
        crpfb__autocorr(z, n, p, m.R); /* (R holds nothing while nothing is learned) */
        count = lines_of(&m, z, n, p, m.R, m.own);
        without_lines(&m, z, n, p, m.own, count);
        order = design(m.r, p, m.aw, m.tmp, &gain);
        filter(m.res, n, m.aw, order, gain, m.out);
    } else {
        crpfb__lines_remove(z, n, m.own, active_lines(&m, (uint32_t)m.learned[2], m.own), m.res);
        filter(m.res, n, m.a, (uint32_t)m.learned[1], m.learned[0], m.out);
    }
    return m.out;
}

const crpfb__stage crpfb__stage_whiten = {
    "whiten", whiten_active, whiten_check, whiten_segments, whiten_before, NULL, NULL, NULL, NULL,
};
