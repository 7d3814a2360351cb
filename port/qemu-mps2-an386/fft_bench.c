/*
 * fft_bench.c - the grid map's FFTs on the target, the library's own
 * (fft_rows of kernels/powermap_body.h, its tables from
 * crpfb__powermap_tables) against CMSIS-DSP's arm_cfft_f32, on the shape of
 * sim2's power maps: L = 32 samples per subinterval, R = 4 residues (so 4
 * FFTs of 32 points per chirp row, a row of R L = 128 bins), 166 chirp rows
 * per window (the sum of hi - lo + 1 over the 16 subintervals of sim2's
 * grid evaluation, seed 1: the rows do not depend on the data).
 *
 *   own:   the R FFTs of a row at once, lanes innermost, split re/im, input
 *          in bit-reversed order (the library's spread writes it so)
 *   cmsis: one arm_cfft_f32 per residue on interleaved complex, as
 *          CRPFB_WITH_CMSIS_FFT calls it: without the bit-reversal pass
 *          (bitReverseFlag = 0; the map reads each bin where the transform
 *          left it); cmsis_bitrev: the usual call, natural order out
 *
 * Both get the same input (uniform in [-1, 1)^2); agreement: the largest
 * |X_own - X_cmsis| over a transform's bins divided by that transform's
 * largest |X|, over the window; each against a direct DFT in double on the
 * first rows. Output: key=value lines; instructions from the CMSDK timer
 * under QEMU -icount shift=0 (instructions, not cycles).
 */
#include <math.h>
#include <string.h>

#include "arm_const_structs.h"
#include "arm_math.h"
#include "kernels/powermap_body.h"
#include "semihost.h"

#define FL 32u           /* samples per subinterval (sim2) */
#define FR 4u            /* residues: bins per L-point DFT bin (the default) */
#define ROWS 166u        /* chirp rows of one sim2 window */
#define MAPS 16u         /* subintervals (maps) per window */
#define REF_ROWS 16u     /* rows checked against the double DFT */
#ifndef FFT_KEY
#define FFT_KEY "m4"     /* key prefix: the board's core */
#endif

/* Helium (MVE) builds of CMSIS-DSP take their instance from the length's
 * init function (rearranged twiddles); the others a constant one */
#if defined(ARM_MATH_MVEF) && !defined(ARM_MATH_AUTOVECTORIZE)
static arm_cfft_instance_f32 cfft_inst;
#define CFFT (&cfft_inst)
#else
#define CFFT (&arm_cfft_sR_f32_len32)
#endif

static float own_re[ROWS][FL * FR], own_im[ROWS][FL * FR]; /* [row][n * R + r] */
static float cm[ROWS][FR][2 * FL];                          /* [row][r][2 n + {0, 1}] */
static float in_re[ROWS][FR][FL], in_im[ROWS][FR][FL];
static crpfb_real tab[CRPFB__PM_TABLE_REALS(FL, FR)];
static double ref_re[FR * FL], ref_im[FR * FL], wc[FL], ws[FL];

/* L and R reach fft_rows as run-time values, as in the library (no
 * specialisation on the constants) */
static volatile uint32_t run_L = FL, run_R = FR;

static uint32_t lcg_state = 12345u;
static float uniform(void) /* [-1, 1) */
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return (float)(lcg_state >> 8) * (2.0f / 16777216.0f) - 1.0f;
}

static double cabs2(double re, double im) { return sqrt(re * re + im * im); }

/* where arm_cfft_f32 leaves bin q without its bit-reversal pass: its swap
 * list played on the indices (identity when the pass ran) */
static uint32_t gather[FL];
static void set_gather(int bit_reversed)
{
    const uint16_t *sw = CFFT->pBitRevTable;
    uint32_t i, n;
    for (n = 0; n < FL; n++)
        gather[n] = n;
    for (i = 0; bit_reversed && i + 1 < CFFT->bitRevLength; i += 2) {
        const uint32_t u = (uint32_t)sw[i] >> 3, v = (uint32_t)sw[i + 1] >> 3, t = gather[u];
        gather[u] = gather[v];
        gather[v] = t;
    }
}

static void fill_cmsis(void)
{
    uint32_t row, r, n;
    for (row = 0; row < ROWS; row++)
        for (r = 0; r < FR; r++)
            for (n = 0; n < FL; n++) {
                cm[row][r][2 * n] = in_re[row][r][n];
                cm[row][r][2 * n + 1] = in_im[row][r][n];
            }
}

/* largest |a - ref| / max |ref| over a transform, worst of the R of a row;
 * a from the own layout (which = 0) or CMSIS's (which = 1), ref [r][q] */
static double row_err(uint32_t row, int which, const double *b_re, const double *b_im)
{
    double worst = 0;
    uint32_t r, q;
    for (r = 0; r < FR; r++) {
        double peak = 0, diff = 0;
        for (q = 0; q < FL; q++) {
            const double br = b_re[r * FL + q], bi = b_im[r * FL + q];
            const double ar = which == 0 ? own_re[row][q * FR + r] : cm[row][r][2 * gather[q]];
            const double ai = which == 0 ? own_im[row][q * FR + r] : cm[row][r][2 * gather[q] + 1];
            const double m = cabs2(br, bi), d = cabs2(ar - br, ai - bi);
            peak = m > peak ? m : peak;
            diff = d > diff ? d : diff;
        }
        if (peak > 0 && diff / peak > worst)
            worst = diff / peak;
    }
    return worst;
}

/* The own output against CMSIS's (as it stands in cm, bins via gather) over
 * the window, and both against the double DFT on the first rows. */
static void check(double *own_vs_cmsis, double *own_err, double *cmsis_err)
{
    uint32_t row, r, n, q;
    *own_vs_cmsis = *own_err = *cmsis_err = 0;
    for (row = 0; row < ROWS; row++) {
        for (r = 0; r < FR; r++) /* CMSIS's output as the reference of the own */
            for (q = 0; q < FL; q++) {
                ref_re[r * FL + q] = cm[row][r][2 * gather[q]];
                ref_im[r * FL + q] = cm[row][r][2 * gather[q] + 1];
            }
        {
            const double e = row_err(row, 0, ref_re, ref_im);
            *own_vs_cmsis = e > *own_vs_cmsis ? e : *own_vs_cmsis;
        }
        if (row >= REF_ROWS)
            continue;
        for (r = 0; r < FR; r++)
            for (q = 0; q < FL; q++) {
                double sr = 0, si = 0;
                for (n = 0; n < FL; n++) { /* x_n exp(-j 2 pi q n / L) */
                    const uint32_t e = (q * n) % FL;
                    sr += in_re[row][r][n] * wc[e] + in_im[row][r][n] * ws[e];
                    si += in_im[row][r][n] * wc[e] - in_re[row][r][n] * ws[e];
                }
                ref_re[r * FL + q] = sr;
                ref_im[r * FL + q] = si;
            }
        {
            const double e0 = row_err(row, 0, ref_re, ref_im), e1 = row_err(row, 1, ref_re, ref_im);
            *own_err = e0 > *own_err ? e0 : *own_err;
            *cmsis_err = e1 > *cmsis_err ? e1 : *cmsis_err;
        }
    }
}

static unsigned long insns(uint32_t ticks, double ipt, uint32_t per)
{
    return (unsigned long)((double)ticks * ipt / per + 0.5);
}

int main(void)
{
    const double ipt = m4_timer_calibrate();
    const crpfb_real *tc = tab + 2u * FL * FR, *tsn = tc + FL;
    const uint32_t *perm = (const uint32_t *)(const void *)(tsn + FL);
    double d_br, own_err, cmsis_err_br, d, own_err2, cmsis_err;
    const uint32_t L = run_L, R = run_R;
    uint32_t row, r, n, t_own, t_cmsis, t_cmsis_br;

#if defined(ARM_MATH_MVEF) && !defined(ARM_MATH_AUTOVECTORIZE)
    if (arm_cfft_init_32_f32(&cfft_inst) != ARM_MATH_SUCCESS)
        m4_exit(2);
#endif
    /* ts and dc only shape the dechirp tables, unused here */
    crpfb__powermap_tables(FL, FR, (crpfb_real)(1.0 / 512.0), (crpfb_real)32.0, tab);
    for (n = 0; n < FL; n++) {
        wc[n] = cos(6.283185307179586 * n / FL);
        ws[n] = sin(6.283185307179586 * n / FL);
    }
    for (row = 0; row < ROWS; row++)
        for (r = 0; r < FR; r++)
            for (n = 0; n < FL; n++) {
                const float re = uniform(), im = uniform();
                in_re[row][r][n] = re;
                in_im[row][r][n] = im;
                own_re[row][perm[n] * FR + r] = re;
                own_im[row][perm[n] * FR + r] = im;
            }

    m4_timer_start();
    for (row = 0; row < ROWS; row++)
        fft_rows(own_re[row], own_im[row], L, R, tc, tsn);
    t_own = m4_timer_ticks();
    /* CMSIS as usually called: natural order out (bitReverseFlag = 1) */
    fill_cmsis();
    m4_timer_start();
    for (row = 0; row < ROWS; row++)
        for (r = 0; r < FR; r++)
            arm_cfft_f32(CFFT, cm[row][r], 0, 1);
    t_cmsis_br = m4_timer_ticks();
    set_gather(0);
    check(&d_br, &own_err, &cmsis_err_br);
    /* as CRPFB_WITH_CMSIS_FFT calls it: no bit-reversal pass, the map reads
     * bin q from where the transform left it */
    fill_cmsis();
    m4_timer_start();
    for (row = 0; row < ROWS; row++)
        for (r = 0; r < FR; r++)
            arm_cfft_f32(CFFT, cm[row][r], 0, 0);
    t_cmsis = m4_timer_ticks();
    set_gather(1);
    check(&d, &own_err2, &cmsis_err);
    d = d > d_br ? d : d_br;
    cmsis_err = cmsis_err > cmsis_err_br ? cmsis_err : cmsis_err_br;

    m4_printf("# the grid map's FFTs: L=%u, R=%u FFTs per chirp row, %u rows per sim2 window (%u maps)\n",
              FL, FR, ROWS, MAPS);
#ifdef CRPFB_PORT_SYSTICK
    m4_printf("# instructions: QEMU -icount shift=0, SysTick (guest instructions, not cycles)\n");
#else
    m4_printf("# instructions: QEMU -icount shift=0, CMSDK timer 0 (guest instructions, not cycles)\n");
#endif
    m4_printf("%s.fft.timer_instructions_per_tick=%.3f\n", FFT_KEY, ipt);
    m4_printf("%s.fft.L=%u\n", FFT_KEY, FL);
    m4_printf("%s.fft.R=%u\n", FFT_KEY, FR);
    m4_printf("%s.fft.rows_per_window=%u\n", FFT_KEY, ROWS);
    m4_printf("%s.fft.own.instructions_per_window=%lu\n", FFT_KEY, insns(t_own, ipt, 1));
    m4_printf("%s.fft.cmsis.instructions_per_window=%lu\n", FFT_KEY, insns(t_cmsis, ipt, 1));
    m4_printf("%s.fft.own.instructions_per_map=%lu\n", FFT_KEY, insns(t_own, ipt, MAPS));
    m4_printf("%s.fft.cmsis.instructions_per_map=%lu\n", FFT_KEY, insns(t_cmsis, ipt, MAPS));
    m4_printf("%s.fft.own.instructions_per_fft=%lu\n", FFT_KEY, insns(t_own, ipt, ROWS * FR));
    m4_printf("%s.fft.cmsis.instructions_per_fft=%lu\n", FFT_KEY, insns(t_cmsis, ipt, ROWS * FR));
    m4_printf("%s.fft.cmsis_bitrev.instructions_per_fft=%lu\n", FFT_KEY, insns(t_cmsis_br, ipt, ROWS * FR));
    m4_printf("%s.fft.cmsis_over_own=%.3f\n", FFT_KEY, t_own ? (double)t_cmsis / (double)t_own : 0.0);
    m4_printf("%s.fft.cmsis_bitrev_over_own=%.3f\n", FFT_KEY, t_own ? (double)t_cmsis_br / (double)t_own : 0.0);
    m4_printf("%s.fft.max_rel_diff=%.3e\n", FFT_KEY, d);
    m4_printf("%s.fft.own.max_rel_err_vs_double_dft=%.3e\n", FFT_KEY, own_err);
    m4_printf("%s.fft.cmsis.max_rel_err_vs_double_dft=%.3e\n", FFT_KEY, cmsis_err);
    /* float FFTs of 32 points: a few ulp of the peak (2^-24 = 6e-8) */
    m4_exit(own_err < 1e-5 && cmsis_err < 1e-5 && d < 1e-5 ? 0 : 1);
}
