/* kernels_neon.c - the kernel table for AArch64 Advanced SIMD (the target's baseline). */
#include "kernels/kernels.h"

#ifdef CRPFB__KERNELS_NEON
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

const crpfb__kernels crpfb__kernels_neon = {CRPFB_KERNEL_NEON, lfm_correlate, normals4, energies, CRPFB__GRID_KERNELS(powermap, map_costs), CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate)};
#else
typedef int crpfb__no_neon_kernel; /* (ISO C forbids an empty file) */
#endif
