/*
 * heap.h - one binary max-heap for the statistics layer: heapsort (the GEV
 * fit's L-moments) and heap selection (the empirical threshold's fallback
 * when introselect runs out of budget). No recursion, O(n log n), in place.
 *
 * For element type T (macros: the fit sorts doubles, the thresholds select
 * crpfb_real), each defines static functions:
 *   CRPFB__HEAP_SIFT(prefix, T)    prefix_heap_sift(a, root, len): restore
 *                                  the max-heap below root
 *   CRPFB__HEAP_SORT(prefix, T)    prefix_heap_sort(a, n): ascending sort
 *   CRPFB__HEAP_SELECT(prefix, T)  prefix_heap_select(a, n, k): a[k] becomes
 *                                  the element of 0-based rank k, a[0 .. k)
 *                                  at most it
 * (the last two need the first).
 */
#ifndef CRPFB_HEAP_H
#define CRPFB_HEAP_H

#include <stddef.h>

#define CRPFB__HEAP_SIFT(prefix, T)                                                   \
    static void prefix##_heap_sift(T *a, size_t root, size_t len)                     \
    {                                                                                 \
        T v = a[root];                                                                \
        for (;;) {                                                                    \
            size_t c = 2 * root + 1;                                                  \
            if (c >= len) break;                                                      \
            if (c + 1 < len && a[c + 1] > a[c]) c++;                                  \
            if (!(a[c] > v)) break;                                                   \
            a[root] = a[c];                                                           \
            root = c;                                                                 \
        }                                                                             \
        a[root] = v;                                                                  \
    }

#define CRPFB__HEAP_SORT(prefix, T)                                                   \
    static void prefix##_heap_sort(T *a, size_t n)                                    \
    {                                                                                 \
        size_t i;                                                                     \
        if (n < 2) return;                                                            \
        for (i = n / 2; i-- > 0;) prefix##_heap_sift(a, i, n);                        \
        for (i = n - 1; i > 0; i--) {                                                 \
            T t = a[0];                                                               \
            a[0] = a[i];                                                              \
            a[i] = t;                                                                 \
            prefix##_heap_sift(a, 0, i);                                              \
        }                                                                             \
    }

/* a max-heap of the k + 1 smallest, scanning the rest; its top is the answer */
#define CRPFB__HEAP_SELECT(prefix, T)                                                 \
    static void prefix##_heap_select(T *a, size_t n, size_t k)                        \
    {                                                                                 \
        const size_t len = k + 1;                                                     \
        size_t i;                                                                     \
        T t;                                                                          \
        for (i = len / 2; i-- > 0;) prefix##_heap_sift(a, i, len);                    \
        for (i = len; i < n; i++) {                                                   \
            if (a[i] < a[0]) {                                                        \
                t = a[i];                                                             \
                a[i] = a[0];                                                          \
                a[0] = t;                                                             \
                prefix##_heap_sift(a, 0, len);                                        \
            }                                                                         \
        }                                                                             \
        t = a[0];                                                                     \
        a[0] = a[k];                                                                  \
        a[k] = t;                                                                     \
    }

#endif /* CRPFB_HEAP_H */
