/* host_minimal.h - the host library with every optional feature left out
 * (CRPFB_WITH_* 0): only the paper's exact bank. make configs runs
 * test_features on it (the other unit tests use the features). */
#ifndef CRPFB_TESTS_CONFIG_HOST_MINIMAL_H
#define CRPFB_TESTS_CONFIG_HOST_MINIMAL_H
#define CRPFB_WITH_GRID 0
#define CRPFB_WITH_CRPF 0
#define CRPFB_WITH_FB_CRPF 0
#define CRPFB_WITH_CHAIN 0
#define CRPFB_WITH_FOLLOWUP 0
#define CRPFB_WITH_FRONT_END 0
#define CRPFB_WITH_WHITEN 0
#endif
