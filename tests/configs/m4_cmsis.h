/* m4_cmsis.h - the Cortex-M4F firmware (m4f.h) with CMSIS-DSP's arm_cfft_f32
 * in the grid map for sim2's 32-sample subintervals (make firmware-test-cmsis
 * fetches and links CMSIS-DSP). */
#ifndef CRPFB_TESTS_CONFIG_M4_CMSIS_H
#define CRPFB_TESTS_CONFIG_M4_CMSIS_H
#include "m4f.h"
#define CRPFB_WITH_CMSIS_FFT 32
#endif
