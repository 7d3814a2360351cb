/*
 * symcheck_main.c - the smallest image that links the whole library
 * (--whole-archive): every symbol the library needs is resolved from newlib,
 * libm and libgcc, so the image's symbol table shows whether anything pulls
 * in the heap, stdio or process exit. Checked by symcheck.sh.
 */
int main(void);
int main(void) { return 0; }
