/*
 * energy_body.h - ||z_k||^2 of each subinterval of a block.
 * Included once by each kernels_<isa>.c.
 */
#ifndef CRPFB_ENERGY_BODY_H
#define CRPFB_ENERGY_BODY_H

#include "kernels/kernels.h"

static void energies(const crpfb_real *z, uint32_t L, uint32_t K, crpfb_real *e)
{
    uint32_t k;
    for (k = 0; k < K; k++) {
        const crpfb_real *zk = z + (size_t)2 * k * L;
        crpfb_real s = 0;
        uint32_t i;
        for (i = 0; i < 2 * L; i++)
            s += zk[i] * zk[i];
        e[k] = s;
    }
}

#endif /* CRPFB_ENERGY_BODY_H */
