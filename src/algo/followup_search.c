/*
 * followup_search.c - the follow-up's offset search over one dechirped span.
 *
 * The follow-up scores a span of Ls samples by the largest
 * |<y, h(df - dc Ts/2, dc)>|^2 / Ls over df = i / (2 Ts), dc = j / Ts^2,
 * |i| <= freq_cells, |j| <= chirp_cells. With t = n ts the atom's phase is
 * i n / (2 Ls) + j n (n - Ls) / (2 Ls^2) turns: it depends on the span's
 * length alone, not on the data or the candidate. So the phasors of the
 * chirp offsets (theta_j) and of the frequency offsets (phi_i) are tabled
 * once per span length by crpfb_init, and a span costs one product with
 * each chirp row and one dot product per cell, with no sin/cos and no
 * recurrence. The offsets come in +- pairs whose phasors are conjugate, so
 * the four real sums of a row and phi_i give both cells i and -i, and one
 * pass over the data gives the rows +j and -j. The maximum is the one of the
 * direct correlations within rounding (tests/unit/test_followup_search.c).
 *
 * Memory (after the follow-up's own arrays in its segment): the tables,
 * 2 (freq_cells + chirp_cells) reals per padded sample of every span length
 * (the levels', and the block's with followup.whole), then per thread six
 * rows of the longest padded span (the span's real and imaginary parts and
 * the rows +j and -j) and the kernel's 4 + 8 freq_cells sums.
 */
#include <string.h>

#include "algo/followup_search.h"
#include "kernels/kernels.h"
#include "math/mathx.h"

#define FS_W 16 /* spans are padded to a multiple of every kernel's vector (kernels/offset_body.h) */

static uint32_t pad_w(uint32_t n)
{
    return (n + FS_W - 1) / FS_W * FS_W;
}

/* The follow-up segment's own arrays (followup.c, CRPFB_FOLLOWUP_BYTES), in
 * reals: the tables start on the segment alignment after them. */
static size_t own_reals(const crpfb_config *cfg)
{
    const size_t K = cfg->subs_per_block, S = cfg->followup.whole ? 1u : cfg->followup.spans;
    const size_t span = K * cfg->samples_per_sub / S;
    const size_t n = (2u + 4u * S) * cfg->followup.candidates + (size_t)CRPFB_MAX_THREADS * (4u * K + 2u * span);
    return CRPFB__RUP(n * sizeof(crpfb_real)) / sizeof(crpfb_real);
}

/* The span lengths searched: the levels' (block / (spans 2^l)), then the
 * block's with whole; returns how many (at most CRPFB__FOLLOWUP_LEVELS_MAX + 1). */
static uint32_t span_lengths(const crpfb_config *cfg, uint32_t *Ls)
{
    const uint32_t N = cfg->subs_per_block * cfg->samples_per_sub;
    const uint32_t levels = cfg->followup.levels == 0 ? 1u : cfg->followup.levels;
    uint32_t l, n = 0;
    for (l = 0; l < levels; l++)
        Ls[n++] = N / (cfg->followup.spans << l);
    if (cfg->followup.whole)
        Ls[n++] = N;
    return n;
}

/* Every table has the block's padded length (the shorter spans use its
 * start), so the segment's bytes have a closed form (CRPFB_FOLLOWUP_SEARCH_BYTES). */
static size_t block_pad(const crpfb_config *cfg)
{
    return pad_w(cfg->subs_per_block * cfg->samples_per_sub);
}

static size_t table_reals(const crpfb_config *cfg, uint32_t Ls)
{
    (void)Ls;
    return (size_t)2 * (cfg->followup.freq_cells + cfg->followup.chirp_cells) * block_pad(cfg);
}

/* one thread's: the span (re, im), the rows +-j and the kernel's sums */
static size_t thread_reals(const crpfb_config *cfg, uint32_t longest)
{
    (void)longest;
    return 6u * block_pad(cfg) + pad_w(4u + 8u * cfg->followup.freq_cells);
}

uint64_t crpfb__followup_search_bytes(const crpfb_config *cfg)
{
    uint32_t Ls[CRPFB__FOLLOWUP_LEVELS_MAX + 1], n, i, longest = 0;
    uint64_t reals = 0;
    if (cfg->followup.candidates == 0)
        return 0;
    n = span_lengths(cfg, Ls);
    for (i = 0; i < n; i++) {
        reals += table_reals(cfg, Ls[i]);
        longest = Ls[i] > longest ? Ls[i] : longest;
    }
    reals += (uint64_t)CRPFB_MAX_THREADS * thread_reals(cfg, longest);
    return CRPFB__RUP(reals * sizeof(crpfb_real));
}

/* span length Ls's tables: cos, sin of phi_i (i = 1..nf), then of theta_j
 * (j = 1..nc), each pad_w(Ls) reals; and the thread rows after all tables */
static crpfb_real *table_of(const crpfb_detector *det, uint32_t Ls_want)
{
    const crpfb_config *cfg = &det->cfg;
    uint32_t Ls[CRPFB__FOLLOWUP_LEVELS_MAX + 1], n = span_lengths(cfg, Ls), i;
    crpfb_real *t = (crpfb_real *)det->seg[CRPFB_SEG_FOLLOWUP] + own_reals(cfg);
    for (i = 0; i < n && Ls[i] != Ls_want; i++)
        t += table_reals(cfg, Ls[i]);
    return t;
}

static crpfb_real *rows_of(const crpfb_detector *det, unsigned thread)
{
    const crpfb_config *cfg = &det->cfg;
    uint32_t Ls[CRPFB__FOLLOWUP_LEVELS_MAX + 1], n = span_lengths(cfg, Ls), i, longest = 0;
    crpfb_real *t = (crpfb_real *)det->seg[CRPFB_SEG_FOLLOWUP] + own_reals(cfg);
    for (i = 0; i < n; i++) {
        t += table_reals(cfg, Ls[i]);
        longest = Ls[i] > longest ? Ls[i] : longest;
    }
    return t + (size_t)thread * thread_reals(cfg, longest);
}

/* cos and sin of 2 pi num / den, num and den integers (den > 0), reduced
 * exactly before the real type sees the phase */
static void phasor(int64_t num, int64_t den, crpfb_real *c, crpfb_real *s)
{
    int64_t r = num % den;
    double turns;
    if (r < 0)
        r += den;
    turns = (double)r / (double)den;
    if (turns > 0.5)
        turns -= 1.0;
    crpfb__sincos_turns((crpfb_real)turns, s, c);
}

void crpfb__followup_search_prepare(crpfb_detector *det)
{
    const crpfb_config *cfg = &det->cfg;
    const uint32_t nf = cfg->followup.freq_cells, nc = cfg->followup.chirp_cells;
    uint32_t Ls[CRPFB__FOLLOWUP_LEVELS_MAX + 1], count, s;
    if (cfg->followup.candidates == 0)
        return;
    count = span_lengths(cfg, Ls);
    for (s = 0; s < count; s++) {
        const uint32_t L = Ls[s], Lp = pad_w(L);
        crpfb_real *t = table_of(det, L);
        uint32_t i, n;
        for (i = 0; i < s && Ls[i] != L; i++)
            ;
        if (i < s) /* a length met before: its table serves */
            continue;
        memset(t, 0, table_reals(cfg, L) * sizeof(crpfb_real)); /* the padding: no samples */
        for (i = 1; i <= nf; i++) /* phi_i = i n / (2 Ls) turns */
            for (n = 0; n < L; n++)
                phasor((int64_t)i * n, 2 * (int64_t)L, &t[(2 * (i - 1)) * Lp + n],
                       &t[(2 * (i - 1) + 1) * Lp + n]);
        t += (size_t)2 * nf * Lp;
        for (i = 1; i <= nc; i++) /* theta_j = j n (n - Ls) / (2 Ls^2) turns */
            for (n = 0; n < L; n++)
                phasor((int64_t)i * n * ((int64_t)n - L), 2 * (int64_t)L * L,
                       &t[(2 * (i - 1)) * Lp + n], &t[(2 * (i - 1) + 1) * Lp + n]);
    }
}

/* The running maximum in the direct search's order: cells idx = (j + nc)
 * (2 nf + 1) + i + nf visited in increasing idx, strict >, the centre when
 * every power is 0. Here cells come in another order, so a tie goes to the
 * lower idx. */
typedef struct fs_best {
    crpfb_real v;
    uint32_t idx;
} fs_best;

static void consider(fs_best *b, crpfb_real v, uint32_t idx)
{
    if (v > b->v || (v == b->v && v > 0 && idx < b->idx)) {
        b->v = v;
        b->idx = idx;
    }
}

/* the cells of rows row_p (and row_m with two) from the kernel's sums */
static void row_cells(fs_best *b, const crpfb_real *o, uint32_t nf, crpfb_real inv, uint32_t row_p,
                      uint32_t row_m, int two)
{
    const uint32_t w = 2 * nf + 1;
    uint32_t i;
    consider(b, (o[0] * o[0] + o[1] * o[1]) * inv, row_p * w + nf); /* i = 0 */
    if (two)
        consider(b, (o[2] * o[2] + o[3] * o[3]) * inv, row_m * w + nf);
    for (i = 1; i <= nf; i++) {
        const crpfb_real *q = o + 4 + 8 * (size_t)(i - 1);
        crpfb_real re, im;
        re = q[0] + q[1]; /* +i: sum w e^{-j phi} */
        im = q[2] - q[3];
        consider(b, (re * re + im * im) * inv, row_p * w + nf + i);
        re = q[0] - q[1]; /* -i: sum w e^{+j phi} */
        im = q[2] + q[3];
        consider(b, (re * re + im * im) * inv, row_p * w + nf - i);
        if (two) {
            re = q[4] + q[5];
            im = q[6] - q[7];
            consider(b, (re * re + im * im) * inv, row_m * w + nf + i);
            re = q[4] - q[5];
            im = q[6] + q[7];
            consider(b, (re * re + im * im) * inv, row_m * w + nf - i);
        }
    }
}

crpfb_real crpfb__followup_search(const crpfb_detector *det, unsigned thread, const crpfb_real *y,
                                  uint32_t Ls, uint32_t *arg)
{
    const crpfb_config *cfg = &det->cfg;
    const uint32_t nf = cfg->followup.freq_cells, nc = cfg->followup.chirp_cells;
    const uint32_t Lp = pad_w(Ls);
    const crpfb_real *tf = table_of(det, Ls), *tc = tf + (size_t)2 * nf * Lp;
    const crpfb_real inv = (crpfb_real)1 / (crpfb_real)Ls;
    crpfb_real *const buf = rows_of(det, thread), *const rows = buf + 2 * (size_t)Lp;
    crpfb_real *const o = rows + 4 * (size_t)Lp;
    const crpfb_real *yr = y, *yi = y + Ls; /* no tail: the span is read where it is */
    fs_best b;
    uint32_t n, j;
    b.v = 0;
    b.idx = nc * (2 * nf + 1) + nf;
    if (Lp != Ls) { /* else a copy with the tail zeroed */
        memcpy(buf, y, Ls * sizeof(crpfb_real));
        memcpy(buf + Lp, y + Ls, Ls * sizeof(crpfb_real));
        for (n = Ls; n < Lp; n++)
            buf[n] = buf[Lp + n] = 0;
        yr = buf;
        yi = buf + Lp;
    }
    det->kernels->offset_sums(yr, yi, NULL, tf, nf, Lp, rows, o); /* j = 0 */
    row_cells(&b, o, nf, inv, nc, nc, 0);
    for (j = 1; j <= nc; j++) {
        det->kernels->offset_sums(yr, yi, tc + (size_t)2 * (j - 1) * Lp, tf, nf, Lp, rows, o);
        row_cells(&b, o, nf, inv, nc + j, nc - j, 1);
    }
    *arg = b.idx;
    return b.v;
}
