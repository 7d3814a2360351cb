/* kernels_avx2.c - the kernel table for AVX2 with FMA (built with -mavx2 -mfma). */
#include "kernels/kernels.h"

#ifdef CRPFB__KERNELS_X86
#define CRPFB__ISA_VECTOR_BYTES 32
#include "kernels/energy_body.h"
#include "kernels/lfm_body.h"
#include "kernels/normals_body.h"
#if CRPFB_WITH_FOLLOWUP
#include "kernels/offset_body.h"
#endif
#if CRPFB_WITH_GRID
#include "kernels/powermap_body.h"
#endif

const crpfb__kernels crpfb__kernels_avx2 = {CRPFB_KERNEL_AVX2, lfm_correlate, normals4, energies, CRPFB__GRID_KERNELS(powermap, map_costs), CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate)};
#else
typedef int crpfb__no_avx2_kernel; /* (ISO C forbids an empty file) */
#endif
