/*
 * background.c - the whitening stage's background (crpfb_background_learn,
 * crpfb_detector.h): a caller's noise-only windows, or a stream's own
 * (stream/channels.c), accumulated in the stage's segment (model/whiten.c).
 */
#include "detector/detector.h"
#include "model/model.h"

static crpfb_status whitening(const crpfb_detector *det)
{
    if (det == NULL)
        return CRPFB_E_NULL;
    if (det->magic != CRPFB__MAGIC)
        return CRPFB_E_NOT_INIT;
    return det->whiten != NULL ? CRPFB_OK : CRPFB_E_WHITEN;
}

crpfb_status crpfb_background_learn(crpfb_detector *det, const crpfb_real *z, size_t n)
{
    crpfb_status st = whitening(det);
    if (st != CRPFB_OK)
        return st;
    if (z == NULL)
        return CRPFB_E_NULL;
    st = crpfb__window_refusal(det, z, n);
    if (st != CRPFB_OK)
        return st;
#if CRPFB_WITH_WHITEN
    crpfb__whiten_learn(det, z, n);
#endif
    return CRPFB_OK;
}

crpfb_status crpfb_background_reset(crpfb_detector *det)
{
    const crpfb_status st = whitening(det);
    if (st != CRPFB_OK)
        return st;
    det->background = 0;
    return CRPFB_OK;
}

crpfb_status crpfb_background_lines(const crpfb_detector *det, double *freq, size_t n_freq,
                                    uint32_t *count)
{
    crpfb_status st = whitening(det);
    double w[CRPFB_WHITEN_MAX / 2 + 1];
    uint32_t i, c = 0;
    if (st != CRPFB_OK)
        return st;
    if (freq == NULL || count == NULL)
        return CRPFB_E_NULL;
    if (n_freq < (size_t)det->cfg.whiten.order / 2u)
        return CRPFB_E_ARGUMENT;
    if (det->background == 0)
        return CRPFB_E_NO_RESULT;
#if CRPFB_WITH_WHITEN
    crpfb__whiten_lines_of(det, w, &c);
#endif
    for (i = 0; i < c; i++) /* rad/sample in [-pi, pi) to Hz */
        freq[i] = w[i] * det->cfg.sample_rate / 6.283185307179586;
    *count = c;
    return CRPFB_OK;
}

crpfb_status crpfb_background_filter(const crpfb_detector *det, double *a, size_t n_a,
                                     uint32_t *order, double *gain, uint32_t *windows)
{
    crpfb_status st = whitening(det);
    if (st != CRPFB_OK)
        return st;
    if (a == NULL || order == NULL || gain == NULL || windows == NULL)
        return CRPFB_E_NULL;
    if (n_a < 2u * ((size_t)det->cfg.whiten.order + 1u))
        return CRPFB_E_ARGUMENT;
    if (det->background == 0)
        return CRPFB_E_NO_RESULT;
#if CRPFB_WITH_WHITEN
    crpfb__whiten_filter_of(det, a, order, gain);
#endif
    *windows = det->background;
    return CRPFB_OK;
}
