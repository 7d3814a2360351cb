/* m4_grid_small.h - the default firmware build with the grid evaluation in
 * little memory (CRPFB_GRID_SMALL: sim2's grid workspace within 32 KiB);
 * nothing else differs. make footprint measures it beside the default
 * build's grid (m4.sim2.grid.small.*); the host golden generator is built
 * with it too, so the vectors are the same variant's. */
#ifndef CRPFB_TESTS_CONFIG_M4_GRID_SMALL_H
#define CRPFB_TESTS_CONFIG_M4_GRID_SMALL_H
#define CRPFB_GRID_SMALL 1
#endif
