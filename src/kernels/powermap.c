/*
 * powermap.c - the constant tables of the power-map kernel (computed once, at
 * crpfb_init) and the map's layout. The kernel itself is
 * kernels/powermap_body.h, compiled once per instruction set.
 */
#include "kernels/powermap.h"
#include "math/mathx.h"

int crpfb__is_pow2(uint32_t x)
{
    return x != 0 && (x & (x - 1)) == 0;
}

static uint32_t bit_reverse(uint32_t x, uint32_t L)
{
    uint32_t r = 0, b;
    for (b = 1; b < L; b <<= 1) {
        r = (r << 1) | (x & 1u);
        x >>= 1;
    }
    return r;
}

/* cos and sin of 2 pi a / b turns for integers 0 <= a < b */
static void unit_root(uint32_t a, uint32_t b, crpfb_real *c, crpfb_real *s)
{
    crpfb__sincos_turns(crpfb__wrap_turns((crpfb_real)a / (crpfb_real)b), s, c);
}

/* Phase in turns of c tau_n^2 / 2 for c = j dc, wrapped. */
static crpfb_real chirp_turns(crpfb_real half_ts2, uint32_t n, crpfb_real c)
{
    return crpfb__wrap_turns(c * (half_ts2 * (crpfb_real)n * (crpfb_real)n));
}

void crpfb__powermap_tables(uint32_t L, uint32_t R, crpfb_real ts, crpfb_real dc,
                            crpfb_real *tab)
{
    const size_t lanes = (size_t)R * CRPFB__PM_BATCH;
    const crpfb_real half_ts2 = ts * ts * (crpfb_real)0.5;
    const uint32_t nf = R * L;
    crpfb_real *ur = tab, *ui = ur + (size_t)L * lanes, *tc = ui + (size_t)L * lanes, *tsn = tc + L;
    uint32_t *perm = (uint32_t *)(void *)(tsn + L);
    uint32_t n, r;
    int b;
    for (n = 0; n < L; n++) {
        perm[n] = crpfb__is_pow2(L) ? bit_reverse(n, L) : n;
        unit_root(n, L, &tc[n], &tsn[n]);
        for (r = 0; r < R; r++) {
            crpfb_real wc, ws;
            unit_root((uint32_t)(((uint64_t)r * n) % nf), nf, &wc, &ws);
            for (b = 0; b < CRPFB__PM_BATCH; b++) {
                crpfb_real s, c;
                const size_t l = (size_t)n * lanes + (size_t)r * CRPFB__PM_BATCH + (size_t)b;
                crpfb__sincos_turns(chirp_turns(half_ts2, n, (crpfb_real)b * dc), &s, &c);
                /* exp(-j a) exp(-j w) = cos(a + w) - j sin(a + w) */
                ur[l] = c * wc - s * ws;
                ui[l] = -(s * wc + c * ws);
            }
        }
    }
#if CRPFB_WITH_CMSIS_FFT
    /* arm_cfft_f32's bit reversal is a list of swaps of complex entries
     * (byte offsets / 4 = float index); played on the indices, it says which
     * raw output entry is bin q */
    if (L == CRPFB_WITH_CMSIS_FFT) {
        CRPFB__PM_CMSIS_INSTANCE(S);
        const uint16_t *sw = S->pBitRevTable;
        uint32_t i;
        for (n = 0; n < L; n++)
            perm[n] = n;
        for (i = 0; i + 1 < S->bitRevLength; i += 2) {
            const uint32_t u = (uint32_t)sw[i] >> 3, v = (uint32_t)sw[i + 1] >> 3, t = perm[u];
            perm[u] = perm[v];
            perm[v] = t;
        }
    }
#endif
}

