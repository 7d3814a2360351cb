/*
 * crpfb.h - umbrella header of crpfb, a fixed-memory track-before-detect
 * library built on a cost-reference particle filter bank.
 */
#ifndef CRPFB_H
#define CRPFB_H

#include "crpfb_types.h"
#include "crpfb_rng.h"
#include "crpfb_detector.h"
#include "crpfb_kernels.h"
#include "crpfb_noise.h"
#include "crpfb_gev.h"
#include "crpfb_threshold.h"
#include "crpfb_calibrate.h"
#include "crpfb_hull.h"
#include "crpfb_stream.h"
#include "crpfb_fields.h"

#endif /* CRPFB_H */
