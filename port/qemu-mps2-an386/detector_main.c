/*
 * detector_main.c - the smallest use of the detector (configure, initialise,
 * process one window, read the decision), linked with --gc-sections: its
 * size minus that of symcheck_main's empty image is the code a firmware pays
 * for the detector path alone (no GEV, thresholds or noise generator),
 * libgcc and libm helpers included. Reported by make footprint.
 */
#include "crpfb/crpfb.h"

#ifdef CRPFB_M4_IMAGE_BEST /* the best detector (tests/configs/m4_best.h) */
#define PRESET crpfb_config_beyond_paper
#define WS_BYTES (CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1) + CRPFB_FOLLOWUP_BYTES(8, 16, 32, 1) + \
                  CRPFB_FOLLOWUP_SEARCH_BYTES(8, 16, 32, 3, 1, 4, 4) + \
                  CRPFB_FRONT_END_BYTES(16, 32, 1))
#else
#define PRESET crpfb_config_sim2
#define WS_BYTES CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1)
#endif
static unsigned char ws[WS_BYTES] __attribute__((aligned(CRPFB_SEGMENT_ALIGN)));
static crpfb_real window[2 * 512];
static crpfb_detector det;

int main(void);
int main(void)
{
    crpfb_config cfg;
    crpfb_result res;
    PRESET(&cfg);
    if (crpfb_init(&det, &cfg, ws, sizeof ws, NULL) != CRPFB_OK) return 1;
    if (crpfb_set_threshold(&det, 100.0) != CRPFB_OK) return 1;
    if (crpfb_process(&det, window, crpfb_window_length(&cfg), &res) != CRPFB_OK) return 1;
    return res.detected;
}
