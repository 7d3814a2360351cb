/* kernels_sse2.c - the kernel table for x86-64's baseline SSE2 (built with -msse2). */
#include "kernels/kernels.h"

#ifdef CRPFB__KERNELS_X86
#define CRPFB__ISA_VECTOR_BYTES 16
#include "kernels/energy_body.h"
#include "kernels/lfm_body.h"
#include "kernels/normals_body.h"
#if CRPFB_WITH_FOLLOWUP
#include "kernels/offset_body.h"
#endif
#if CRPFB_WITH_GRID
#include "kernels/powermap_body.h"
#endif

const crpfb__kernels crpfb__kernels_sse2 = {CRPFB_KERNEL_SSE2, lfm_correlate, normals4, energies, CRPFB__GRID_KERNELS(powermap, map_costs), CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate)};
#else
typedef int crpfb__no_sse2_kernel; /* (ISO C forbids an empty file) */
#endif
