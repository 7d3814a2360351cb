/* m4_cmsis.h - the default firmware build (make firmware) with CMSIS-DSP's
 * arm_cfft_f32 in the grid map for sim2's 32-sample subintervals; nothing
 * else differs, so make fft-compare sets its windows and image beside the
 * default build's (make firmware-test-cmsis fetches and links CMSIS-DSP). */
#ifndef CRPFB_TESTS_CONFIG_M4_CMSIS_H
#define CRPFB_TESTS_CONFIG_M4_CMSIS_H
#define CRPFB_WITH_CMSIS_FFT 32
#endif
