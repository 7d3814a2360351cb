/*
 * kernels_mve.c - the kernel table for Arm Helium (M-profile Vector
 * Extension with floating point, MVE-F: the Cortex-M55), in float builds.
 *
 * The LFM correlation, the normals and the energies are written with
 * arm_mve.h intrinsics, four lanes per vector. MVE has eight vector
 * registers, so the correlation runs one vector of atoms at a time, as a
 * Horner sum that carries seven vectors (below), and takes the sample from a
 * core register (vector-by-scalar multiply-adds). The anchors and the
 * normals are lfm_body.h's and normals_body.h's arithmetic on four lanes
 * (mathx.h's sin/cos and log, vectorised). The grid's and the follow-up's
 * entries are the scalar table's (kernels_scalar.c shares them): they are
 * not the exact bank's hot loops, and the grid map's batch stays one row so
 * that CRPFB_WITH_CMSIS_FFT (CMSIS-DSP's Helium FFT) still applies.
 */
#include "kernels/kernels.h"

#ifdef CRPFB__KERNELS_MVE
#include <arm_mve.h>

#include "math/mathx.h"
#include "rng/philox.h"

/* The same sums as energy_body.h, four partial sums per vector; 2 L is a
 * multiple of 4 unless L is odd (the last sample then alone). */
static void energies(const crpfb_real *z, uint32_t L, uint32_t K, crpfb_real *e)
{
    uint32_t k;
    for (k = 0; k < K; k++) {
        const crpfb_real *zk = z + (size_t)2 * k * L;
        float32x4_t a = vdupq_n_f32(0), b = a, v, w;
        crpfb_real s;
        uint32_t i = 0;
        for (; i + 8 <= 2 * L; i += 8) {
            v = vld1q_f32(zk + i);
            w = vld1q_f32(zk + i + 4);
            a = vfmaq_f32(a, v, v);
            b = vfmaq_f32(b, w, w);
        }
        if (i + 4 <= 2 * L) {
            v = vld1q_f32(zk + i);
            a = vfmaq_f32(a, v, v);
            i += 4;
        }
        a = vaddq_f32(a, b);
        s = (vgetq_lane_f32(a, 0) + vgetq_lane_f32(a, 1)) +
            (vgetq_lane_f32(a, 2) + vgetq_lane_f32(a, 3));
        for (; i < 2 * L; i++)
            s += zk[i] * zk[i];
        e[k] = s;
    }
}

/* crpfb__wrap_turns of four phases: x - round(x), the same arithmetic */
static inline float32x4_t wrap4(float32x4_t x)
{
    return vsubq_f32(x, vsubq_n_f32(vaddq_n_f32(x, 12582912.0f), 12582912.0f));
}

/* crpfb__sincos_turns of four phases in [-1/2, 1/2]: the same quadrant split
 * and polynomials, the quadrant's swap and signs by predicate and sign bit */
static inline void sincos4(float32x4_t x, float32x4_t *s, float32x4_t *c)
{
    const int32x4_t q = vsubq_n_s32(vcvtq_s32_f32(vaddq_n_f32(vmulq_n_f32(x, 4.0f), 2.5f)), 2);
    const float32x4_t t = vmulq_n_f32(vsubq_f32(x, vmulq_n_f32(vcvtq_f32_s32(q), 0.25f)),
                                      (float)CRPFB__TWO_PI);
    const float32x4_t t2 = vmulq_f32(t, t);
    float32x4_t sp = vdupq_n_f32(1.0f / 362880), cp = vdupq_n_f32(-1.0f / 3628800);
    uint32x4_t odd, sw;
    sp = vfmasq_n_f32(sp, t2, -1.0f / 5040); /* p t2 + c, innermost first */
    sp = vfmasq_n_f32(sp, t2, 1.0f / 120);
    sp = vfmasq_n_f32(sp, t2, -1.0f / 6);
    sp = vmulq_f32(vfmasq_n_f32(sp, t2, 1.0f), t);
    cp = vfmasq_n_f32(cp, t2, 1.0f / 40320);
    cp = vfmasq_n_f32(cp, t2, -1.0f / 720);
    cp = vfmasq_n_f32(cp, t2, 1.0f / 24);
    cp = vfmasq_n_f32(cp, t2, -0.5f);
    cp = vfmasq_n_f32(cp, t2, 1.0f);
    /* odd quarter: sin <-> cos, by bits (gcc 12 fails on a predicated select
     * here); then q & 3 in {2, 3}: -sin, in {1, 2}: -cos, i.e. the sign bit
     * from bit 1 of q and of q + 1 */
    odd = vreinterpretq_u32_s32(vnegq_s32(vandq_s32(q, vdupq_n_s32(1)))); /* all ones if odd */
    sw = vandq_u32(veorq_u32(vreinterpretq_u32_f32(sp), vreinterpretq_u32_f32(cp)), odd);
    *s = vreinterpretq_f32_u32(veorq_u32(veorq_u32(vreinterpretq_u32_f32(sp), sw),
        vreinterpretq_u32_s32(vshlq_n_s32(vandq_s32(q, vdupq_n_s32(2)), 30))));
    *c = vreinterpretq_f32_u32(veorq_u32(veorq_u32(vreinterpretq_u32_f32(cp), sw),
        vreinterpretq_u32_s32(vshlq_n_s32(vandq_s32(vaddq_n_s32(q, 1), vdupq_n_s32(2)), 30))));
}

/* Per-lane division and square root: MVE has neither for vectors (the
 * scalar FPU's registers alias the vector's, s0..s3 = q0). */
static inline float32x4_t div4(float32x4_t n, float32x4_t d)
{
    float a[4], b[4];
    vst1q_f32(a, n);
    vst1q_f32(b, d);
    a[0] /= b[0];
    a[1] /= b[1];
    a[2] /= b[2];
    a[3] /= b[3];
    return vld1q_f32(a);
}

static inline float32x4_t sqrt4(float32x4_t x)
{
    float a[4];
    vst1q_f32(a, x);
    a[0] = crpfb__sqrt(a[0]);
    a[1] = crpfb__sqrt(a[1]);
    a[2] = crpfb__sqrt(a[2]);
    a[3] = crpfb__sqrt(a[3]);
    return vld1q_f32(a);
}

/* crpfb__log_unit of four x in (0, 1]: the same exponent split (m > sqrt 2
 * by the integer order of positive floats, m / 2 by the exponent field) and
 * the same series */
static inline float32x4_t log4(float32x4_t x)
{
    const uint32x4_t bits = vreinterpretq_u32_f32(x);
    const int32x4_t mb = vreinterpretq_s32_u32(
        vorrq_u32(vandq_u32(bits, vdupq_n_u32(0x007fffffu)), vdupq_n_u32(0x3f800000u)));
    const int32x4_t big = vshrq_n_s32(vsubq_s32(vdupq_n_s32(0x3fb504f3), mb), 31); /* -1: m > sqrt 2 */
    const int32x4_t e = vsubq_s32(vsubq_n_s32(vreinterpretq_s32_u32(vshrq_n_u32(bits, 23)), 127), big);
    const float32x4_t m =
        vreinterpretq_f32_s32(vsubq_s32(mb, vandq_s32(big, vdupq_n_s32(0x00800000))));
    const float32x4_t t = div4(vsubq_n_f32(m, 1.0f), vaddq_n_f32(m, 1.0f));
    const float32x4_t t2 = vmulq_f32(t, t);
    float32x4_t p = vdupq_n_f32(1.0f / 9);
    p = vfmasq_n_f32(p, t2, 1.0f / 7);
    p = vfmasq_n_f32(p, t2, 1.0f / 5);
    p = vfmasq_n_f32(p, t2, 1.0f / 3);
    p = vfmasq_n_f32(p, t2, 1.0f);
    return vfmaq_n_f32(vmulq_f32(vmulq_n_f32(t, 2.0f), p), vcvtq_f32_s32(e),
                       (crpfb_real)0.69314718055994530942);
}

/* crpfb__normal_pair of four pairs of words, sigma applied */
static inline void normal_pair4(uint32x4_t w0, uint32x4_t w1, crpfb_real sigma, crpfb_real *vc,
                                crpfb_real *vs)
{
    const float32x4_t u0 = vmulq_n_f32(
        vaddq_n_f32(vcvtq_f32_s32(vreinterpretq_s32_u32(vshrq_n_u32(w0, 9))), 0.5f), 1.1920928955078125e-07f);
    const float32x4_t u1 = vmulq_n_f32(
        vaddq_n_f32(vcvtq_f32_s32(vreinterpretq_s32_u32(vshrq_n_u32(w1, 9))), 0.5f), 1.1920928955078125e-07f);
    float32x4_t sn, cs, r;
    sincos4(vsubq_n_f32(u1, 0.5f), &sn, &cs);
    r = sqrt4(vmulq_n_f32(log4(u0), -2.0f));
    vst1q_f32(vc, vmulq_n_f32(vmulq_f32(r, vnegq_f32(cs)), sigma));
    vst1q_f32(vs, vmulq_n_f32(vmulq_f32(r, vnegq_f32(sn)), sigma));
}

/* normals_body.h's normals4: Philox4x32-10 on four lanes (vmulhq_u32 and
 * vmulq_u32 give a product's two halves; the same integers as philox.h),
 * then both Box-Muller branches. Whole vectors are stored (the arrays are
 * padded to CRPFB_LANES, a multiple of 4). */
static void normals4(const crpfb__normals_args *a, crpfb_real *const v[4])
{
    const uint32x4_t iota = vidupq_n_u32(0, 1);
    const uint32x4_t M0 = vdupq_n_u32(CRPFB__PHILOX_M0), M1 = vdupq_n_u32(CRPFB__PHILOX_M1);
    uint32_t j;
    for (j = 0; j < a->count; j += 4) {
        uint32x4_t x0 = vaddq_n_u32(vmulq_n_u32(iota, a->di), a->i0 + j * a->di);
        uint32x4_t x1 = vaddq_n_u32(vmulq_n_u32(iota, a->dm), a->m0 + j * a->dm);
        uint32x4_t x2 = vdupq_n_u32(a->g), x3 = vdupq_n_u32(a->c3);
        uint32_t k0 = a->k0, k1 = a->k1;
        int r;
        for (r = 0; r < 10; r++) {
            const uint32x4_t hi0 = vmulhq_u32(x0, M0), lo0 = vmulq_u32(x0, M0);
            const uint32x4_t hi1 = vmulhq_u32(x2, M1), lo1 = vmulq_u32(x2, M1);
            x0 = veorq_u32(veorq_u32(hi1, x1), vdupq_n_u32(k0));
            x2 = veorq_u32(veorq_u32(hi0, x3), vdupq_n_u32(k1));
            x1 = lo1;
            x3 = lo0;
            k0 += CRPFB__PHILOX_W0;
            k1 += CRPFB__PHILOX_W1;
        }
        normal_pair4(x0, x1, a->sigma, v[0] + j, v[1] + j);
        normal_pair4(x2, x3, a->sigma, v[2] + j, v[3] + j);
    }
}

/* lfm_body.h's anchor_arrays, four lanes at a time (count a multiple of 4) */
static void anchor4(const crpfb_real *f, const crpfb_real *c, crpfb_real ts, uint32_t n0,
                    crpfb_real scale, size_t count, const crpfb__lfm_scratch *a)
{
    const crpfb_real tau = (crpfb_real)n0 * ts;
    const crpfb_real half_tau2 = tau * tau * (crpfb_real)0.5;
    const crpfb_real ts2 = ts * ts;
    const crpfb_real mid = (crpfb_real)n0 + (crpfb_real)0.5;
    size_t j;
    for (j = 0; j < count; j += 4) {
        const float32x4_t fj = vld1q_f32(f + j), cj = vld1q_f32(c + j);
        const float32x4_t cts2 = vmulq_n_f32(cj, ts2);
        float32x4_t sr, cr, sd, cd;
        sincos4(wrap4(cts2), &sd, &cd);
        vst1q_f32(a->dr + j, cd);
        vst1q_f32(a->di + j, sd);
        if (n0 == 0) { /* the atom starts at phase 0: h = 1/sqrt(L) */
            sincos4(wrap4(vaddq_f32(wrap4(vmulq_n_f32(fj, ts)), wrap4(vmulq_n_f32(cts2, 0.5f)))), &sr,
                    &cr);
            vst1q_f32(a->hr + j, vdupq_n_f32(scale));
            vst1q_f32(a->hi + j, vdupq_n_f32(0));
        } else {
            float32x4_t sh, ch;
            sincos4(wrap4(vaddq_f32(wrap4(vmulq_n_f32(fj, tau)), wrap4(vmulq_n_f32(cj, half_tau2)))),
                    &sh, &ch);
            sincos4(wrap4(vaddq_f32(wrap4(vmulq_n_f32(fj, ts)), wrap4(vmulq_n_f32(cts2, mid)))), &sr,
                    &cr);
            vst1q_f32(a->hr + j, vmulq_n_f32(ch, scale));
            vst1q_f32(a->hi + j, vmulq_n_f32(sh, scale));
        }
        vst1q_f32(a->rr + j, cr);
        vst1q_f32(a->ri + j, sr);
    }
}

/*
 * The correlation as a Horner sum. With h_{n+1} = h_n r_n and |h_n| = 1/sqrt(L),
 * Sum_n z_n conj(h_n) = conj(h_last) a, a = (..(z_0 r_0 + z_1) r_1 + ..) + z_last,
 * so one complex multiply-add per sample (a = a r + z: two vector-by-scalar
 * multiply-adds and two multiply-adds) and the phase step's recurrence
 * r *= d; lfm_body.h's loop also carries h. Seven vectors live: they fit in
 * MVE's eight registers. A subinterval longer than CRPFB_ANCHOR is summed in
 * blocks, each from its own anchor and rotated by conj(h) at its last sample
 * (one more anchor per block); a single block needs only |a|^2 / L.
 * |d| is 1 only to the rounding of sin/cos, so |h| drifts: by |d|^(n(n-1)/2)
 * at sample n of the direct loop (from 0 at the block's start, a third of
 * the last sample's drift on average), by the mirror image here (from the
 * last sample, two thirds on average). A third of the block's drift is
 * divided out of a, so the mean drift is the direct loop's: against a
 * double sum the two are then as accurate (without, Horner's error is
 * twice the direct loop's), and they differ least.
 */
/* |d|^2 - 1 of four chirp steps (|d| is 1 up to the rounding of sin/cos);
 * d is near 1, so dr^2 - 1 is exact enough fused */
static inline float32x4_t dnorm4(float32x4_t dr, float32x4_t di)
{
    return vfmaq_f32(vfmaq_f32(vdupq_n_f32(-1.0f), dr, dr), di, di);
}

/* a = Sum over n0 <= n < n1 of z_n times the product of r_n0 .. r_{n-1}
 * (Horner: a = a r + z_n, r *= d), for four atoms */
static inline void horner4(const crpfb_real *z, uint32_t n0, uint32_t n1, float32x4_t rr,
                           float32x4_t ri, const float32x4_t dr, const float32x4_t di,
                           float32x4_t *par, float32x4_t *pai)
{
    float32x4_t ar = vdupq_n_f32(z[2 * n0]), ai = vdupq_n_f32(z[2 * n0 + 1]), t;
    uint32_t n;
    for (n = n0 + 1; n < n1; n++) {
        t = vfmsq_f32(vfmasq_n_f32(ar, rr, z[2 * n]), ai, ri);
        ai = vfmaq_f32(vfmasq_n_f32(ai, rr, z[2 * n + 1]), ar, ri);
        ar = t;
        t = vfmsq_f32(vmulq_f32(rr, dr), ri, di);
        ri = vfmaq_f32(vmulq_f32(ri, dr), rr, di);
        rr = t;
    }
    *par = ar;
    *pai = ai;
}

static void lfm_correlate(const crpfb_real *z, uint32_t L, crpfb_real ts, const crpfb_real *f,
                          const crpfb_real *c, crpfb_real *loc, size_t lanes,
                          const crpfb__lfm_scratch *s)
{
    const crpfb_real scale = 1.0f / crpfb__sqrt((crpfb_real)L);
    size_t jb;
    anchor4(f, c, ts, 0, scale, lanes, s);
    if (L <= CRPFB_ANCHOR) { /* one block (sim2: L = 32), the loop alone */
        for (jb = 0; jb < lanes; jb += 4) {
            const float32x4_t dr = vld1q_f32(s->dr + jb), di = vld1q_f32(s->di + jb);
            float32x4_t ar, ai, p;
            horner4(z, 0, L, vld1q_f32(s->rr + jb), vld1q_f32(s->ri + jb), dr, di, &ar, &ai);
            p = vmulq_n_f32(vfmaq_f32(vmulq_f32(ar, ar), ai, ai), scale * scale);
            /* |d|'s drift: a third of |d|^((L-1)(L-2)) out of |a|^2, to first
             * order in |d|^2 - 1 (above) */
            vst1q_f32(loc + jb, vfmaq_n_f32(p, vmulq_f32(p, dnorm4(dr, di)),
                                            -(crpfb_real)((L - 1) * (L - 2) / 2) / 3));
        }
        return;
    }
    for (jb = 0; jb < lanes; jb += 4) {
        float32x4_t sr = vdupq_n_f32(0), si = sr, ar, ai, dr, di;
        uint32_t n0;
        const crpfb__lfm_scratch sb = crpfb__lfm_scratch_at(s, jb);
        dr = vld1q_f32(sb.dr);
        di = vld1q_f32(sb.di);
        for (n0 = 0; n0 < L; n0 += CRPFB_ANCHOR) {
            const uint32_t n1 = L - n0 < CRPFB_ANCHOR ? L : n0 + CRPFB_ANCHOR;
            if (n0 > 0) /* re-anchor these four atoms from exact sin/cos */
                anchor4(f + jb, c + jb, ts, n0, scale, 4, &sb);
            horner4(z, n0, n1, vld1q_f32(sb.rr), vld1q_f32(sb.ri), dr, di, &ar, &ai);
            { /* |d|'s drift: a third of |d|^((B-1)(B-2)/2) out of a, B = n1 - n0 */
                const float32x4_t g = vmulq_n_f32(dnorm4(dr, di),
                                                  -(crpfb_real)((n1 - n0 - 1) * (n1 - n0 - 2) / 2) / 6);
                ar = vfmaq_f32(ar, ar, g);
                ai = vfmaq_f32(ai, ai, g);
            }
            /* s += conj(h_{n1-1}) a (an anchor for h at the block's last sample) */
            anchor4(f + jb, c + jb, ts, n1 - 1, scale, 4, &sb);
            {
                const float32x4_t hr = vld1q_f32(sb.hr), hi = vld1q_f32(sb.hi);
                sr = vfmaq_f32(vfmaq_f32(sr, hr, ar), hi, ai);
                si = vfmsq_f32(vfmaq_f32(si, hr, ai), hi, ar);
            }
            dr = vld1q_f32(sb.dr); /* (the same d: it does not depend on n) */
            di = vld1q_f32(sb.di);
        }
        vst1q_f32(loc + jb, vfmaq_f32(vmulq_f32(sr, sr), si, si));
    }
}

const crpfb__kernels crpfb__kernels_mve = {
    CRPFB_KERNEL_MVE, lfm_correlate, normals4, energies,
    CRPFB__GRID_KERNELS(crpfb__scalar_powermap, crpfb__scalar_map_costs),
    CRPFB__FOLLOWUP_KERNELS(crpfb__scalar_offset_sums, crpfb__scalar_chain_rotate)};
#else
typedef int crpfb__no_mve_kernel; /* (ISO C forbids an empty file) */
#endif
