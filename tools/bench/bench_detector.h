/* bench_detector.h - how the bench programs set up a detector and stop on a
 * refusal. Define BENCH_PROGRAM (the name in the messages) and MAX_LEN (the
 * longest window the program's buffers hold) before including it. */
#ifndef CRPFB_BENCH_DETECTOR_H
#define CRPFB_BENCH_DETECTOR_H

#include <stdio.h>
#include <stdlib.h>

#include "crpfb/crpfb.h"

static void check(crpfb_status st, const char *what)
{
    if (st != CRPFB_OK) {
        fprintf(stderr, BENCH_PROGRAM ": %s: %s\n", what, crpfb_status_str(st));
        exit(1);
    }
}

/* one thread: the benches time a core */
static void setup(crpfb_detector *det, const crpfb_config *cfg, double *ws, size_t bytes)
{
    if (crpfb_workspace_size(cfg) > bytes || crpfb_window_length(cfg) > MAX_LEN)
        check(CRPFB_E_WORKSPACE_SMALL, "bench buffers");
    check(crpfb_init(det, cfg, ws, bytes, NULL), "init");
    check(crpfb_set_threads(det, 1), "threads");
}

#endif /* CRPFB_BENCH_DETECTOR_H */
