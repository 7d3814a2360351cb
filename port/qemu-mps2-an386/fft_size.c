/*
 * fft_size.c - the code an FFT brings into an image: the same caller with
 * no FFT (FFT_IMPL 0), the library's own fft_rows (1: one chirp row of the
 * grid map, R = 4 FFTs of 32 points; its twiddles are computed at
 * crpfb_init into the workspace, so no table in flash) or CMSIS-DSP's
 * arm_cfft_f32 with its 32-point tables (2). Linked with --gc-sections;
 * the text of 1 or 2 minus that of 0 is the FFT's (code and constants).
 */
#include "semihost.h"
#if FFT_IMPL == 1
#include "kernels/powermap_body.h"
#elif FFT_IMPL == 2
#include "arm_const_structs.h"
#include "arm_math.h"
#endif

static float buf[2 * 4 * 32], tw[2 * 32];
static volatile unsigned run_L = 32, run_R = 4; /* run-time values, as in the library */

int main(void)
{
    volatile float *sink = buf;
    buf[1] = (float)run_L; /* written: the buffer stays in .bss in every variant */
#if FFT_IMPL == 1
    fft_rows(buf, buf + 4 * 32, run_L, run_R, tw, tw + 32);
#elif FFT_IMPL == 2
    unsigned r;
#if defined(ARM_MATH_MVEF) && !defined(ARM_MATH_AUTOVECTORIZE)
    arm_cfft_instance_f32 S; /* Helium: the length's init fills it */
    arm_cfft_init_32_f32(&S);
#else
    const arm_cfft_instance_f32 S = arm_cfft_sR_f32_len32;
#endif
    for (r = 0; r < 4; r++)
        arm_cfft_f32(&S, buf + 2 * 32 * r, 0, 1);
#endif
    (void)tw;
    m4_exit(sink[0] != 0.0f);
}
