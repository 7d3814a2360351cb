/*
 * threshold_table.c - precomputed detection thresholds (generated, do not edit).
 *
 * Made by:  make threshold-table
 * which runs: gen_threshold_table --threads 1 --fig14 --log LOG --out src/stats/threshold_table.c
 * (or, entry by entry, gen_threshold_table --only NAME --frag-dir DIR for each
 * entry, then gen_threshold_table --assemble DIR --out src/stats/threshold_table.c:
 * the same bits). This file was written by: ./build/bin/gen_threshold_table --assemble DIR --out src/stats/threshold_table.c
 *
 * Each entry: the detector configuration, run on noise-only windows
 * 0 .. windows-1 of crpfb_noise_cgg(0x5eedc0de, window, shape) (shape 0:
 * crpfb_noise_cgg_mix) by crpfb_calibrate;
 * GEV fitted to all metrics; GEV thresholds for pfa 1e-2 .. 1e-6; empirical
 * ones (crpfb_threshold_empirical) where windows * pfa >= 100, else NAN;
 * check = metrics of the first 8 windows. Values are hexadecimal floats of
 * the float build (real_size 4), decimal in the comments.
 */
#include <math.h>

#include "crpfb/crpfb_threshold.h"
#include "stats/threshold_table.h"

const crpfb_threshold_entry crpfb__threshold_table[22] = {
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim1/gauss --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim1/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 16.00915 sigma 2.22232 xi -0.09892399 nll 231656.2671 */
     0x1.00257cp+4f, 0x1.1c74fep+1f, -0x1.953152p-4f, 0x1.c47422301ebd8p+17,
     {{0x1.f5abab705adf5p-15, 0x1.50da393f37318p-17, -0x1.39fc4a5b49fep-18}, {0x1.50da393f37318p-17, 0x1.ec7e04aef797dp-16, -0x1.ddd8966c5363dp-19}, {-0x1.39fc4a5b49fep-18, -0x1.ddd8966c5363dp-19, 0x1.cb244331e997bp-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 24.22218 27.13038 29.44151 31.28149 32.74663 */
     {0x1.838e0cp+4f, 0x1.b2160ep+4f, 0x1.d7106ep+4f, 0x1.f480fcp+4f, 0x1.05f91ap+5f},
     /* empirical: 24.19393 27.62837 nan nan nan */
     {0x1.831a5ap+4f, 0x1.ba0dd2p+4f, NAN, NAN, NAN},
     8,
     {0x1.07747ep+4f, 0x1.7bd354p+3f, 0x1.0377bep+4f, 0x1.51a166p+4f, 0x1.021a1ep+4f, 0x1.22bcfap+4f, 0x1.0668b6p+4f, 0x1.1f3cc2p+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim1/cgg0.5 --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim1/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 15.82647 sigma 2.462228 xi -0.1018535 nll 241698.4819 */
     0x1.fa7274p+3f, 0x1.3b2a48p+1f, -0x1.a1313p-4f, 0x1.d8113daf98856p+17,
     {{0x1.3279b3b8b0cb3p-14, 0x1.90a830ef2ae01p-17, -0x1.4b08ad89914p-18}, {0x1.90a830ef2ae01p-17, 0x1.2cce2320b17cep-15, -0x1.016294084df2fp-18}, {-0x1.4b08ad89914p-18, -0x1.016294084df2fp-18, 0x1.b0115d97199abp-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 24.86969 28.0384 30.5396 32.51752 34.08191 */
     {0x1.8dea3ep+4f, 0x1.c09d4ap+4f, 0x1.e8a236p+4f, 0x1.0423ep+5f, 0x1.10a7cp+5f},
     /* empirical: 24.83629 28.54376 nan nan nan */
     {0x1.8d6174p+4f, 0x1.c8b33ep+4f, NAN, NAN, NAN},
     8,
     {0x1.09508ep+4f, 0x1.b610b2p+3f, 0x1.ed03e2p+3f, 0x1.47941p+4f, 0x1.147d32p+4f, 0x1.36a7b2p+4f, 0x1.22c09cp+4f, 0x1.3b8776p+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim2/gauss --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim2/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 27.37295 sigma 2.909754 xi -0.1274098 nll 256831.0993 */
     0x1.b5f798p+4f, 0x1.7472d2p+1f, -0x1.04ef7p-3f, 0x1.f59f8cb4f7d53p+17,
     {{0x1.a863042fbe669p-14, 0x1.cab8b8227fa3p-17, -0x1.6e412f68c6c2p-18}, {0x1.cab8b8227fa3p-17, 0x1.9a7e94004c2b9p-15, -0x1.3291ea4542288p-18}, {-0x1.6e412f68c6c2p-18, -0x1.3291ea4542288p-18, 0x1.8445e309c51ddp-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 37.5017 40.73848 43.14725 44.9432 46.28249 */
     {0x1.2c037ap+5f, 0x1.45e86ap+5f, 0x1.592d92p+5f, 0x1.678baep+5f, 0x1.72428cp+5f},
     /* empirical: 37.60722 41.23029 nan nan nan */
     {0x1.2cdb94p+5f, 0x1.49d7ap+5f, NAN, NAN, NAN},
     8,
     {0x1.ba4a5cp+4f, 0x1.aab8b6p+4f, 0x1.037b82p+5f, 0x1.3f4f88p+5f, 0x1.a6bb18p+4f, 0x1.062d16p+5f, 0x1.eef482p+4f, 0x1.f59282p+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim2/cgg0.5 --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim2/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 27.19264 sigma 3.192213 xi -0.129356 nll 265939.7825 */
     0x1.b3150cp+4f, 0x1.989a6cp+1f, -0x1.08ebc8p-3f, 0x1.03b4f21432385p+18,
     {{0x1.fe4dcf707f2eap-14, 0x1.0e9ab7de4c614p-16, -0x1.8da88cd74e20dp-18}, {0x1.0e9ab7de4c614p-16, 0x1.ec66329d8254ep-15, -0x1.4e54173f2a3cdp-18}, {-0x1.8da88cd74e20dp-18, -0x1.4e54173f2a3cdp-18, 0x1.7e3b4408a24ecp-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 38.25983 41.77168 44.37343 46.3046 47.73829 */
     {0x1.321422p+5f, 0x1.4e2c64p+5f, 0x1.62fccap+5f, 0x1.726fd2p+5f, 0x1.7de804p+5f},
     /* empirical: 38.38436 42.86954 nan nan nan */
     {0x1.33132cp+5f, 0x1.56f4dp+5f, NAN, NAN, NAN},
     8,
     {0x1.dc8d8ap+4f, 0x1.aa73ap+4f, 0x1.ecfb34p+4f, 0x1.46056ep+5f, 0x1.cca542p+4f, 0x1.0aa1fap+5f, 0x1.d78926p+4f, 0x1.1cbdb6p+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim3/gauss --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim3/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 33.97528 sigma 4.200039 xi -0.1594993 nll 291466.0787 */
     0x1.0fcd62p+5f, 0x1.0ccd7p+2f, -0x1.46a796p-3f, 0x1.1ca285096016cp+18,
     {{0x1.a3d0099bce9f7p-13, 0x1.1230d3c7ee5fep-16, -0x1.dfd3deeda7fe2p-19}, {0x1.1230d3c7ee5fep-16, 0x1.975867182f67cp-14, -0x1.3d90abdae488ep-18}, {-0x1.dfd3deeda7fe2p-19, -0x1.3d90abdae488ep-18, 0x1.fa20cc872879fp-21}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 47.66512 51.55746 54.24754 56.11036 57.40057 */
     {0x1.7d522ap+5f, 0x1.9c75bp+5f, 0x1.b1faf4p+5f, 0x1.c0e202p+5f, 0x1.cb345ep+5f},
     /* empirical: 47.48743 52.26677 nan nan nan */
     {0x1.7be64p+5f, 0x1.a22256p+5f, NAN, NAN, NAN},
     8,
     {0x1.201706p+5f, 0x1.21438cp+5f, 0x1.4702f4p+5f, 0x1.ba8306p+5f, 0x1.319ep+5f, 0x1.4418e2p+5f, 0x1.5c4142p+5f, 0x1.28cbap+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim3/cgg0.5 --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
    {"sim3/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 33.55072 sigma 4.41711 xi -0.1244216 nll 297851.0898 */
     0x1.0c67ep+5f, 0x1.1ab1fp+2f, -0x1.fda184p-4f, 0x1.22dec5bf00a4p+18,
     {{0x1.c7fba9ebfa974p-13, 0x1.8749fa3ec8595p-16, -0x1.a87653eb54b75p-20}, {0x1.8749fa3ec8595p-16, 0x1.bb4cff17a886bp-14, -0x1.a5399f316b9eep-19}, {-0x1.a87653eb54b75p-20, -0x1.a5399f316b9eep-19, 0x1.54b1ebb64e762p-23}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 49.02235 54.02029 57.76539 60.57697 62.68813 */
     {0x1.882dc8p+5f, 0x1.b0298ep+5f, 0x1.ce1f84p+5f, 0x1.e49da2p+5f, 0x1.f58148p+5f},
     /* empirical: 48.10785 53.25913 nan nan nan */
     {0x1.80dcdep+5f, 0x1.aa12b2p+5f, NAN, NAN, NAN},
     8,
     {0x1.21edbep+5f, 0x1.007f6ap+5f, 0x1.203938p+5f, 0x1.e1493ep+5f, 0x1.37d64p+5f, 0x1.57bf58p+5f, 0x1.37f66ap+5f, 0x1.19a2b2p+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim2-m64/gauss --fig14 --psi-dir DIR --frag-dir DIR --log LOG */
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
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim1-grid/gauss --frag-dir DIR --log LOG */
    {"sim1-grid/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 15.65625 sigma 2.241274 xi -0.1028593 nll 232260.8567 */
     0x1.f50006p+3f, 0x1.1ee214p+1f, -0x1.a54fd8p-4f, 0x1.c5a26da984c71p+17,
     {{0x1.fd756cad86b2ep-15, 0x1.4d136dcb9393bp-17, -0x1.38a8061076afep-18}, {0x1.4d136dcb9393bp-17, 0x1.f2f4c9b8adff5p-16, -0x1.e1564324114e8p-19}, {-0x1.38a8061076afep-18, -0x1.e1564324114e8p-19, 0x1.c27b3af8b47c3p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 23.87042 26.73827 28.99674 30.77858 32.18463 */
     {0x1.7ded3ep+4f, 0x1.abcff2p+4f, 0x1.cff2aap+4f, 0x1.ec751p+4f, 0x1.017a1ep+5f},
     /* empirical: 23.87074 27.2881 nan nan nan */
     {0x1.7dee88p+4f, 0x1.b49c0cp+4f, NAN, NAN, NAN},
     8,
     {0x1.07747ep+4f, 0x1.77545ap+3f, 0x1.0377bep+4f, 0x1.51a166p+4f, 0x1.eaa41p+3f, 0x1.09dc9p+4f, 0x1.e476ccp+3f, 0x1.1f3cc2p+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim1-grid/cgg0.5 --frag-dir DIR --log LOG */
    {"sim1-grid/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 15.48231 sigma 2.468324 xi -0.1038476 nll 241822.5122 */
     0x1.ef6f1cp+3f, 0x1.3bf20ap+1f, -0x1.a95c1cp-4f, 0x1.d84f419065d88p+17,
     {{0x1.33854ce6518cp-14, 0x1.8bf38fd3bc012p-17, -0x1.46eecf6f1e7fp-18}, {0x1.8bf38fd3bc012p-17, 0x1.2da2b72af4b91p-15, -0x1.008dbf2470b9cp-18}, {-0x1.46eecf6f1e7fp-18, -0x1.008dbf2470b9cp-18, 0x1.a7c1dd073150cp-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 24.50969 27.65029 30.11794 32.06038 33.58968 */
     {0x1.8827aep+4f, 0x1.ba679ap+4f, 0x1.e1e316p+4f, 0x1.007ba8p+5f, 0x1.0cb7a8p+5f},
     /* empirical: 24.51138 28.16239 nan nan nan */
     {0x1.882e9ap+4f, 0x1.c29922p+4f, NAN, NAN, NAN},
     8,
     {0x1.e9ce16p+3f, 0x1.b3f7f4p+3f, 0x1.d89ab6p+3f, 0x1.47941p+4f, 0x1.04ca6ep+4f, 0x1.36a7b2p+4f, 0x1.22c09cp+4f, 0x1.3b7d8p+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim2-grid/gauss --frag-dir DIR --log LOG */
    {"sim2-grid/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 26.88894 sigma 2.959229 xi -0.1304155 nll 258338.4278 */
     0x1.ae3914p+4f, 0x1.7ac8p+1f, -0x1.0b1744p-3f, 0x1.f89136c358fb5p+17,
     {{0x1.b5632c17afe35p-14, 0x1.ca30cc9bbad36p-17, -0x1.6697208be62b2p-18}, {0x1.ca30cc9bbad36p-17, 0x1.a7388a5d409f3p-15, -0x1.32d2bf4f1f75ep-18}, {-0x1.6697208be62b2p-18, -0x1.32d2bf4f1f75ep-18, 0x1.71efb72606b11p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 37.12589 40.36183 42.75333 44.52412 45.83553 */
     {0x1.2901dp+5f, 0x1.42e506p+5f, 0x1.5606d4p+5f, 0x1.643164p+5f, 0x1.6eaf2cp+5f},
     /* empirical: 37.18825 41.00343 nan nan nan */
     {0x1.29818ap+5f, 0x1.480708p+5f, NAN, NAN, NAN},
     8,
     {0x1.a64bf8p+4f, 0x1.a16c1cp+4f, 0x1.ded1c4p+4f, 0x1.39d684p+5f, 0x1.9d70aep+4f, 0x1.f51bb8p+4f, 0x1.edbe0cp+4f, 0x1.e39c7ep+4f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim2-grid/cgg0.5 --frag-dir DIR --log LOG */
    {"sim2-grid/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 26.7214 sigma 3.231085 xi -0.1327383 nll 266930.7284 */
     0x1.ab8ad6p+4f, 0x1.9d943p+1f, -0x1.0fd91cp-3f, 0x1.04acae9dbed2cp+18,
     {{0x1.04cb1f87c8bfbp-13, 0x1.0b887f0632bf4p-16, -0x1.88fba1c2f0cdcp-18}, {0x1.0b887f0632bf4p-16, 0x1.f66e20b1173bfp-15, -0x1.4f46a460255c8p-18}, {-0x1.88fba1c2f0cdcp-18, -0x1.4f46a460255c8p-18, 0x1.71ea496f90484p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 37.84519 41.33197 43.8951 45.78283 47.1734 */
     {0x1.2ec2f2p+5f, 0x1.4aa7ep+5f, 0x1.5f292ap+5f, 0x1.6e433ep+5f, 0x1.796322p+5f},
     /* empirical: 37.91 42.37023 nan nan nan */
     {0x1.2f47acp+5f, 0x1.52f63cp+5f, NAN, NAN, NAN},
     8,
     {0x1.ad3fc6p+4f, 0x1.aa73ap+4f, 0x1.e8db58p+4f, 0x1.46056ep+5f, 0x1.cca542p+4f, 0x1.0aa1fap+5f, 0x1.d6a78p+4f, 0x1.11f854p+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim3-grid/gauss --frag-dir DIR --log LOG */
    {"sim3-grid/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 33.00465 sigma 4.146492 xi -0.1610121 nll 290116.2559 */
     0x1.080984p+5f, 0x1.096022p+2f, -0x1.49c0b8p-3f, 0x1.1b51105ffb43ap+18,
     {{0x1.9cb06d77853fdp-13, 0x1.15d66f1d964fep-16, -0x1.1ed4724cfe5adp-18}, {0x1.15d66f1d964fep-16, 0x1.8f265fcfede9p-14, -0x1.5699a115f5072p-18}, {-0x1.1ed4724cfe5adp-18, -0x1.5699a115f5072p-18, 0x1.52510a2d9355fp-20}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 46.47871 50.28854 52.91242 54.72308 55.97281 */
     {0x1.73d466p+5f, 0x1.924eeep+5f, 0x1.a74ca2p+5f, 0x1.b5c8dcp+5f, 0x1.bfc84ep+5f},
     /* empirical: 46.33773 50.89361 nan nan nan */
     {0x1.72b3acp+5f, 0x1.97261cp+5f, NAN, NAN, NAN},
     8,
     {0x1.1df67cp+5f, 0x1.174064p+5f, 0x1.3ba594p+5f, 0x1.ac2b9ap+5f, 0x1.2fdaacp+5f, 0x1.389b82p+5f, 0x1.582c6p+5f, 0x1.229ebap+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --only sim3-grid/cgg0.5 --frag-dir DIR --log LOG */
    {"sim3-grid/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 32.60601 sigma 4.354668 xi -0.1273532 nll 296350.8331 */
     0x1.04d91ap+5f, 0x1.16b2ep+2f, -0x1.04d1c2p-3f, 0x1.2167b5515e94bp+18,
     {{0x1.bb34d219586bfp-13, 0x1.728d671506772p-16, -0x1.b220f4d97e75dp-20}, {0x1.728d671506772p-16, 0x1.af715d9c93f69p-14, -0x1.ab1a7cf8502d3p-19}, {-0x1.b220f4d97e75dp-20, -0x1.ab1a7cf8502d3p-19, 0x1.751d2d8ae83p-23}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 47.76623 52.61189 56.21843 58.90777 60.91356 */
     {0x1.7e213cp+5f, 0x1.a4e528p+5f, 0x1.c1bf56p+5f, 0x1.d7431ep+5f, 0x1.e74ef6p+5f},
     /* empirical: 46.93128 51.95775 nan nan nan */
     {0x1.777344p+5f, 0x1.9fa97ap+5f, NAN, NAN, NAN},
     8,
     {0x1.12b26ep+5f, 0x1.fe89b6p+4f, 0x1.170b18p+5f, 0x1.cfec64p+5f, 0x1.325a84p+5f, 0x1.4d5f62p+5f, 0x1.34e238p+5f, 0x1.140eccp+5f}},
    /* computed by: build/bin/gen_threshold_table --threads 2 --kernel avx2 --only best-sim1/gauss --frag-dir DIR --log LOG */
    {"best-sim1/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0}},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 58.23062 sigma 7.756277 xi -0.1010098 nll 356373.5978 */
     0x1.d1d85p+5f, 0x1.f066d8p+2f, -0x1.9dbc76p-4f, 0x1.5c0566429d233p+18,
     {{0x1.716044a30c104p-11, 0x1.c0634ef4f5443p-14, -0x1.65c7145f8851ep-17}, {0x1.c0634ef4f5443p-14, 0x1.6c8c0918d9ed2p-12, -0x1.350f3b77c6374p-17}, {-0x1.65c7145f8851ep-17, -0x1.350f3b77c6374p-17, 0x1.16e0bdd1e9359p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 86.76875 96.79873 104.7312 111.0163 115.9971 */
     {0x1.5b1334p+6f, 0x1.8331e6p+6f, 0x1.a2ecc8p+6f, 0x1.bc10bcp+6f, 0x1.cffd06p+6f},
     /* empirical: 86.73267 98.55716 nan nan nan */
     {0x1.5aee4p+6f, 0x1.8a3a88p+6f, NAN, NAN, NAN},
     8,
     {0x1.b19c82p+5f, 0x1.539aeep+5f, 0x1.bc65a8p+5f, 0x1.17786ep+6f, 0x1.a2c7a4p+5f, 0x1.10e874p+6f, 0x1.a98fp+5f, 0x1.5b4e2ep+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 2 --kernel avx2 --only best-sim1/cgg0.5 --frag-dir DIR --log LOG */
    {"best-sim1/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0}},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 58.52881 sigma 7.874565 xi -0.1013458 nll 357924.1842 */
     0x1.d43bp+5f, 0x1.f7f8dep+2f, -0x1.9f1cdp-4f, 0x1.5d890bc924c3cp+18,
     {{0x1.83a9710ee785ep-11, 0x1.eb393048543a4p-14, -0x1.d34e5669afa87p-17}, {0x1.eb393048543a4p-14, 0x1.7c11001b5b8bfp-12, -0x1.73057314f10c6p-17}, {-0x1.d34e5669afa87p-17, -0x1.73057314f10c6p-17, 0x1.770909fbf1264p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 87.48151 97.64493 105.6768 112.0356 117.0709 */
     {0x1.5ded1p+6f, 0x1.869468p+6f, 0x1.a6b4fep+6f, 0x1.c0247cp+6f, 0x1.d448a4p+6f},
     /* empirical: 87.6291 99.48499 nan nan nan */
     {0x1.5e8434p+6f, 0x1.8df0a2p+6f, NAN, NAN, NAN},
     8,
     {0x1.e9b826p+5f, 0x1.d14058p+5f, 0x1.1235b2p+6f, 0x1.1748e4p+6f, 0x1.1b903ap+6f, 0x1.0c0984p+6f, 0x1.bbd788p+5f, 0x1.7be53ep+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --kernel avx2 --only best-sim2/gauss --frag-dir DIR --log LOG */
    {"best-sim2/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0,
      .front_end.adaptive = 1,
      .followup = {.candidates = 6, .spans = 2, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0, .keep = 1}},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 97.65243 sigma 10.15205 xi -0.1348519 nll 381273.8972 */
     0x1.869c16p+6f, 0x1.44dd98p+3f, -0x1.142d3cp-3f, 0x1.7456796b89e5ep+18,
     {{0x1.3eeccf1135ed8p-10, 0x1.386798f9190f6p-13, -0x1.1457c39e1671fp-16}, {0x1.386798f9190f6p-13, 0x1.33e4f3969ddb6p-11, -0x1.ee1225c696aaep-17}, {-0x1.1457c39e1671fp-16, -0x1.ee1225c696aaep-17, 0x1.42ff1e4ad7099p-19}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 132.4511 143.2755 151.1938 156.9973 161.2516 */
     {0x1.08e6f2p+7f, 0x1.1e8d08p+7f, 0x1.2e6334p+7f, 0x1.39fe98p+7f, 0x1.4280ccp+7f},
     /* empirical: 132.5694 145.7755 nan nan nan */
     {0x1.092386p+7f, 0x1.238d0ep+7f, NAN, NAN, NAN},
     8,
     {0x1.7e1126p+6f, 0x1.75b22ep+6f, 0x1.74133cp+6f, 0x1.0eb382p+7f, 0x1.5dc1ecp+6f, 0x1.b08e44p+6f, 0x1.a09684p+6f, 0x1.f28768p+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --kernel avx2 --only best-sim2/cgg0.5 --frag-dir DIR --log LOG */
    {"best-sim2/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0,
      .front_end.adaptive = 1,
      .followup = {.candidates = 6, .spans = 2, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0, .keep = 1}},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 98.10748 sigma 10.28342 xi -0.1348225 nll 382472.0661 */
     0x1.886e1p+6f, 0x1.4911c2p+3f, -0x1.141dd8p-3f, 0x1.7582043b22d01p+18,
     {{0x1.3fd82308cb509p-10, 0x1.1ffd1e56f437bp-13, -0x1.87c6ecb72234cp-17}, {0x1.1ffd1e56f437bp-13, 0x1.36c951d3e4cb9p-11, -0x1.9792ccbd5db72p-17}, {-0x1.87c6ecb72234cp-17, -0x1.9792ccbd5db72p-17, 0x1.99c797aa9c146p-20}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 133.3586 144.3248 152.3475 158.2279 162.5388 */
     {0x1.0ab794p+7f, 0x1.20a65p+7f, 0x1.30b1eap+7f, 0x1.3c74aap+7f, 0x1.4513dep+7f},
     /* empirical: 132.751 147.543 nan nan nan */
     {0x1.098082p+7f, 0x1.27160ap+7f, NAN, NAN, NAN},
     8,
     {0x1.64b6d6p+6f, 0x1.7f17d4p+6f, 0x1.8f326ap+6f, 0x1.edcea4p+6f, 0x1.53f29ap+6f, 0x1.ba3c6cp+6f, 0x1.930106p+6f, 0x1.0922fep+7f}},
    /* computed by: build/bin/gen_threshold_table --threads 2 --kernel avx2 --only best-sim3/gauss --frag-dir DIR --log LOG */
    {"best-sim3/gauss",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 1, .whole = 1, .bank_weight = 0x1p+0}},
     0x1p+0, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 79.294 sigma 9.669747 xi -0.1649061 nll 374571.7435 */
     0x1.3d2d0ep+6f, 0x1.356e92p+3f, -0x1.51ba46p-3f, 0x1.6dcaef95a558ap+18,
     {{0x1.17c1b232d3487p-10, 0x1.61aeb85e24fe6p-14, -0x1.3f52aec04816ep-17}, {0x1.61aeb85e24fe6p-14, 0x1.0e8748be4c80ep-11, -0x1.8be0dd6b65f26p-17}, {-0x1.3f52aec04816ep-17, -0x1.8be0dd6b65f26p-17, 0x1.394bfec17dac2p-20}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 110.4703 119.1605 125.0921 129.1488 131.9237 */
     {0x1.b9e198p+6f, 0x1.dca462p+6f, 0x1.f45e56p+6f, 0x1.024c2ep+7f, 0x1.07d8f4p+7f},
     /* empirical: 110.3188 119.9738 nan nan nan */
     {0x1.b9468p+6f, 0x1.dfe52p+6f, NAN, NAN, NAN},
     8,
     {0x1.3c921p+6f, 0x1.4f090cp+6f, 0x1.54ba02p+6f, 0x1.e6661cp+6f, 0x1.45e494p+6f, 0x1.694ccep+6f, 0x1.a0af4cp+6f, 0x1.6ecceep+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 2 --kernel avx2 --only best-sim3/cgg0.5 --frag-dir DIR --log LOG */
    {"best-sim3/cgg0.5",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 1, .whole = 1, .bank_weight = 0x1p+0}},
     0x1p-1, 0x5eedc0deu, 0u, 100000u, 100000u, 4u,
     /* mu 79.76396 sigma 9.775261 xi -0.1558206 nll 376062.5422 */
     0x1.3f0e4cp+6f, 0x1.38cefp+3f, -0x1.3f1edep-3f, 0x1.6f3fa2b32430ep+18,
     {{0x1.19baa43c12002p-10, 0x1.6c81d7b1fd126p-14, -0x1.ae1ae0b6f03f3p-18}, {0x1.6c81d7b1fd126p-14, 0x1.11cc84f3d653fp-11, -0x1.48c871a6e6d92p-17}, {-0x1.ae1ae0b6f03f3p-18, -0x1.48c871a6e6d92p-17, 0x1.430604b3306b2p-21}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 111.8642 121.1147 127.5624 132.0652 135.2105 */
     {0x1.bf74e4p+6f, 0x1.e47572p+6f, 0x1.fe3fep+6f, 0x1.082166p+7f, 0x1.0e6bc8p+7f},
     /* empirical: 111.3242 122.0344 nan nan nan */
     {0x1.bd4bfep+6f, 0x1.e8233ap+6f, NAN, NAN, NAN},
     8,
     {0x1.1cf17p+6f, 0x1.744274p+6f, 0x1.47f3e2p+6f, 0x1.cbc356p+6f, 0x1.3cb1eep+6f, 0x1.a88f9p+6f, 0x1.8a4a08p+6f, 0x1.8c431p+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --kernel avx2 --only best-sim1/mix --frag-dir DIR --log LOG */
    {"best-sim1/mix",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 8, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 1, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0}},
     0x0p+0, 0x5eedc0deu, 0u, 400000u, 400000u, 4u,
     /* mu 58.40634 sigma 7.825472 xi -0.1034041 nll 1428601.798 */
     0x1.d3402ep+5f, 0x1.f4d48ap+2f, -0x1.a78b06p-4f, 0x1.5cc79cc436e2p+20,
     {{0x1.7e7a48e59712p-13, 0x1.dd6ac2617bc3ap-16, -0x1.cb65592dfca4p-19}, {0x1.dd6ac2617bc3ap-16, 0x1.76716599b365p-14, -0x1.6fb8c11d795a8p-19}, {-0x1.cb65592dfca4p-19, -0x1.6fb8c11d795a8p-19, 0x1.7106cbc45c736p-21}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 87.05325 97.03534 104.8865 111.073 115.9486 */
     {0x1.5c3688p+6f, 0x1.84243p+6f, 0x1.a38bccp+6f, 0x1.bc4abep+6f, 0x1.cfcb62p+6f},
     /* empirical: 87.13783 98.93186 nan nan nan */
     {0x1.5c8d24p+6f, 0x1.8bba3ap+6f, NAN, NAN, NAN},
     8,
     {0x1.b19c82p+5f, 0x1.d6eab8p+5f, 0x1.f7478p+5f, 0x1.162f3p+6f, 0x1.18ea7ap+6f, 0x1.10e874p+6f, 0x1.fa51fcp+5f, 0x1.5971ccp+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 1 --kernel avx2 --only best-sim2/mix --frag-dir DIR --log LOG */
    {"best-sim2/mix",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 16, .blocks = 1,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+6, .f_max = 0x1.4p+6,
      .c_min = -0x1.ep+6, .c_max = 0x1.ep+6, .prior = 2, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u, .evaluation = 1, .grid.df = 0x0p+0, .grid.dc = 0x0p+0,
      .front_end.adaptive = 1,
      .followup = {.candidates = 6, .spans = 2, .freq_cells = 4, .chirp_cells = 4, .levels = 3, .whole = 1, .bank_weight = 0x1p+0, .keep = 1}},
     0x0p+0, 0x5eedc0deu, 0u, 400000u, 400000u, 4u,
     /* mu 97.84232 sigma 10.21531 xi -0.1258801 nll 1528341.812 */
     0x1.875e8ap+6f, 0x1.46e3d8p+3f, -0x1.01cd6ap-3f, 0x1.75215cfc4fc67p+20,
     {{0x1.3085ded48d9efp-12, 0x1.0193c6166aa76p-15, -0x1.fc77d3cab7683p-21}, {0x1.0193c6166aa76p-15, 0x1.2b789fab0e6fep-13, -0x1.f58a9511d41ep-20}, {-0x1.fc77d3cab7683p-21, -0x1.f58a9511d41ep-20, 0x1.83d29ffbd052ap-25}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 133.5147 144.9776 153.5382 159.9435 164.7369 */
     {0x1.0b0782p+7f, 0x1.21f486p+7f, 0x1.331394p+7f, 0x1.3fe312p+7f, 0x1.49794ep+7f},
     /* empirical: 132.7596 145.5197 nan nan nan */
     {0x1.0984eap+7f, 0x1.230a18p+7f, NAN, NAN, NAN},
     8,
     {0x1.7e1126p+6f, 0x1.a6069p+6f, 0x1.98af1ep+6f, 0x1.ee5e58p+6f, 0x1.6bd84cp+6f, 0x1.b08e44p+6f, 0x1.83a66ap+6f, 0x1.e414fcp+6f}},
    /* computed by: build/bin/gen_threshold_table --threads 2 --kernel avx2 --only best-sim3/mix --frag-dir DIR --log LOG */
    {"best-sim3/mix",
     {.sample_rate = 0x1p+9, .samples_per_sub = 32, .subs_per_block = 4, .blocks = 4,
      .filters = 2000, .particles = 1, .f_min = -0x1.4p+5, .f_max = 0x1.4p+5,
      .c_min = -0x1.04p+8, .c_max = 0x1.04p+8, .prior = 3, .sigma_v = 0x1.4p+2, .q = 5,
      .seed = 1u,
      .front_end.adaptive = 1,
      .followup = {.candidates = 8, .spans = 1, .freq_cells = 4, .chirp_cells = 4, .levels = 1, .whole = 1, .bank_weight = 0x1p+0}},
     0x0p+0, 0x5eedc0deu, 0u, 400000u, 400000u, 4u,
     /* mu 79.50607 sigma 9.75256 xi -0.1502301 nll 1504057.359 */
     0x1.3e0636p+6f, 0x1.3814f8p+3f, -0x1.33abd8p-3f, 0x1.6f3395bd8dd7p+20,
     {{0x1.159eeb27d589ep-12, 0x1.6a74582e60231p-16, -0x1.1baa87edffc2dp-20}, {0x1.6a74582e60231p-16, 0x1.0e46e97380446p-13, -0x1.18f7442ce0dbep-19}, {-0x1.1baa87edffc2dp-20, -0x1.18f7442ce0dbep-19, 0x1.d832f9882a8e3p-25}},
     5,
     {0.01, 0.001, 0.0001, 1e-05, 1e-06},
     /* GEV: 111.8977 121.4248 128.1514 132.9099 136.2769 */
     {0x1.bf9736p+6f, 0x1.e5b3p+6f, 0x1.004d86p+7f, 0x1.09d1e2p+7f, 0x1.108dcp+7f},
     /* empirical: 111.1429 122.2882 nan nan nan */
     {0x1.bc925cp+6f, 0x1.e9272p+6f, NAN, NAN, NAN},
     8,
     {0x1.3c921p+6f, 0x1.6caecp+6f, 0x1.470fcap+6f, 0x1.c14a8ap+6f, 0x1.37639ep+6f, 0x1.694ccep+6f, 0x1.6798f6p+6f, 0x1.a29716p+6f}},
};

const size_t crpfb__threshold_table_n = 22;
