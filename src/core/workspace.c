/*
 * workspace.c - the one table of the workspace's layout: the segments in
 * address order and the core segments' sizes. The detector asks each
 * descriptor for its own segments' bytes, places them all by this table
 * once (crpfb_init), and reports them (crpfb_workspace_layout); the test of
 * CRPFB_WORKSPACE_BYTES compares the macro with it.
 */
#include "core/internal.h"

/* In address order: the order of crpfb_segment_id and of the macro's terms. */
static const char *const names[CRPFB_SEG_COUNT] = {
    "cost",  "energy",  "freq",     "chirp",     "local", "dcost",      "winner",
    "scratch", "followup", "front_end", "grid", "node_score", "node_back",
    "whiten",
};

static uint64_t rup64(uint64_t x)
{
    return (x + (CRPFB_SEGMENT_ALIGN - 1)) & ~(uint64_t)(CRPFB_SEGMENT_ALIGN - 1);
}

const char *crpfb__segment_name(int id)
{
    return id >= 0 && id < CRPFB_SEG_COUNT ? names[id] : "?";
}

/* 64-bit sizes: no overflow for any configuration the index limits of
 * crpfb_config_check admit. */
void crpfb__core_segments(const crpfb_config *cfg, uint64_t M, uint64_t lanes,
                          uint64_t bytes[CRPFB_SEG_COUNT])
{
    const uint64_t P = cfg->blocks, PK = P * cfg->subs_per_block, r = sizeof(crpfb_real);
    int i;
    for (i = 0; i < CRPFB_SEG_COUNT; i++)
        bytes[i] = 0;
    bytes[CRPFB_SEG_COST] = M * P * r;
    bytes[CRPFB_SEG_ENERGY] = PK * r;
    bytes[CRPFB_SEG_FREQ] = PK * r;
    bytes[CRPFB_SEG_CHIRP] = PK * r;
    bytes[CRPFB_SEG_LOCAL] = PK * r;
    bytes[CRPFB_SEG_DCOST] = PK * r;
    bytes[CRPFB_SEG_WINNER] = P * sizeof(uint32_t);
    bytes[CRPFB_SEG_SCRATCH] = (uint64_t)CRPFB_MAX_THREADS * lanes * CRPFB__SCRATCH_ARRAYS * r;
}

uint64_t crpfb__workspace_place(const uint64_t bytes[CRPFB_SEG_COUNT],
                                uint64_t off[CRPFB_SEG_COUNT])
{
    uint64_t at = 0;
    int i;
    for (i = 0; i < CRPFB_SEG_COUNT; i++) {
        if (off != NULL)
            off[i] = at;
        at += rup64(bytes[i]);
    }
    return at;
}
