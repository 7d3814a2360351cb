/* status.c - names of the status codes, version and ABI tag. */
#include "crpfb/crpfb.h"

const char *crpfb_status_str(crpfb_status s)
{
    switch (s) {
#define CRPFB__NAME(x) case x: return #x;
    CRPFB__NAME(CRPFB_OK)
    CRPFB__NAME(CRPFB_E_NULL)
    CRPFB__NAME(CRPFB_E_ARGUMENT)
    CRPFB__NAME(CRPFB_E_NOT_INIT)
    CRPFB__NAME(CRPFB_E_SAMPLE_RATE)
    CRPFB__NAME(CRPFB_E_SAMPLES_PER_SUB)
    CRPFB__NAME(CRPFB_E_SUBS_PER_BLOCK)
    CRPFB__NAME(CRPFB_E_BLOCKS)
    CRPFB__NAME(CRPFB_E_FILTERS)
    CRPFB__NAME(CRPFB_E_PARTICLES)
    CRPFB__NAME(CRPFB_E_FREQ_RANGE)
    CRPFB__NAME(CRPFB_E_CHIRP_RANGE)
    CRPFB__NAME(CRPFB_E_PRIOR)
    CRPFB__NAME(CRPFB_E_SIGMA_V)
    CRPFB__NAME(CRPFB_E_Q)
    CRPFB__NAME(CRPFB_E_SIZE_OVERFLOW)
    CRPFB__NAME(CRPFB_E_PHASE_RANGE)
    CRPFB__NAME(CRPFB_E_WORKSPACE_SMALL)
    CRPFB__NAME(CRPFB_E_WORKSPACE_ALIGN)
    CRPFB__NAME(CRPFB_E_THREADS)
    CRPFB__NAME(CRPFB_E_KERNEL)
    CRPFB__NAME(CRPFB_E_ABI)
    CRPFB__NAME(CRPFB_E_WINDOW_LENGTH)
    CRPFB__NAME(CRPFB_E_NONFINITE_INPUT)
    CRPFB__NAME(CRPFB_E_NO_RESULT)
    CRPFB__NAME(CRPFB_E_INPUT_RANGE)
    CRPFB__NAME(CRPFB_E_TOO_FEW)
    CRPFB__NAME(CRPFB_E_NONFINITE_DATA)
    CRPFB__NAME(CRPFB_E_GEV_DEGENERATE)
    CRPFB__NAME(CRPFB_E_GEV_PARAM)
    CRPFB__NAME(CRPFB_E_PFA)
    CRPFB__NAME(CRPFB_E_WORK_SMALL)
    CRPFB__NAME(CRPFB_E_GEV_NO_CONVERGENCE)
    CRPFB__NAME(CRPFB_E_GEV_SUPPORT)
    CRPFB__NAME(CRPFB_E_NO_TABLE_ENTRY)
    CRPFB__NAME(CRPFB_E_CALLBACK)
#undef CRPFB__NAME
    }
    return "CRPFB_E_UNKNOWN";
}

uint32_t crpfb_version(void)
{
    return (uint32_t)CRPFB_VERSION;
}

void crpfb_abi_get(crpfb_abi *abi)
{
    if (abi == NULL)
        return;
    abi->version = (uint32_t)CRPFB_VERSION;
    abi->real_size = (uint32_t)sizeof(crpfb_real);
    abi->config_size = (uint32_t)sizeof(crpfb_config);
    abi->detector_size = (uint32_t)sizeof(crpfb_detector);
    abi->result_size = (uint32_t)sizeof(crpfb_result);
    abi->max_threads = (uint32_t)CRPFB_MAX_THREADS;
}

size_t crpfb_detector_sizeof(void)
{
    return sizeof(crpfb_detector);
}
