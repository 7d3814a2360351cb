/* host_no_openmp.h - one thread, no OpenMP (built with OPENMP=0: the build
 * leaves CRPFB_OPENMP undefined), a 64-lane padding. */
#ifndef CRPFB_TESTS_CONFIG_HOST_NO_OPENMP_H
#define CRPFB_TESTS_CONFIG_HOST_NO_OPENMP_H
#define CRPFB_MAX_THREADS 1
#define CRPFB_LANES 64
#define CRPFB_CHUNK 128
#endif
