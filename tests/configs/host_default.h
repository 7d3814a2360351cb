/* host_default.h - the host library as plain `make` builds it: float, OpenMP
 * (the build adds CRPFB_OPENMP and -fopenmp), every x86-64 kernel chosen at
 * run time. Nothing to set: the defaults of crpfb_config.h. */
#ifndef CRPFB_TESTS_CONFIG_HOST_DEFAULT_H
#define CRPFB_TESTS_CONFIG_HOST_DEFAULT_H
#endif
