/* host_double.h - real type double (the reference-precision build). */
#ifndef CRPFB_TESTS_CONFIG_HOST_DOUBLE_H
#define CRPFB_TESTS_CONFIG_HOST_DOUBLE_H
#define CRPFB_DOUBLE
#endif
