/* fields.c - the field table of the public structs (crpfb_fields.h). */
#include <string.h>

#include "crpfb/crpfb.h"
#include "crpfb/crpfb_events.h"
#include "crpfb/crpfb_fields.h"

/* one field: its struct, its name, where it is and how wide, its kind */
#define F(T, path, kind) {#T, #path, (uint32_t)offsetof(T, path), (uint32_t)sizeof(((T *)0)->path), kind}
/* a pointer field (its width is a pointer's, whatever it points to) */
#define P(T, path) {#T, #path, (uint32_t)offsetof(T, path), (uint32_t)sizeof(void *), CRPFB_FIELD_PTR}

static const crpfb_field table[] = {
    F(crpfb_config, sample_rate, CRPFB_FIELD_F64),
    F(crpfb_config, samples_per_sub, CRPFB_FIELD_U32),
    F(crpfb_config, subs_per_block, CRPFB_FIELD_U32),
    F(crpfb_config, blocks, CRPFB_FIELD_U32),
    F(crpfb_config, filters, CRPFB_FIELD_U32),
    F(crpfb_config, particles, CRPFB_FIELD_U32),
    F(crpfb_config, f_min, CRPFB_FIELD_F64),
    F(crpfb_config, f_max, CRPFB_FIELD_F64),
    F(crpfb_config, c_min, CRPFB_FIELD_F64),
    F(crpfb_config, c_max, CRPFB_FIELD_F64),
    F(crpfb_config, prior, CRPFB_FIELD_I32),
    F(crpfb_config, sigma_v, CRPFB_FIELD_F64),
    F(crpfb_config, q, CRPFB_FIELD_U32),
    F(crpfb_config, seed, CRPFB_FIELD_U64),
    F(crpfb_config, algorithm, CRPFB_FIELD_I32),
    F(crpfb_config, evaluation, CRPFB_FIELD_I32),
    F(crpfb_config, front_end.shape, CRPFB_FIELD_F64),
    F(crpfb_config, front_end.adaptive, CRPFB_FIELD_U32),
    F(crpfb_config, front_end.real_input, CRPFB_FIELD_U32),
    F(crpfb_config, front_end.known_power, CRPFB_FIELD_U32),
    F(crpfb_config, front_end.h0_mean, CRPFB_FIELD_F64),
    F(crpfb_config, front_end.h0_sd, CRPFB_FIELD_F64),
    F(crpfb_config, grid.df, CRPFB_FIELD_F64),
    F(crpfb_config, grid.dc, CRPFB_FIELD_F64),
    F(crpfb_config, followup.candidates, CRPFB_FIELD_U32),
    F(crpfb_config, followup.spans, CRPFB_FIELD_U32),
    F(crpfb_config, followup.freq_cells, CRPFB_FIELD_U32),
    F(crpfb_config, followup.chirp_cells, CRPFB_FIELD_U32),
    F(crpfb_config, followup.levels, CRPFB_FIELD_U32),
    F(crpfb_config, followup.whole, CRPFB_FIELD_U32),
    F(crpfb_config, followup.bank_weight, CRPFB_FIELD_F64),
    F(crpfb_config, followup.keep, CRPFB_FIELD_U32),
    F(crpfb_config, crpf.resampler, CRPFB_FIELD_I32),
    F(crpfb_config, crpf.groups, CRPFB_FIELD_U32),
    F(crpfb_config, crpf.imh_steps, CRPFB_FIELD_U32),
    F(crpfb_config, crpf.rna_exchange, CRPFB_FIELD_F64),
    F(crpfb_config, fb.backward, CRPFB_FIELD_I32),
    F(crpfb_config, fb.tv_kind, CRPFB_FIELD_I32),
    F(crpfb_config, chain.df, CRPFB_FIELD_F64),
    F(crpfb_config, chain.dc, CRPFB_FIELD_F64),
    F(crpfb_config, chain.jump_f, CRPFB_FIELD_U32),
    F(crpfb_config, chain.jump_c, CRPFB_FIELD_U32),
    F(crpfb_config, whiten.order, CRPFB_FIELD_U32),
    F(crpfb_config, whiten.memory, CRPFB_FIELD_U32),

    F(crpfb_result, metric, CRPFB_FIELD_F64),
    F(crpfb_result, threshold, CRPFB_FIELD_F64),
    F(crpfb_result, detected, CRPFB_FIELD_INT),
    F(crpfb_result, blocks, CRPFB_FIELD_U32),
    F(crpfb_result, subs_per_block, CRPFB_FIELD_U32),
    P(crpfb_result, winner),
    P(crpfb_result, freq),
    P(crpfb_result, chirp),
    P(crpfb_result, local),
    P(crpfb_result, dcost),
    F(crpfb_result, tv, CRPFB_FIELD_F64),
    F(crpfb_result, front_end_shape, CRPFB_FIELD_F64),
    F(crpfb_result, front_end_linear, CRPFB_FIELD_INT),

    F(crpfb_stream_config, hop, CRPFB_FIELD_SIZE),
    F(crpfb_stream_config, channels, CRPFB_FIELD_U32),
    F(crpfb_stream_config, normalise, CRPFB_FIELD_I32),
    F(crpfb_stream_config, threshold, CRPFB_FIELD_F64),
    F(crpfb_stream_config, floor_alpha, CRPFB_FIELD_F64),
    F(crpfb_stream_config, floor_clip, CRPFB_FIELD_F64),
    F(crpfb_stream_config, floor_hold, CRPFB_FIELD_U32),
    F(crpfb_stream_config, threads, CRPFB_FIELD_UINT),

    F(crpfb_window_result, start, CRPFB_FIELD_U64),
    F(crpfb_window_result, channel, CRPFB_FIELD_U32),
    F(crpfb_window_result, status, CRPFB_FIELD_I32),
    F(crpfb_window_result, metric, CRPFB_FIELD_F64),
    F(crpfb_window_result, psi, CRPFB_FIELD_F64),
    F(crpfb_window_result, noise_power, CRPFB_FIELD_F64),
    F(crpfb_window_result, threshold, CRPFB_FIELD_F64),
    F(crpfb_window_result, detected, CRPFB_FIELD_INT),
    P(crpfb_window_result, res),

    P(crpfb_calibration, noise),
    P(crpfb_calibration, noise_ctx),
    F(crpfb_calibration, first_window, CRPFB_FIELD_U64),
    F(crpfb_calibration, windows, CRPFB_FIELD_SIZE),
    F(crpfb_calibration, gev_windows, CRPFB_FIELD_SIZE),
    P(crpfb_calibration, pfa),
    F(crpfb_calibration, n_pfa, CRPFB_FIELD_SIZE),
    P(crpfb_calibration, progress),
    P(crpfb_calibration, progress_ctx),
    F(crpfb_calibration, progress_every, CRPFB_FIELD_SIZE),
    P(crpfb_calibration, tail_thr),
    F(crpfb_calibration, tail_fraction, CRPFB_FIELD_F64),

    F(crpfb_event, channel, CRPFB_FIELD_U32),
    F(crpfb_event, start, CRPFB_FIELD_U64),
    F(crpfb_event, end, CRPFB_FIELD_U64),
    F(crpfb_event, windows, CRPFB_FIELD_U64),
    F(crpfb_event, freq_low, CRPFB_FIELD_F64),
    F(crpfb_event, freq_high, CRPFB_FIELD_F64),
    F(crpfb_event, peak_metric, CRPFB_FIELD_F64),
    F(crpfb_event, peak_start, CRPFB_FIELD_U64),
    F(crpfb_event, track_len, CRPFB_FIELD_SIZE),
    P(crpfb_event, track),
};

const crpfb_field *crpfb_fields(size_t *count)
{
    if (count != NULL)
        *count = sizeof table / sizeof table[0];
    return table;
}

size_t crpfb_struct_size(const char *type)
{
    static const struct {
        const char *type;
        size_t size;
    } sizes[] = {{"crpfb_config", sizeof(crpfb_config)},
                 {"crpfb_result", sizeof(crpfb_result)},
                 {"crpfb_stream_config", sizeof(crpfb_stream_config)},
                 {"crpfb_window_result", sizeof(crpfb_window_result)},
                 {"crpfb_calibration", sizeof(crpfb_calibration)},
                 {"crpfb_event", sizeof(crpfb_event)}};
    size_t i;
    if (type == NULL)
        return 0;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        if (strcmp(type, sizes[i].type) == 0)
            return sizes[i].size;
    return 0;
}
