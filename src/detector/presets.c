/* presets.c - the paper's configurations (docs/spec.md §8) and the best detector's. */
#include <string.h>

#include "crpfb/crpfb_detector.h"

/* Common to the paper's experiments (docs/spec.md §8): ts = 1/512 s, L = 32
 * (subinterval 1/16 s), M = 2000 one-particle filters, q = 5. */
static void config_common(crpfb_config *cfg)
{
    memset(cfg, 0, sizeof *cfg); /* every option not named below: its default */
    cfg->sample_rate = 512.0;
    cfg->samples_per_sub = 32;
    cfg->subs_per_block = 16;
    cfg->blocks = 1;
    cfg->filters = 2000;
    cfg->particles = 1;
    cfg->f_min = -80.0;
    cfg->f_max = 80.0;
    cfg->c_min = -120.0;
    cfg->c_max = 120.0;
    cfg->prior = CRPFB_PRIOR_COND2;
    cfg->sigma_v = 5.0;
    cfg->q = 5;
    cfg->seed = 1;
    cfg->algorithm = CRPFB_ALGO_BANK; /* the paper's detector: no front end, no follow-up */
    cfg->evaluation = CRPFB_EVAL_EXACT;
}

void crpfb_config_sim1(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 8; /* T = 0.5 s */
    cfg->prior = CRPFB_PRIOR_COND1;
}

void crpfb_config_sim2(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg); /* T = 1 s, condition 2 */
}

void crpfb_config_sim3(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 4; /* 4 blocks x 4 subintervals, T = 1 s */
    cfg->blocks = 4;
    cfg->f_min = -40.0;
    cfg->f_max = 40.0;
    cfg->c_min = -260.0;
    cfg->c_max = 260.0;
    cfg->prior = CRPFB_PRIOR_COND3;
}

void crpfb_config_beyond_paper(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    crpfb_config_sim2(cfg);
    cfg->followup.candidates = 8;
    cfg->followup.spans = 2;
    cfg->followup.freq_cells = 4;
    cfg->followup.chirp_cells = 4;
    cfg->followup.levels = 3;   /* spans of 0.5 s, 0.25 s and 0.125 s */
    cfg->followup.whole = 1;    /* and the whole second along a cubic IF */
    cfg->followup.bank_weight = 1.0; /* plus the bank's own Psi */
    cfg->front_end.shape = 0.5; /* sim2's noise is CGG(0.5) */
}

/* The best detector on a geometry: the adaptive front end (no noise model),
 * the bank, and the follow-up's coherent spans (`levels` of them, each half
 * the one before, from block / spans) plus the whole block along a cubic IF
 * and the bank's own Psi. */
static void best(crpfb_config *cfg, uint32_t spans, uint32_t levels)
{
    cfg->followup.candidates = 8;
    cfg->followup.spans = spans;
    cfg->followup.freq_cells = 4;
    cfg->followup.chirp_cells = 4;
    cfg->followup.levels = levels;
    cfg->followup.whole = 1;
    cfg->followup.bank_weight = 1.0;
    cfg->front_end.shape = 0.0;
    cfg->front_end.adaptive = 1;
}

void crpfb_config_best_sim1(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    crpfb_config_sim1(cfg);
    best(cfg, 1, 3); /* K = 8: spans of 0.5, 0.25 and 0.125 s */
    /* the mean and sd of best-sim1/mix's GEV (crpfb_gev_moments), for
     * known_power (crpfb_front_end_options) */
    cfg->front_end.h0_mean = 62.1912259;
    cfg->front_end.h0_sd = 8.92707558;
}

void crpfb_config_best_sim2(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    crpfb_config_sim2(cfg);
    best(cfg, 2, 3); /* K = 16: spans of 0.5, 0.25 and 0.125 s */
    /* the bank on the grid evaluation: a fifth of the exact bank's time at
     * the same Pd (within 0.003 at -12 and -14 dB, s1, P_fa 1e-3, Gaussian
     * and CGG(0.5) noise: tools/bench/bench_best.c) */
    cfg->evaluation = CRPFB_EVAL_GRID;
    /* 6 candidates on the first level, the best of them on the others and
     * the whole block: half the time of 8 in full, Pd within 0.003 of it
     * (the same sample; docs/best.md) */
    cfg->followup.candidates = 6;
    cfg->followup.keep = 1;
    cfg->front_end.h0_mean = 102.596054; /* best-sim2/mix's, as for sim1 */
    cfg->front_end.h0_sd = 11.4095542;
}

void crpfb_config_best_sim3(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    crpfb_config_sim3(cfg);
    /* blocks of K = 4 (0.25 s): each block coherent along a line and a
     * cubic; shorter spans lose in s2's sinusoidal IF (tools/research/
     * best_presets.py: 0.33 against 0.40 at -13 dB in Gaussian noise) */
    best(cfg, 1, 1);
    cfg->front_end.h0_mean = 83.8578154; /* best-sim3/mix's, as for sim1 */
    cfg->front_end.h0_sd = 10.6625714;
}

void crpfb_config_default(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
}
