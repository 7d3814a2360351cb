/*
 * golden_runner.c - firmware test: run every golden vector (tests/target/
 * golden.h, data from tools/golden/golden_gen) through crpfb_process on the
 * target and compare with the host's results.
 *
 *   pass:   same status; metric within GOLDEN_METRIC_RTOL relative; the
 *           same winner in every block; track f_k, c_k and local metrics
 *           within tolerance; after a refusal the detector, the workspace and
 *           the result are unchanged.
 *   output: one line per vector, then key=value lines (workspace bytes of
 *           the paper's configurations, timer ticks and instructions per
 *           window for the vectors marked `measure`, stack high-water mark).
 *   kernels: every vector with crpfb_init's kernel (keys m4.<vector>.*),
 *           then again with each other kernel the build has (keys
 *           m4.<kernel>.<vector>.*: the scalar one beside MVE on the M55).
 *           On the exact sim2 windows (`measure` 1) every filter's cost
 *           must also agree with the first kernel's within 1e-6 of the
 *           window's energy, the tolerance of tests/unit/test_kernels.c
 *           (key m4.<kernel>.<vector>.max_cost_diff: the largest
 *           difference over the energy).
 *   exit:   0 when everything matched, 1 otherwise (semihosting exit code).
 *
 * Built with -DGOLDEN_ONLY_MEASURED=n it runs only the vectors marked
 * `measure` n, with crpfb_init's kernel only (for instruction profiles of
 * one configuration).
 *
 * Instruction counts are exact only under QEMU -icount shift=0 (one
 * instruction per virtual ns; CMSDK timer 0 at 25 MHz, i.e. 40 instructions
 * per tick, checked by m4_timer_calibrate).
 */
#include <string.h>

#include "crpfb/crpfb.h"
#include "golden.h"
#include "semihost.h"

#define WS_CAP (256u * 1024u)

static unsigned char ws[WS_CAP] __attribute__((aligned(CRPFB_SEGMENT_ALIGN)));
static unsigned char ws_copy[WS_CAP];
static crpfb_detector det;

/* The static-array form of the paper's sim2 workspace (must agree with crpfb_workspace_size). */
static unsigned char ws_sim2_static[CRPFB_WORKSPACE_BYTES(2000, 1, 16, 1)] __attribute__((used));

static double dabs(double x) { return x < 0 ? -x : x; }

static int close_rel(double a, double b, double rtol, double atol)
{
    double s = dabs(a) > dabs(b) ? dabs(a) : dabs(b);
    return dabs(a - b) <= rtol * s + atol;
}

/* Whether the case asks for a feature this build left out (CRPFB_WITH_*):
 * such a case must be refused with CRPFB_E_NOT_BUILT, nothing written. */
static int left_out(const crpfb_config *c)
{
    const int fe = c->front_end.shape > 0.0 && c->front_end.shape < 1.0;
    return (c->evaluation == CRPFB_EVAL_GRID && !CRPFB_WITH_GRID) ||
           (c->algorithm == CRPFB_ALGO_BANK && c->particles > 1 && !CRPFB_WITH_CRPF) ||
           (c->algorithm == CRPFB_ALGO_FB_CRPF && !CRPFB_WITH_FB_CRPF) ||
           (c->algorithm == CRPFB_ALGO_CHIRPLET_CHAIN && !CRPFB_WITH_CHAIN) ||
           (c->followup.candidates > 0 && !CRPFB_WITH_FOLLOWUP) || (fe && !CRPFB_WITH_FRONT_END) ||
           (c->followup.candidates > 0 && c->followup.keep > 0 && !CRPFB_WITH_FOLLOWUP_KEEP) ||
           (fe && c->front_end.shape != 0.5 && !CRPFB_FRONT_END_ANY_SHAPE);
}

static int skipped;

/* "" for crpfb_init's kernel, else "<name>." (the keys' infix) */
static const char *kernel_key;
static char kernel_key_buf[16];

/* The first kernel's filter costs of the exact sim2 windows, slot by slot */
#define COST_SLOTS 2
#define COST_MAX 2000
static crpfb_real ref_costs[COST_SLOTS][COST_MAX];
static int cost_slot;

/* Every filter's cost against the first kernel's (0: agree or nothing to
 * compare; 1: a filter differs by more than 1e-6 of the energy). */
static int compare_costs(const golden_case *g, crpfb_kernel kernel)
{
    const crpfb_real *cs;
    const int slot = cost_slot++;
    double energy = 0, worst = 0;
    size_t i, M = g->cfg.filters;
    if (slot >= COST_SLOTS || M > COST_MAX || crpfb_filter_costs(&det, 0, &cs) != CRPFB_OK) {
        m4_printf("FAIL %s: no filter costs to compare (slot %d, M %zu)\n", g->name, slot, M);
        return 1;
    }
    if (kernel == CRPFB_KERNEL_AUTO) {
        memcpy(ref_costs[slot], cs, M * sizeof *cs);
        return 0;
    }
    for (i = 0; i < 2 * g->n; i++)
        energy += (double)g->z[i] * (double)g->z[i];
    for (i = 0; i < M; i++) {
        double d = dabs((double)cs[i] - (double)ref_costs[slot][i]);
        worst = d > worst ? d : worst;
    }
    m4_printf("m4.%s%s.max_cost_diff=%.3e\n", kernel_key, g->name, worst / energy);
    if (worst > 1e-6 * energy) {
        m4_printf("FAIL %s: kernel %s: a filter's cost differs from the first kernel's by %.3g of the "
                  "energy (> 1e-6)\n", g->name, crpfb_kernel_name(kernel), worst / energy);
        return 1;
    }
    return 0;
}

static int run_case(const golden_case *g, double ipt, crpfb_kernel kernel)
{
    crpfb_result res, res_before;
    crpfb_detector det_before;
    crpfb_status st;
    size_t need = crpfb_workspace_size(&g->cfg), i, P, K;
    uint32_t ticks;
    int bad = 0;

    if (left_out(&g->cfg)) {
        crpfb_detector untouched;
        memset(&det, 0x5a, sizeof det);
        memcpy(&untouched, &det, sizeof det);
        st = crpfb_init(&det, &g->cfg, ws, WS_CAP, NULL);
        if (st != CRPFB_E_NOT_BUILT || need != 0 || memcmp(&untouched, &det, sizeof det) != 0) {
            m4_printf("FAIL %s: left out of this build, but init gave %s\n", g->name,
                      crpfb_status_str(st));
            return 1;
        }
        m4_printf("ok   %-28s not built: CRPFB_E_NOT_BUILT, state unchanged\n", g->name);
        skipped++;
        return 0;
    }
    if (need == 0 || need > WS_CAP) {
        m4_printf("FAIL %s: workspace %zu bytes (cap %u)\n", g->name, need, WS_CAP);
        return 1;
    }
    st = crpfb_init(&det, &g->cfg, ws, need, NULL);
    if (st != CRPFB_OK) {
        m4_printf("FAIL %s: init %s\n", g->name, crpfb_status_str(st));
        return 1;
    }
    if (kernel != CRPFB_KERNEL_AUTO && (st = crpfb_set_kernel(&det, kernel)) != CRPFB_OK) {
        m4_printf("FAIL %s: kernel %s: %s\n", g->name, crpfb_kernel_name(kernel), crpfb_status_str(st));
        return 1;
    }
    memset(&res, 0xA5, sizeof res);
    if (g->status != CRPFB_OK) {
        memcpy(ws_copy, ws, need);
        memcpy(&det_before, &det, sizeof det);
        memcpy(&res_before, &res, sizeof res);
    }
    m4_stack_repaint();
    m4_timer_start();
    st = crpfb_process(&det, g->z, g->n, &res);
    ticks = m4_timer_ticks();

    if ((int32_t)st != g->status) {
        m4_printf("FAIL %s: status %s, host %s\n", g->name, crpfb_status_str(st),
                  crpfb_status_str((crpfb_status)g->status));
        return 1;
    }
    if (st != CRPFB_OK) {
        if (memcmp(ws_copy, ws, need) != 0 || memcmp(&det_before, &det, sizeof det) != 0 ||
            memcmp(&res_before, &res, sizeof res) != 0) {
            m4_printf("FAIL %s: refused with %s but changed the state\n", g->name, crpfb_status_str(st));
            return 1;
        }
        m4_printf("ok   %-28s %s, state unchanged\n", g->name, crpfb_status_str(st));
        return 0;
    }

    P = g->cfg.blocks;
    K = g->cfg.subs_per_block;
    if (!close_rel(res.metric, g->metric, GOLDEN_METRIC_RTOL, 0.0)) {
        m4_printf("FAIL %s: metric %.9g, host %.9g (rel %.3g)\n", g->name, res.metric, g->metric,
                  dabs(res.metric - g->metric) / dabs(g->metric));
        bad = 1;
    }
    if (res.blocks != P || res.subs_per_block != K) {
        m4_printf("FAIL %s: result shape %u x %u\n", g->name, (unsigned)res.blocks,
                  (unsigned)res.subs_per_block);
        return 1;
    }
    for (i = 0; i < P; i++) {
        if (res.winner[i] != g->winner[i]) {
            m4_printf("FAIL %s: block %zu winner %u, host %u (host gap to runner-up %.3g)\n", g->name, i,
                      (unsigned)res.winner[i], (unsigned)g->winner[i], g->gap);
            bad = 1;
        }
    }
    if (!bad) {
        for (i = 0; i < P * K; i++) {
            if (!close_rel(res.freq[i], g->freq[i], GOLDEN_TRACK_RTOL, GOLDEN_FREQ_ATOL) ||
                !close_rel(res.chirp[i], g->chirp[i], GOLDEN_TRACK_RTOL, GOLDEN_CHIRP_ATOL)) {
                m4_printf("FAIL %s: track[%zu] (%.7g, %.7g), host (%.7g, %.7g)\n", g->name, i,
                          (double)res.freq[i], (double)res.chirp[i], (double)g->freq[i], (double)g->chirp[i]);
                bad = 1;
                break;
            }
            if (!close_rel(res.local[i], g->local[i], 0.0, GOLDEN_LOCAL_RTOL * dabs(g->metric))) {
                m4_printf("FAIL %s: local[%zu] %.7g, host %.7g\n", g->name, i, (double)res.local[i],
                          (double)g->local[i]);
                bad = 1;
                break;
            }
        }
    }
    if (!bad && g->measure == 1 && compare_costs(g, kernel))
        bad = 1;
    if (bad) return 1;
    m4_printf("ok   %-28s metric %.9g (host %.9g) winner %u ticks %u\n", g->name, res.metric, g->metric,
              (unsigned)res.winner[0], (unsigned)ticks);
    if (g->measure) {
        m4_printf("m4.%s%s.timer_ticks=%u\n", kernel_key, g->name, (unsigned)ticks);
        m4_printf("m4.%s%s.instructions=%lu\n", kernel_key, g->name,
                  (unsigned long)((double)ticks * ipt + 0.5));
        m4_printf("m4.%s%s.stack_used_bytes=%zu\n", kernel_key, g->name, m4_stack_used());
    }
    return 0;
}

int main(void)
{
    size_t i;
    int failures = 0, k, runs = 0;
    crpfb_kernel first = CRPFB_KERNEL_AUTO;
    double ipt = m4_timer_calibrate();
    crpfb_config c;

    m4_printf("crpfb golden vectors on Cortex-M4F (mps2-an386), %u vectors\n", (unsigned)golden_case_count);
    m4_printf("m4.timer_instructions_per_tick=%.3f\n", ipt);

    crpfb_config_sim1(&c);
    m4_printf("sim1.workspace_bytes=%zu\n", crpfb_workspace_size(&c));
    crpfb_config_sim2(&c);
    m4_printf("sim2.workspace_bytes=%zu\n", crpfb_workspace_size(&c));
    if (crpfb_workspace_size(&c) != sizeof ws_sim2_static) {
        m4_printf("FAIL CRPFB_WORKSPACE_BYTES(sim2) = %zu != crpfb_workspace_size %zu\n",
                  sizeof ws_sim2_static, crpfb_workspace_size(&c));
        failures++;
    }
    c.evaluation = CRPFB_EVAL_GRID;
    m4_printf("sim2.grid.workspace_bytes=%zu\n", crpfb_workspace_size(&c));
    crpfb_config_sim3(&c);
    m4_printf("sim3.workspace_bytes=%zu\n", crpfb_workspace_size(&c));
    m4_printf("m4.sizeof_detector=%zu\n", sizeof(crpfb_detector));

    crpfb_config_sim2(&c);
    if (crpfb_init(&det, &c, ws, WS_CAP, NULL) == CRPFB_OK)
        first = crpfb_get_kernel(&det); /* crpfb_init's choice */
    /* k = 0: crpfb_init's kernel; then every other kernel of the build */
    for (k = CRPFB_KERNEL_AUTO; k < CRPFB_KERNEL_COUNT; k++) {
        if (k != CRPFB_KERNEL_AUTO && (k == (int)first || !crpfb_kernel_available((crpfb_kernel)k)))
            continue;
#ifdef GOLDEN_ONLY_MEASURED
        if (k != CRPFB_KERNEL_AUTO)
            break;
#endif
        kernel_key = "";
        if (k != CRPFB_KERNEL_AUTO) {
            size_t n = strlen(crpfb_kernel_name((crpfb_kernel)k));
            memcpy(kernel_key_buf, crpfb_kernel_name((crpfb_kernel)k), n);
            kernel_key_buf[n] = '.';
            kernel_key_buf[n + 1] = 0;
            kernel_key = kernel_key_buf;
        }
        cost_slot = 0;
        m4_printf("== kernel %s%s\n", crpfb_kernel_name(k == CRPFB_KERNEL_AUTO ? first : (crpfb_kernel)k),
                  k == CRPFB_KERNEL_AUTO ? " (crpfb_init's choice)" : "");
        for (i = 0; i < golden_case_count; i++) {
#ifdef GOLDEN_ONLY_MEASURED
            /* GOLDEN_ONLY_MEASURED=n: the windows marked n (1: the exact sim2
             * windows, 2: the grid's, 3: the best detector's) */
            if (golden_cases[i].measure != GOLDEN_ONLY_MEASURED) continue;
#endif
            failures += run_case(&golden_cases[i], ipt, (crpfb_kernel)k);
        }
        runs++;
    }

    m4_printf("%s: %d of %u vectors failed, %d kernel(s) (%d of the runs left out of this build and refused)\n",
              failures ? "FAILED" : "PASSED", failures, (unsigned)golden_case_count * (unsigned)runs, runs,
              skipped);
    return failures ? 1 : 0;
}
