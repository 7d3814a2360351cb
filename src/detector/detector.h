/* detector.h - the top of the detector: a configuration's plan; not installed. */
#ifndef CRPFB_DETECTOR_INTERNAL_H
#define CRPFB_DETECTOR_INTERNAL_H

#include "detector/registry.h"

/* What crpfb_config_check finds: the descriptors a configuration runs and
 * its workspace's layout. */
typedef struct crpfb__plan {
    const crpfb__algo *algo;
    const crpfb__stage *stage[CRPFB__STAGE_COUNT]; /* NULL: not asked for */
    uint32_t filters;                              /* costs kept per block */
    uint64_t lanes;                                /* scratch lanes per thread */
    uint64_t bytes[CRPFB_SEG_COUNT], total;           /* placed in order (core/workspace.c) */
} crpfb__plan;

/* Check cfg and fill plan: CRPFB_OK or the status of the first bad field. */
crpfb_status crpfb__config_plan(const crpfb_config *cfg, crpfb__plan *plan);

/* Why crpfb_process refuses window z of n samples on det (CRPFB_E_WINDOW_LENGTH,
 * CRPFB_E_WINDOW_OVERLAP, CRPFB_E_NONFINITE_INPUT, CRPFB_E_INPUT_RANGE), or CRPFB_OK. */
crpfb_status crpfb__window_refusal(const crpfb_detector *det, const crpfb_real *z, size_t n);

#endif /* CRPFB_DETECTOR_INTERNAL_H */
