/*
 * detector_main.c - the smallest use of the detector (configure, initialise,
 * process one window, read the decision), linked with --gc-sections: its
 * size minus that of symcheck_main's empty image is the code a firmware pays
 * for the detector path alone (no GEV, thresholds or noise generator),
 * libgcc and libm helpers included. Reported by make footprint.
 */
#include "crpfb/crpfb.h"

static unsigned char ws[CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1)] __attribute__((aligned(CRPFB_SEGMENT_ALIGN)));
static crpfb_real window[2 * 512];
static crpfb_detector det;

int main(void);
int main(void)
{
    crpfb_config cfg;
    crpfb_result res;
    crpfb_config_sim2(&cfg);
    if (crpfb_init(&det, &cfg, ws, sizeof ws, NULL) != CRPFB_OK) return 1;
    if (crpfb_set_threshold(&det, 100.0) != CRPFB_OK) return 1;
    if (crpfb_process(&det, window, crpfb_window_length(&cfg), &res) != CRPFB_OK) return 1;
    return res.detected;
}
