/*
 * fuzz_config.c - libFuzzer target for crpfb_config_check, the size queries
 * and crpfb_init on arbitrary configuration bytes.
 *
 * Properties (a violation aborts):
 *   - every status is 0 or a named error; the size queries return 0 exactly
 *     when the configuration is refused, and crpfb_workspace_size agrees with
 *     CRPFB_WORKSPACE_BYTES and crpfb_window_length with P*K*L otherwise;
 *   - crpfb_init refuses a refused configuration with the same status, a NULL
 *     pointer with CRPFB_E_NULL, a workspace one byte short with
 *     CRPFB_E_WORKSPACE_SMALL, a misaligned one with CRPFB_E_WORKSPACE_ALIGN,
 *     and leaves the detector untouched every time;
 *   - for accepted, small configurations one window of noise is processed:
 *     CRPFB_OK, a finite metric and track, winners in range, the result
 *     inside the workspace, nothing written past the workspace.
 *
 * Input: byte 0 picks raw mode (every field from raw bytes) or mutation of a
 * paper configuration (fields replaced one by one under a bit mask).
 */
#include "fuzz_common.h"
#include "crpfb/crpfb_noise.h"

#define WS_CAP (1u << 20)
#define WORK_CAP 50000u /* M * N * P * K * L of a configuration that is also processed */
#define GUARD 64u

static unsigned char ws_buf[WS_CAP + GUARD + CRPFB_SEGMENT_ALIGN] __attribute__((aligned(64)));
static crpfb_real window[2 * 8192];

static uint32_t small_u32(fz_reader *r)
{
    uint8_t t = fz_u8(r);
    switch (t & 3u) {
    case 0: return fz_u32(r);            /* anything */
    case 1: return fz_u8(r) % 8u;        /* tiny, 0 included */
    case 2: return fz_u8(r);             /* byte */
    default: return fz_u32(r) & 0xfffu;  /* up to 4095 */
    }
}

static void make_config(fz_reader *r, crpfb_config *c)
{
    uint8_t mode = fz_u8(r);
    if ((mode & 1u) == 0) {
        c->sample_rate = fz_double(r);
        c->samples_per_sub = small_u32(r);
        c->subs_per_block = small_u32(r);
        c->blocks = small_u32(r);
        c->filters = small_u32(r);
        c->particles = small_u32(r);
        c->f_min = fz_double(r);
        c->f_max = fz_double(r);
        c->c_min = fz_double(r);
        c->c_max = fz_double(r);
        c->prior = (int32_t)fz_u32(r);
        if ((mode & 2u) != 0) c->prior &= 3;
        c->sigma_v = fz_double(r);
        c->q = small_u32(r);
        c->seed = fz_u64(r);
    } else {
        uint32_t mask;
        switch ((mode >> 1) % 3u) {
        case 0: crpfb_config_sim1(c); break;
        case 1: crpfb_config_sim2(c); break;
        default: crpfb_config_sim3(c); break;
        }
        /* keep runs fast: a small bank unless the fuzzer overrides it */
        c->filters = 1u + (mode >> 3);
        mask = fz_u32(r);
        if (mask & (1u << 0)) c->sample_rate = fz_double(r);
        if (mask & (1u << 1)) c->samples_per_sub = small_u32(r);
        if (mask & (1u << 2)) c->subs_per_block = small_u32(r);
        if (mask & (1u << 3)) c->blocks = small_u32(r);
        if (mask & (1u << 4)) c->filters = small_u32(r);
        if (mask & (1u << 5)) c->particles = small_u32(r);
        if (mask & (1u << 6)) c->f_min = fz_double(r);
        if (mask & (1u << 7)) c->f_max = fz_double(r);
        if (mask & (1u << 8)) c->c_min = fz_double(r);
        if (mask & (1u << 9)) c->c_max = fz_double(r);
        if (mask & (1u << 10)) c->prior = (int32_t)(fz_u8(r) % 6u) - 1;
        if (mask & (1u << 11)) c->sigma_v = fz_double(r);
        if (mask & (1u << 12)) c->q = small_u32(r);
        if (mask & (1u << 13)) c->seed = fz_u64(r);
        if (mask & (1u << 14)) c->evaluation = (int32_t)(fz_u8(r) % 4u) - 1; /* -1 .. 2 */
        if (mask & (1u << 15)) c->grid.df = fz_double(r);
        if (mask & (1u << 16)) c->grid.dc = fz_double(r);
        if (mask & (1u << 17)) /* half the time a valid shape, else any double */
            c->front_end.shape = (fz_u8(r) & 1u) ? 0.5 + fz_u8(r) / 510.0 : fz_double(r);
        if (mask & (1u << 18)) { /* the follow-up, mostly small valid settings */
            const uint8_t k = fz_u8(r);
            c->followup.candidates = 1u + (k & 7u);
            c->followup.spans = 1u + ((k >> 3) & 3u);
            c->followup.levels = (k >> 5) & 3u;
            c->followup.whole = (k >> 7) & 1u;
            c->followup.freq_cells = fz_u8(r) & 7u;
            c->followup.chirp_cells = fz_u8(r) & 7u;
            if (mask & (1u << 19)) c->followup.bank_weight = fz_double(r);
            if (mask & (1u << 20)) c->followup.whole = fz_u32(r);
        }
        if (mask & (1u << 22)) { /* the adaptive front end's flags and the follow-up's pruning, 0..2 */
            const uint8_t k = fz_u8(r);
            c->front_end.adaptive = k % 3u;
            c->front_end.real_input = (k / 3u) % 3u;
            c->followup.keep = (uint32_t)(k / 9u) % 10u;
            c->front_end.known_power = (uint32_t)(k / 90u) % 3u;
        }
        if (mask & (1u << 23)) { /* the linear path's moments: any doubles (both or neither) */
            c->front_end.h0_mean = fz_double(r);
            c->front_end.h0_sd = (fz_u8(r) & 1u) ? c->front_end.h0_mean : fz_double(r);
        }
        if (mask & (1u << 21)) { /* the whitening stage: orders around the limits, any memory */
            c->whiten.order = fz_u8(r) % 40u;
            c->whiten.memory = fz_u32(r);
        }
    }
}

static void check_init_refusal(const crpfb_config *cfg, void *ws, size_t bytes, crpfb_status want,
                               const char *what)
{
    crpfb_detector det, before;
    crpfb_status st;
    memset(&det, 0x5A, sizeof det);
    memcpy(&before, &det, sizeof det);
    st = crpfb_init(&det, cfg, ws, bytes, NULL);
    FZ_CHECK(st == want, "%s: crpfb_init returned %s, expected %s", what, crpfb_status_str(st),
             crpfb_status_str(want));
    FZ_CHECK(memcmp(&det, &before, sizeof det) == 0, "%s: refused init changed the detector", what);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r;
    crpfb_config cfg;
    crpfb_status st;
    size_t ws_bytes, wl;

    r.p = data;
    r.n = size;
    memset(&cfg, 0, sizeof cfg);
    make_config(&r, &cfg);

    if (getenv("FUZZ_VERBOSE") != NULL) fz_print_config(&cfg);
    st = crpfb_config_check(&cfg);
    FZ_CHECK(fz_status_defined(st), "status %d", (int)st);
    ws_bytes = crpfb_workspace_size(&cfg);
    wl = crpfb_window_length(&cfg);
    FZ_CHECK(crpfb_config_check(&cfg) == st, "config_check is not repeatable");

    if (st != CRPFB_OK) {
        FZ_CHECK(ws_bytes == 0 && wl == 0, "refused (%s) but workspace %zu window %zu",
                 crpfb_status_str(st), ws_bytes, wl);
        check_init_refusal(&cfg, ws_buf, sizeof ws_buf, st, "bad config");
        return 0;
    }

    FZ_CHECK(ws_bytes > 0, "accepted config with workspace 0");
    FZ_CHECK(wl == (size_t)cfg.samples_per_sub * cfg.subs_per_block * cfg.blocks, "window length %zu", wl);
    /* the macros count the exact evaluation, the front end, the follow-up and the whitening;
     * the grid adds its segment */
    if (cfg.evaluation == CRPFB_EVAL_EXACT)
        FZ_CHECK(ws_bytes == CRPFB_WORKSPACE_BYTES(cfg.filters, cfg.particles, cfg.subs_per_block, cfg.blocks) +
                                 (cfg.front_end.adaptive
                                      ? CRPFB_FRONT_END_ADAPTIVE_BYTES(cfg.subs_per_block, cfg.samples_per_sub,
                                                                       cfg.blocks)
                                  : cfg.front_end.shape > 0 && cfg.front_end.shape < 1
                                      ? CRPFB_FRONT_END_BYTES(cfg.subs_per_block, cfg.samples_per_sub, cfg.blocks)
                                      : 0) +
                                 CRPFB_FOLLOWUP_BYTES(cfg.followup.candidates, cfg.subs_per_block,
                                                      cfg.samples_per_sub,
                                                      cfg.followup.whole ? 1u : cfg.followup.spans) +
                                 CRPFB_FOLLOWUP_SEARCH_BYTES(cfg.followup.candidates, cfg.subs_per_block,
                                                             cfg.samples_per_sub, cfg.followup.levels,
                                                             cfg.followup.whole, cfg.followup.freq_cells,
                                                             cfg.followup.chirp_cells) +
                                 CRPFB_WHITEN_BYTES(cfg.whiten.order, cfg.subs_per_block,
                                                    cfg.samples_per_sub, cfg.blocks),
                 "crpfb_workspace_size %zu != the macros' sum", ws_bytes);
    else
        FZ_CHECK(ws_bytes > CRPFB_WORKSPACE_BYTES(cfg.filters, cfg.particles, cfg.subs_per_block, cfg.blocks),
                 "grid workspace %zu not above CRPFB_WORKSPACE_BYTES", ws_bytes);

    check_init_refusal(NULL, ws_buf, sizeof ws_buf, CRPFB_E_NULL, "NULL config");
    check_init_refusal(&cfg, NULL, ws_bytes, CRPFB_E_NULL, "NULL workspace");
    {
        crpfb_status s2 = crpfb_init(NULL, &cfg, ws_buf, sizeof ws_buf, NULL);
        FZ_CHECK(s2 == CRPFB_E_NULL, "NULL detector: %s", crpfb_status_str(s2));
    }

    if (ws_bytes <= WS_CAP) {
        crpfb_detector det;
        crpfb_result res;
        unsigned char *ws = ws_buf;
        size_t i;
        uint64_t work = (uint64_t)cfg.filters * cfg.particles * wl;

        check_init_refusal(&cfg, ws, ws_bytes - 1, CRPFB_E_WORKSPACE_SMALL, "short workspace");
        if (CRPFB_ALIGN > 1)
            check_init_refusal(&cfg, ws + 1, ws_bytes, CRPFB_E_WORKSPACE_ALIGN, "misaligned workspace");

        memset(ws + ws_bytes, 0xC3, GUARD);
        st = crpfb_init(&det, &cfg, ws, ws_bytes, NULL);
        FZ_CHECK(st == CRPFB_OK, "init: %s", crpfb_status_str(st));
        if (work <= WORK_CAP && wl <= sizeof window / sizeof window[0] / 2 && !fz_known_issue_config(&cfg)) {
            double scale = fz_interesting_double(fz_u8(&r));
            const unsigned char *lo = ws, *hi = ws + ws_bytes;
            st = crpfb_noise_gaussian(fz_u8(&r), 0, window, wl);
            FZ_CHECK(st == CRPFB_OK, "noise: %s", crpfb_status_str(st));
            if (isfinite(scale) && fabs(scale) < 1e12) { /* keeps |z| well below CRPFB_SAMPLE_MAX */
                for (i = 0; i < 2 * wl; i++) window[i] = (crpfb_real)(window[i] * scale);
            }
            st = crpfb_process(&det, window, wl, &res);
            FZ_CHECK(st == CRPFB_OK, "process: %s", crpfb_status_str(st));
            FZ_CHECK(res.blocks == cfg.blocks && res.subs_per_block == cfg.subs_per_block, "result shape");
            for (i = 0; i < cfg.blocks; i++)
                FZ_CHECK(res.winner[i] < cfg.filters, "winner %u of %u", (unsigned)res.winner[i],
                         (unsigned)cfg.filters);
            FZ_CHECK(isfinite(res.metric), "accepted configuration, metric %g", res.metric);
            for (i = 0; i < (size_t)cfg.blocks * cfg.subs_per_block; i++)
                FZ_CHECK(isfinite((double)res.freq[i]) && isfinite((double)res.chirp[i]) &&
                             isfinite((double)res.local[i]),
                         "accepted configuration, track not finite at %zu", i);
            FZ_CHECK((const unsigned char *)res.winner >= lo && (const unsigned char *)res.winner < hi &&
                         (const unsigned char *)res.freq >= lo && (const unsigned char *)res.freq < hi &&
                         (const unsigned char *)res.local >= lo && (const unsigned char *)res.local < hi,
                     "result arrays outside the workspace");
        }
        for (i = 0; i < GUARD; i++)
            FZ_CHECK(ws[ws_bytes + i] == 0xC3, "wrote past the workspace (byte %zu)", i);
    }
    return 0;
}
