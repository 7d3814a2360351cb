/*
 * threshold_table.c - precomputed detection thresholds (generated, do not edit).
 *
 * Made by:  make threshold-table
 * which ran: /tmp/my/build/bin/gen_threshold_table --only sim2-m64/gauss --scale 100 --out /tmp/my/tt_small.c
 *
 * Each entry: the detector configuration, run on noise-only windows
 * 0 .. windows-1 of crpfb_noise_cgg(0x5eedc0de, window, shape) by crpfb_calibrate;
 * GEV fitted to all metrics; GEV thresholds for pfa 1e-2 .. 1e-6; empirical
 * ones (crpfb_threshold_empirical) where windows * pfa >= 100, else NAN;
 * check = metrics of the first 8 windows. Values are hexadecimal floats of
 * the float build (real_size 4), decimal in the comments.
 */
#include <math.h>

#include "crpfb/crpfb_threshold.h"

const crpfb_threshold_entry crpfb__threshold_table[1] = {
    {"sim2-m64/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 64, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p+0, 0x5eedc0deu, 0u, 20000u, 20000u, 4u,
     /* mu 24.39373 sigma 2.749433 xi -0.119561 nll 50345.01456 */
     0x1.864cb4p+4f, 0x1.5fed68p+1f, -0x1.e9b8d4p-4f, 0x1.89520773f6c42p+15,
     {{0x1.decc1da807a03p-12, 0x1.1bca03ae81142p-14, -0x1.e43ebc6d0eaf2p-16}, {0x1.1bca03ae81142p-14, 0x1.d1d7f8aea3c75p-13, -0x1.85033f557f897p-16}, {-0x1.e43ebc6d0eaf2p-16, -0x1.85033f557f897p-16, 0x1.17722d24bac1p-16}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 34.1222 37.32056 39.74418 41.58417 42.98132 */
     {0x1.10fa42p+5f, 0x1.2a908p+5f, 0x1.3df414p+5f, 0x1.4cac6p+5f, 0x1.57d9cp+5f},
     /* empirical: 34.17307 nan nan nan nan */
     {0x1.11627p+5f, NAN, NAN, NAN, NAN},
     8,
     {0x1.aff57cp+4f, 0x1.aab8b6p+4f, 0x1.d1ca38p+4f, 0x1.2cfeb6p+5f, 0x1.701ed8p+4f, 0x1.004dc8p+5f, 0x1.cce568p+4f, 0x1.dbf932p+4f}},
};

const size_t crpfb__threshold_table_n = 1;
