/* m4_paper.h - Cortex-M4F firmware that runs only the paper's detector (the
 * exact one-particle bank): every optional feature left out, so the image
 * carries none of their code (make footprint: m4.detector_image_text_bytes). */
#ifndef CRPFB_TESTS_CONFIG_M4_PAPER_H
#define CRPFB_TESTS_CONFIG_M4_PAPER_H
#include "m4f.h"
#define CRPFB_WITH_GRID 0
#define CRPFB_WITH_CRPF 0
#define CRPFB_WITH_FB_CRPF 0
#define CRPFB_WITH_CHAIN 0
#define CRPFB_WITH_FOLLOWUP 0
#define CRPFB_WITH_FRONT_END 0
#define CRPFB_WITH_WHITEN 0
#endif
