/* registry.h - the algorithms and stages this build carries; not installed. */
#ifndef CRPFB_REGISTRY_H
#define CRPFB_REGISTRY_H

#include "core/descriptor.h"

/* The descriptor of cfg's algorithm (cfg's algorithm, evaluation and
 * particles; the geometry valid): CRPFB_OK, CRPFB_E_ALGORITHM,
 * CRPFB_E_EVALUATION (a combination no algorithm runs), or
 * CRPFB_E_NOT_BUILT (one this build left out). */
crpfb_status crpfb__algo_find(const crpfb_config *cfg, const crpfb__algo **algo);

/* Stages, in order: before the bank, then after it. */
typedef enum crpfb__stage_id { CRPFB__STAGE_WHITEN = 0, CRPFB__STAGE_FRONT_END, CRPFB__STAGE_FOLLOWUP, CRPFB__STAGE_COUNT } crpfb__stage_id;

/* The check of stage i for cfg and its algorithm; *stage is the descriptor
 * when cfg asks for the stage, else NULL. CRPFB_E_NOT_BUILT when cfg asks
 * for a stage this build left out. */
crpfb_status crpfb__stage_find(const crpfb_config *cfg, const crpfb__algo *algo, int i,
                               const crpfb__stage **stage);

#endif /* CRPFB_REGISTRY_H */
