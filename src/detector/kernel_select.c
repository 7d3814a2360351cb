/* kernel_select.c - a detector's kernel table (crpfb_kernels.h): the
 * widest the CPU runs after crpfb_init, or the one a caller forces. */
#include "core/internal.h"

crpfb_status crpfb_set_kernel(crpfb_detector *det, crpfb_kernel k)
{
    const crpfb__kernels *t;
    if (det == NULL)
        return CRPFB_E_NULL;
    if (det->magic != CRPFB__MAGIC)
        return CRPFB_E_NOT_INIT;
    t = crpfb__kernels_get(k);
    if (t == NULL)
        return CRPFB_E_KERNEL;
    det->kernels = t;
    return CRPFB_OK;
}

crpfb_kernel crpfb_get_kernel(const crpfb_detector *det)
{
    if (det == NULL || det->magic != CRPFB__MAGIC || det->kernels == NULL)
        return CRPFB_KERNEL_AUTO;
    return det->kernels->id;
}
