/* crpfb_check.h - refuse bad combinations of build options at compile time. */
#ifndef CRPFB_CHECK_H
#define CRPFB_CHECK_H

#if CRPFB_MAX_THREADS < 1
#error "CRPFB_MAX_THREADS must be at least 1"
#endif
#if !defined(CRPFB_OPENMP) && CRPFB_MAX_THREADS != 1
#error "CRPFB_MAX_THREADS > 1 needs CRPFB_OPENMP"
#endif
#if CRPFB_LANES < 1 || CRPFB_LANES > 64
#error "CRPFB_LANES must be in 1..64"
#endif
#if CRPFB_CHUNK < CRPFB_LANES || (CRPFB_CHUNK % CRPFB_LANES) != 0
#error "CRPFB_CHUNK must be a positive multiple of CRPFB_LANES"
#endif
#if CRPFB_ANCHOR < 1 || CRPFB_ANCHOR > 64
#error "CRPFB_ANCHOR must be in 1..64"
#endif
#if CRPFB_ALIGN < 1 || (CRPFB_ALIGN & (CRPFB_ALIGN - 1)) != 0
#error "CRPFB_ALIGN must be a power of two"
#endif
#if defined(CRPFB_DOUBLE) && CRPFB_ALIGN < 8
#error "CRPFB_ALIGN must be at least 8 (sizeof(double)) with CRPFB_DOUBLE"
#endif
#if CRPFB_ALIGN < 4
#error "CRPFB_ALIGN must be at least 4 (sizeof(float), the workspace's arrays)"
#endif
#if CRPFB_ALIGN > CRPFB_SEGMENT_ALIGN
#error "CRPFB_ALIGN must not exceed CRPFB_SEGMENT_ALIGN"
#endif

#endif /* CRPFB_CHECK_H */
