/* algo.h - what the detectors of src/algo/ share beyond core/internal.h; not installed. */
#ifndef CRPFB_ALGO_INTERNAL_H
#define CRPFB_ALGO_INTERNAL_H

#include "core/descriptor.h"
#include "model/model.h"

/* N == 1: filters m0 .. m0+count-1, count <= det->lanes; their cumulated
 * costs go to cost[0 .. count-1] (bank.c). With recording, lane 0's
 * trajectory is recorded. */
void crpfb__run_chunk_n1(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost);
/* The exact bank's replay of filter m (bank.c; the grid bank's too). */
crpfb_real crpfb__replay_n1(const crpfb__run *r, uint32_t m);

/* N > 1: filter m with resampling; returns its cumulated cost (crpf.c). */
crpfb_real crpfb__run_crpf(const crpfb__run *r, uint32_t m);
/* The CRPF's own options: resampler, groups, IMH steps, RNA exchange (crpf.c). */
crpfb_status crpfb__crpf_check(const crpfb_config *cfg);

/* Groups of the resampler: cfg->crpf.groups or the scheme's default (resample.c). */
uint32_t crpfb__groups(const crpfb_config *cfg);

/* Resample the N particles of filter m before step k (resample.c); k is the
 * counter of the step (the backward pass of the FB-CRPF uses k >= K). */
void crpfb__resample(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                     const crpfb__scratch *s);

/* Nodes nf x nc of the chirplet chain's grid; 0 for bad steps (chirplet_chain.c). */
uint32_t crpfb__chain_nodes(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc);

/* Total variation of a track of S segments (f_s, c_s), L samples each (track_tv.c). */
double crpfb__track_tv(int kind, const crpfb_real *f, const crpfb_real *c, size_t S, uint32_t L,
                       double ts);

#endif /* CRPFB_ALGO_INTERNAL_H */
