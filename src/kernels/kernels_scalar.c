/* kernels_scalar.c - the kernel table for portable C, no vectors (every target). */
#include "kernels/kernels.h"

#define CRPFB__ISA_VECTOR_BYTES 0
#include "kernels/energy_body.h"
#include "kernels/lfm_body.h"
#include "kernels/normals_body.h"
#if CRPFB_WITH_FOLLOWUP
#include "kernels/offset_body.h"
#endif
#if CRPFB_WITH_GRID
#include "kernels/powermap_body.h"
#endif

#ifdef CRPFB__KERNELS_MVE
/* The MVE table (kernels_mve.c) has Helium code for the LFM correlation,
 * the normals and the energies; it shares these entries, under external
 * names. */
#define CRPFB__SHARE(fn) extern __typeof__(fn) crpfb__scalar_##fn __attribute__((alias(#fn)))
#if CRPFB_WITH_GRID
CRPFB__SHARE(powermap);
CRPFB__SHARE(map_costs);
#endif
#if CRPFB_WITH_FOLLOWUP
CRPFB__SHARE(offset_sums);
CRPFB__SHARE(chain_rotate);
#endif
#endif

const crpfb__kernels crpfb__kernels_scalar = {CRPFB_KERNEL_SCALAR, lfm_correlate, normals4, energies, CRPFB__GRID_KERNELS(powermap, map_costs), CRPFB__FOLLOWUP_KERNELS(offset_sums, chain_rotate)};
