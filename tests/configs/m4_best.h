/* m4_best.h - Cortex-M4F firmware for the best detector: the exact bank
 * behind the phase front end (shape 0.5 only: no pow), with the coherent
 * follow-up; no grid evaluation (its sim2 workspace, 208,000 bytes, does not
 * fit a Cortex-M4 part), no comparison detectors, no whitening
 * (make footprint: m4.best.detector_image_text_bytes). */
#ifndef CRPFB_TESTS_CONFIG_M4_BEST_H
#define CRPFB_TESTS_CONFIG_M4_BEST_H
#include "m4f.h"
#define CRPFB_WITH_CRPF 0
#define CRPFB_WITH_FB_CRPF 0
#define CRPFB_WITH_CHAIN 0
#define CRPFB_WITH_GRID 0
#define CRPFB_FRONT_END_ANY_SHAPE 0
#define CRPFB_WITH_FOLLOWUP_KEEP 0 /* the image runs the beyond preset: all candidates in full */
#define CRPFB_WITH_WHITEN 0 /* no preset whitens yet */
#define CRPFB_M4_IMAGE_BEST 1 /* detector_main.c: the image runs the best detector's preset */
#endif
