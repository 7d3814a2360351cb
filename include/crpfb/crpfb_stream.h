/*
 * crpfb_stream.h - continuous streams of one or more channels.
 *
 * A stream cuts each channel's samples into windows of crpfb_window_length
 * samples that start every `hop` samples, runs the detector on every window
 * and reports each window's result with the sample index of its first
 * sample. Samples arrive in chunks of any length (1 sample, 4096 samples,
 * ...): the results do not depend on how the stream was cut into chunks.
 *
 * Channels (range cells, antennas, files of one recording) share one
 * configuration, hence one bank: with the same seed every channel runs the
 * same data-independent trajectories. They advance together, one sample of
 * every channel per step; when a window is complete it is processed for
 * every channel in one call, the channels spread over the stream's threads,
 * and each channel's result equals what crpfb_process gives on that window.
 *
 * Noise normalisation (on by default): the decision compares
 * metric = Psi / noise_power with the threshold, so a threshold made for
 * unit-power noise (crpfb_threshold_lookup, crpfb_calibrate) holds at an
 * unknown, slowly varying noise power. Psi is quadratic in the samples and
 * the winner does not depend on their scale, so this equals running the
 * detector on the window divided by sqrt(noise_power).
 *   CRPFB_NORM_FLOOR   noise_power is a per-channel running noise floor: an
 *                      exponential average of the energy per sample of the
 *                      windows without detection (each clipped at
 *                      floor_clip times the floor); the first window sets
 *                      it. After floor_hold detections in a row the floor
 *                      follows the data anyway (a level step, not a target).
 *   CRPFB_NORM_ENERGY  noise_power is the window's own energy per sample
 *                      (a scale-invariant statistic, no state).
 *   CRPFB_NORM_NONE    noise_power = 1.
 * A front end scales each window itself, so Psi is not divided. With
 * front_end.known_power the stream tells the front end the noise power
 * instead (crpfb_set_noise_power): the floor of the windows the front end
 * saw (after whitening) with CRPFB_NORM_FLOOR, 0 (not known) before the
 * first window and with CRPFB_NORM_ENERGY, 1 with CRPFB_NORM_NONE.
 * Scale invariance holds down to the smallest normal sample of crpfb_real
 * (float: ~1.2e-38, double: ~2.2e-308): a window whose largest component is
 * below 2^-32 runs rescaled by an exact power of two 2^s (largest component
 * in [0.5, 1)), so the detector's sums of squares never reach subnormals;
 * metric is that of the rescaled window, psi and noise_power are given in
 * the samples' own units (they may underflow to 0 in double below ~1e-154;
 * metric does not), and res (metric, threshold, local, dcost) is the
 * rescaled window's, 2^2s times the samples' own. Subnormal samples keep
 * only the bits they have.
 *
 * A window the detector refuses (a NaN or Inf, a sample beyond
 * CRPFB_SAMPLE_MAX) is reported with its status and the stream goes on.
 *
 * Memory: one caller-owned workspace of crpfb_stream_workspace_size bytes
 * (aligned to CRPFB_ALIGN) holds the detector of every channel and its
 * window buffer. Nothing is allocated.
 */
#ifndef CRPFB_STREAM_H
#define CRPFB_STREAM_H

#include "crpfb_types.h"
#include "crpfb_detector.h"
#include "crpfb_kernels.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum crpfb_normalise {
    CRPFB_NORM_NONE = 0,
    CRPFB_NORM_ENERGY = 1,
    CRPFB_NORM_FLOOR = 2
} crpfb_normalise;

#define CRPFB_STREAM_MAX_CHANNELS 65536u

typedef struct crpfb_stream_config {
    size_t hop;          /* samples from one window's start to the next, 1..window length */
    uint32_t channels;   /* 1..CRPFB_STREAM_MAX_CHANNELS */
    int32_t normalise;   /* a crpfb_normalise */
    double threshold;    /* V_T for the normalised metric (not NaN; +inf: never detect) */
    double floor_alpha;  /* FLOOR: weight of a new window, (0, 1] */
    double floor_clip;   /* FLOOR: a window enters at most floor_clip x floor, >= 1 */
    uint32_t floor_hold; /* FLOOR: detections in a row after which the floor follows anyway, >= 1 */
    unsigned threads;    /* threads across channels, 1..CRPFB_MAX_THREADS (1 without OpenMP) */
} crpfb_stream_config;

/* Defaults for cfg: hop a quarter window, one channel, CRPFB_NORM_FLOOR,
 * threshold +inf, floor_alpha 1/16, floor_clip 2, floor_hold 16 windows,
 * one thread. */
void crpfb_stream_config_default(crpfb_stream_config *sc, const crpfb_config *cfg);

/* One window of one channel. */
typedef struct crpfb_window_result {
    uint64_t start;            /* index of the window's first sample in the stream */
    uint32_t channel;
    crpfb_status status;       /* CRPFB_OK, or why the detector refused the window */
    double metric;             /* Psi / noise_power (0 when refused), scale-invariant */
    double psi;                /* Psi of the samples as given (see the rescale above) */
    double noise_power;        /* the normaliser used (1 with CRPFB_NORM_NONE, and with a
                                  front end, which scales each window to unit power;
                                  with front_end.known_power, the power the front end
                                  was told: the floor, 0 before it is set or with
                                  CRPFB_NORM_ENERGY, 1 with CRPFB_NORM_NONE) */
    double threshold;
    int detected;              /* metric > threshold */
    const crpfb_result *res;   /* the track (freq, chirp, ...), NULL when refused; valid
                                  until the stream processes its next window */
} crpfb_window_result;

/* Called once per channel for every window, in channel order, from the
 * thread that pushes. A nonzero return stops the push with CRPFB_E_CALLBACK. */
typedef int (*crpfb_window_fn)(void *ctx, const crpfb_window_result *w);

typedef struct crpfb_stream_channel crpfb_stream_channel; /* private */

/* The fields are private (CRPFB_PRIVATE, crpfb_detector.h); the struct is
 * complete so that it can be static. */
typedef struct crpfb_stream {
    uint32_t CRPFB_PRIVATE(magic);
    crpfb_config CRPFB_PRIVATE(cfg);
    crpfb_stream_config CRPFB_PRIVATE(sc);
    size_t CRPFB_PRIVATE(window);         /* samples per window */
    uint64_t CRPFB_PRIVATE(total);        /* samples pushed */
    uint64_t CRPFB_PRIVATE(next_start);   /* start of the next window */
    uint64_t CRPFB_PRIVATE(covered);      /* end of the last window processed */
    int CRPFB_PRIVATE(ready);             /* a window waits to be polled */
    int CRPFB_PRIVATE(restart);           /* flushed: start again at the next push */
    crpfb_window_fn CRPFB_PRIVATE(fn);
    void *CRPFB_PRIVATE(ctx);
    crpfb_stream_channel *CRPFB_PRIVATE(ch); /* per-channel state, each with its detector */
} crpfb_stream;

/* Bytes of workspace for the stream (0 when cfg or sc is invalid). */
size_t crpfb_stream_workspace_size(const crpfb_config *cfg, const crpfb_stream_config *sc);

/* sizeof(crpfb_stream) of the library as built (for bindings). */
size_t crpfb_stream_sizeof(void);

/* CRPFB_OK or the status of the first bad field of sc for cfg
 * (CRPFB_E_ARGUMENT, CRPFB_E_THREADS). */
crpfb_status crpfb_stream_config_check(const crpfb_config *cfg, const crpfb_stream_config *sc);

/*
 * Set up a stream. fn == NULL: poll mode (crpfb_stream_push stops at every
 * complete window; read it with crpfb_stream_result). Errors: CRPFB_E_NULL,
 * any crpfb_config_check / crpfb_stream_config_check status,
 * CRPFB_E_WORKSPACE_SMALL, CRPFB_E_WORKSPACE_ALIGN. On error s is unchanged.
 */
crpfb_status crpfb_stream_init(crpfb_stream *s, const crpfb_config *cfg,
                               const crpfb_stream_config *sc, void *ws, size_t ws_bytes,
                               crpfb_window_fn fn, void *ctx);

/*
 * Push n samples of every channel: z[c] holds channel c's 2n interleaved
 * reals (c < channels). With a callback every sample is consumed and every
 * complete window reported; in poll mode the push stops after the first
 * complete window (*consumed < n then; crpfb_stream_ready says so).
 * consumed may be NULL with a callback. A push or flush releases the window
 * waiting in poll mode. Errors: CRPFB_E_NULL, CRPFB_E_NOT_INIT,
 * CRPFB_E_CALLBACK (the callback's window is consumed; the samples after it
 * are not).
 */
crpfb_status crpfb_stream_push(crpfb_stream *s, const crpfb_real *const *z, size_t n,
                               size_t *consumed);

/* Run every channel's detector with kernel k (crpfb_set_kernel; the
 * default is crpfb_init's choice). Errors: CRPFB_E_NULL, CRPFB_E_NOT_INIT,
 * CRPFB_E_KERNEL; on error nothing changes. */
crpfb_status crpfb_stream_set_kernel(crpfb_stream *s, crpfb_kernel k);

/* 1 when a window waits to be read in poll mode, else 0. */
int crpfb_stream_ready(const crpfb_stream *s);

/* The waiting window's result for a channel (poll mode); the window is
 * released by the next push or flush. Errors: CRPFB_E_NULL, CRPFB_E_NOT_INIT,
 * CRPFB_E_NO_RESULT, CRPFB_E_ARGUMENT (channel). */
crpfb_status crpfb_stream_result(const crpfb_stream *s, uint32_t channel,
                                 crpfb_window_result *out);

/*
 * End of the stream: when samples after the last window remain (and the
 * stream holds at least one window of samples), one last window ending at
 * the last sample is processed, so that every sample is covered. Then the
 * stream starts again at sample index 0 with fresh noise floors.
 * Returns CRPFB_OK; in poll mode crpfb_stream_ready tells whether a window
 * was produced (read it before the next push). Errors: CRPFB_E_NULL,
 * CRPFB_E_NOT_INIT, CRPFB_E_CALLBACK.
 */
crpfb_status crpfb_stream_flush(crpfb_stream *s);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_STREAM_H */
