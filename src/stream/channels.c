/*
 * channels.c - one window of every channel of a stream: the channels share
 * the configuration (so the bank), each has its own detector workspace, and
 * threads take whole channels. Each channel's result is what crpfb_process
 * gives on its window: it does not depend on the thread count.
 */
#include <math.h>

#include "stream/stream_internal.h"
#include "math/mathx.h"
#include "core/internal.h"

#ifdef CRPFB_OPENMP
#include <omp.h>
#endif

/* The whitening stage learns the windows without a detection, so a signal
 * does not teach the background its own spectrum, and, once STARTUP windows
 * are learned, only those more than GUARD window lengths after the last
 * detection: a long signal (calls that fill 40 window lengths, of which the
 * bank misses some) is detected in some of its windows, and the windows it
 * is missed in, between them, would teach the background the signal (a fair
 * sample of the noise still: in noise alone a false alarm only skips the
 * next GUARD window lengths). Detections at most GUARD window lengths
 * apart are one run; once a run has lasted whiten.memory window lengths, its
 * windows without a detection are learned too, and, after whiten.memory
 * window lengths of detections only, those with one: a line present that
 * long is background (docs/whiten.md), even one too weak to be detected in
 * every window, and dense signals (one window in four) neither starve the
 * background nor enter it. Memory is counted in window
 * lengths of data, whatever the hop: a window is learned only when it does
 * not overlap the last one learned. A refused window is not learned
 * (crpfb_background_learn refuses it too). */
#define GUARD 4u
#define STARTUP 16u

static void learn(const crpfb_stream *s, crpfb_stream_channel *c, const crpfb_real *z,
                  uint64_t start, int detected)
{
    const uint64_t W = s->window;
    const uint32_t memory = c->det.cfg.whiten.memory != 0 ? c->det.cfg.whiten.memory
                                                          : CRPFB_WHITEN_MEMORY_DEFAULT;
    const uint64_t hold = (uint64_t)memory * W; /* (memory / 2 let 40-window calls in) */
    int quiet, lasting;
    if (c->active && start > c->last_detection + GUARD * W)
        c->active = 0; /* the run ended GUARD window lengths after its last detection */
    if (detected) {
        if (!c->active)
            c->busy = start;
        c->active = 1;
        c->last_detection = start;
    }
    if (!detected)
        c->last_miss = start;
    quiet = !detected && (!c->active || c->det.background < STARTUP);
    /* a run that has lasted: its windows without a detection, and those with
     * one after `memory` window lengths of nothing else (a line) */
    lasting = c->active && start >= c->busy + hold && (!detected || start >= c->last_miss + hold);
    if ((quiet || lasting) && (!c->learned || start >= c->learned_at + W) &&
        crpfb_background_learn(&c->det, z, (size_t)W) == CRPFB_OK) {
        c->learned = 1;
        c->learned_at = start;
    }
}

/* Energy per sample of the window the bank saw (its subintervals' energies) */
static double seen_energy(const crpfb_detector *det, size_t W)
{
    const size_t PK = (size_t)det->cfg.blocks * det->cfg.subs_per_block;
    double e = 0.0;
    size_t i;
    for (i = 0; i < PK; i++)
        e += (double)det->energy[i];
    return e / (double)W;
}

/* The noise power the stream tells a front end that takes one
 * (front_end.known_power): the running floor, once a window has set it;
 * 0, not known, before that and with CRPFB_NORM_ENERGY (the window's own
 * power is what the ranks take anyway); 1, the samples' own scale, with
 * CRPFB_NORM_NONE. */
static double known_power(const crpfb_stream_config *sc, const crpfb__floor *fl)
{
    if (sc->normalise == CRPFB_NORM_NONE)
        return 1.0;
    if (sc->normalise != CRPFB_NORM_FLOOR || !fl->set)
        return 0.0;
    return ldexp(fl->power, fl->exp2);
}

static void run_channel(crpfb_stream *s, crpfb_stream_channel *c, uint32_t index, uint64_t start)
{
    const size_t W = s->window;
    crpfb_real *z = c->ring + 2 * (size_t)(start % W);
    /* a front end scales every window to unit power itself: Psi needs no normaliser */
    const int fe = c->det.front_end != NULL;
    /* with a normaliser, tiny samples run at 2^shift times their value (in
     * place in the ring, undone exactly below), so Psi and np are formed at a
     * normal scale; without one, Psi is the window's own and is not rescaled */
    const int shift = (fe || s->sc.normalise == CRPFB_NORM_NONE) ? 0 : crpfb__window_shift(z, W);
    /* with whitening the normaliser measures the whitened window: the noise
     * the bank sees (a background whose power wanders, pink noise's below
     * 1 Hz, would otherwise scale the metric by the wandering) */
    const int wh = c->det.whiten != NULL && !fe;
    /* a front end told the noise power (front_end.known_power) */
    const int kp = fe && c->det.cfg.front_end.known_power;
    double e, np;
    crpfb_window_result *w = &c->out;
    crpfb_status st;

    if (shift != 0)
        crpfb__scale_window(z, W, shift);
    e = crpfb__energy_per_sample(z, W);
    np = fe ? 1.0 : crpfb__noise_power(&s->sc, &c->floor, e, shift);
    w->start = start;
    w->channel = index;
    w->noise_power = ldexp(np, -2 * shift);
    if (kp) { /* the floor of what the front end sees (after whitening) */
        w->noise_power = known_power(&s->sc, &c->floor);
        (void)crpfb_set_noise_power(&c->det, w->noise_power);
    }
    w->threshold = s->sc.threshold;
    /* Psi / np > V_T as the detector's own decision: Psi > V_T np */
    (void)crpfb_set_threshold(&c->det, wh ? HUGE_VAL : s->sc.threshold * np);
    st = crpfb_process(&c->det, z, W, &c->res);
    if (wh && st == CRPFB_OK) { /* the decision, once the whitened window's energy is known */
        e = seen_energy(&c->det, W);
        np = crpfb__noise_power(&s->sc, &c->floor, e, shift);
        w->noise_power = ldexp(np, -2 * shift);
        c->res.threshold = s->sc.threshold * np;
        c->res.detected = c->res.metric > c->res.threshold;
    }
    if (shift != 0)
        crpfb__scale_window(z, W, -shift);
    if (c->det.whiten != NULL)
        learn(s, c, z, start, st == CRPFB_OK && c->res.detected);
    w->status = st;
    if (st != CRPFB_OK) {
        w->metric = 0;
        w->psi = 0;
        w->detected = 0;
        w->res = NULL;
        return;
    }
    w->psi = ldexp(c->res.metric, -2 * shift);
    w->metric = c->res.metric / np;
    w->detected = c->res.detected;
    w->res = &c->res;
    if (s->sc.normalise == CRPFB_NORM_FLOOR)
        crpfb__floor_update(&s->sc, &c->floor, kp ? c->det.front_end_power : e, shift,
                            w->detected);
}

void crpfb__stream_run_window(crpfb_stream *s, uint64_t start)
{
    const long n = (long)s->sc.channels;
    long i;
    if (n == 1) {
        run_channel(s, &s->ch[0], 0, start);
        return;
    }
#ifdef CRPFB_OPENMP
#pragma omp parallel for num_threads(s->sc.threads) schedule(dynamic, 1)
#endif
    for (i = 0; i < n; i++)
        run_channel(s, &s->ch[i], (uint32_t)i, start);
}
