/* semihost.c - semihosting and board services for the mps2-an386 test images. */
#include "semihost.h"

#include <stdarg.h>

enum {
    SYS_OPEN = 0x01,
    SYS_CLOSE = 0x02,
    SYS_WRITEC = 0x03,
    SYS_WRITE0 = 0x04,
    SYS_WRITE = 0x05,
    SYS_READ = 0x06,
    SYS_FLEN = 0x0C,
    SYS_EXIT = 0x18,
    SYS_EXIT_EXTENDED = 0x20
};

#define ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define ADP_STOPPED_RUNTIME_ERROR 0x20023u

uintptr_t sh_call(uint32_t op, const void *arg)
{
    register uintptr_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static size_t cstrlen(const char *s)
{
    size_t n = 0;
    while (s[n] != '\0') n++;
    return n;
}

void sh_write0(const char *s) { (void)sh_call(SYS_WRITE0, s); }

static int console_fd = -2;

void sh_write(const char *s, size_t n)
{
    /* ":tt" opened for writing is the host's stdout */
    if (console_fd == -2) console_fd = sh_open(":tt", "w");
    if (console_fd < 0) {
        /* no console handle: fall back to one character at a time */
        size_t i;
        for (i = 0; i < n; i++) (void)sh_call(SYS_WRITEC, &s[i]);
        return;
    }
    (void)sh_writef(console_fd, s, n);
}

int sh_open(const char *path, const char *mode)
{
    /* fopen mode -> semihosting mode number */
    static const char *const modes[] = {"r", "rb", "r+", "r+b", "w", "wb", "w+", "w+b",
                                        "a", "ab", "a+", "a+b"};
    uintptr_t blk[3];
    uint32_t i;
    for (i = 0; i < 12; i++) {
        const char *a = modes[i], *b = mode;
        while (*a != '\0' && *a == *b) { a++; b++; }
        if (*a == '\0' && *b == '\0') break;
    }
    if (i == 12) return -1;
    blk[0] = (uintptr_t)path;
    blk[1] = i;
    blk[2] = cstrlen(path);
    return (int)sh_call(SYS_OPEN, blk);
}

int sh_close(int fd)
{
    uintptr_t blk[1];
    blk[0] = (uintptr_t)fd;
    return (int)sh_call(SYS_CLOSE, blk);
}

long sh_flen(int fd)
{
    uintptr_t blk[1];
    blk[0] = (uintptr_t)fd;
    return (long)sh_call(SYS_FLEN, blk);
}

size_t sh_read(int fd, void *buf, size_t n)
{
    uintptr_t blk[3];
    blk[0] = (uintptr_t)fd;
    blk[1] = (uintptr_t)buf;
    blk[2] = n;
    return (size_t)sh_call(SYS_READ, blk);
}

size_t sh_writef(int fd, const void *buf, size_t n)
{
    uintptr_t blk[3];
    blk[0] = (uintptr_t)fd;
    blk[1] = (uintptr_t)buf;
    blk[2] = n;
    return (size_t)sh_call(SYS_WRITE, blk);
}

void m4_exit(int status)
{
    uintptr_t blk[2];
    blk[0] = ADP_STOPPED_APPLICATION_EXIT;
    blk[1] = (uintptr_t)(uint32_t)status;
    (void)sh_call(SYS_EXIT_EXTENDED, blk);
    /* A host without the extension: plain exit, success or failure only. */
    (void)sh_call(SYS_EXIT, (const void *)(uintptr_t)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                                                   : ADP_STOPPED_RUNTIME_ERROR));
    for (;;) {
    }
}

void m4_fault(uint32_t ipsr)
{
    m4_printf("FATAL: exception %u (IPSR)\n", (unsigned)ipsr);
    m4_exit(3);
}

/* ---- minimal formatter ---------------------------------------------------- */

typedef struct outbuf {
    char buf[128];
    size_t n;
} outbuf;

static void ob_flush(outbuf *o)
{
    if (o->n > 0) sh_write(o->buf, o->n);
    o->n = 0;
}

static void ob_put(outbuf *o, char c)
{
    if (o->n == sizeof o->buf) ob_flush(o);
    o->buf[o->n++] = c;
}

static void ob_puts(outbuf *o, const char *s)
{
    while (*s != '\0') ob_put(o, *s++);
}

static void ob_uint(outbuf *o, unsigned long long v, unsigned base, int width, char pad)
{
    char tmp[24];
    int n = 0;
    do {
        unsigned d = (unsigned)(v % base);
        tmp[n++] = (char)(d < 10 ? '0' + d : 'a' + d - 10);
        v /= base;
    } while (v != 0 && n < (int)sizeof tmp);
    while (width-- > n) ob_put(o, pad);
    while (n > 0) ob_put(o, tmp[--n]);
}

static void ob_double(outbuf *o, double x, int prec, char conv)
{
    int e = 0, i;
    double m;
    if (x != x) { ob_puts(o, "nan"); return; }
    if (x < 0 || (x == 0 && 1.0 / x < 0)) { ob_put(o, '-'); x = -x; }
    if (x > 1.7976931348623157e308) { ob_puts(o, "inf"); return; }
    if (prec < 0) prec = 6;
    if (prec > 17) prec = 17;
    if (conv == 'f') {
        unsigned long long ip;
        double frac;
        if (x >= 1e19) { conv = 'e'; }
        else {
            double r = 0.5;
            for (i = 0; i < prec; i++) r /= 10.0;
            x += r;
            ip = (unsigned long long)x;
            frac = x - (double)ip;
            ob_uint(o, ip, 10, 0, ' ');
            if (prec > 0) ob_put(o, '.');
            for (i = 0; i < prec; i++) {
                int d;
                frac *= 10.0;
                d = (int)frac;
                if (d > 9) d = 9;
                ob_put(o, (char)('0' + d));
                frac -= d;
            }
            return;
        }
    }
    /* scientific with prec significant digits after the first ('e') or
     * prec significant digits in all ('g', printed in e-form) */
    if (conv == 'g') prec = prec > 0 ? prec - 1 : 0;
    m = x;
    if (m != 0) {
        while (m >= 10.0) { m /= 10.0; e++; }
        while (m < 1.0) { m *= 10.0; e--; }
        {
            double r = 0.5;
            for (i = 0; i < prec; i++) r /= 10.0;
            m += r;
            if (m >= 10.0) { m /= 10.0; e++; }
        }
    }
    for (i = 0; i <= prec; i++) {
        int d = (int)m;
        if (d > 9) d = 9;
        ob_put(o, (char)('0' + d));
        if (i == 0 && prec > 0) ob_put(o, '.');
        m = (m - d) * 10.0;
    }
    ob_put(o, 'e');
    ob_put(o, e < 0 ? '-' : '+');
    ob_uint(o, (unsigned long long)(e < 0 ? -e : e), 10, 2, '0');
}

void m4_printf(const char *fmt, ...)
{
    outbuf o;
    va_list ap;
    o.n = 0;
    va_start(ap, fmt);
    while (*fmt != '\0') {
        int lng = 0, zsz = 0, prec = -1, width = 0, left = 0;
        char pad = ' ';
        if (*fmt != '%') { ob_put(&o, *fmt++); continue; }
        fmt++;
        if (*fmt == '-') { left = 1; fmt++; }
        if (*fmt == '0') { pad = '0'; fmt++; }
        while (*fmt >= '0' && *fmt <= '9') width = width * 10 + (*fmt++ - '0');
        if (*fmt == '.') {
            prec = 0;
            fmt++;
            while (*fmt >= '0' && *fmt <= '9') prec = prec * 10 + (*fmt++ - '0');
        }
        while (*fmt == 'l') { lng++; fmt++; }
        if (*fmt == 'z') { zsz = 1; fmt++; }
        switch (*fmt) {
        case 's': {
            const char *s = va_arg(ap, const char *);
            int len;
            if (s == NULL) s = "(null)";
            len = (int)cstrlen(s);
            if (!left) while (width-- > len) ob_put(&o, ' ');
            ob_puts(&o, s);
            if (left) while (width-- > len) ob_put(&o, ' ');
            break;
        }
        case 'c': ob_put(&o, (char)va_arg(ap, int)); break;
        case 'd': case 'i': {
            long long v = lng >= 2 ? va_arg(ap, long long) : lng == 1 ? va_arg(ap, long) : va_arg(ap, int);
            if (v < 0) { ob_put(&o, '-'); v = -v; }
            ob_uint(&o, (unsigned long long)v, 10, width, pad);
            break;
        }
        case 'u': case 'x': {
            unsigned long long v = zsz ? va_arg(ap, size_t)
                                   : lng >= 2 ? va_arg(ap, unsigned long long)
                                   : lng == 1 ? va_arg(ap, unsigned long) : va_arg(ap, unsigned);
            ob_uint(&o, v, *fmt == 'x' ? 16u : 10u, width, pad);
            break;
        }
        case 'e': case 'f': case 'g': ob_double(&o, va_arg(ap, double), prec, *fmt); break;
        case '%': ob_put(&o, '%'); break;
        case '\0': fmt--; break;
        default: ob_put(&o, '%'); ob_put(&o, *fmt); break;
        }
        fmt++;
    }
    va_end(ap);
    ob_flush(&o);
}

/* ---- timer 0 as instruction counter ------------------------------------- */

static uint32_t timer_start_value;

#ifdef CRPFB_PORT_SYSTICK
/* Boards without mps2-an386's CMSDK timer (mps3-an547): the core's SysTick,
 * a 24-bit down counter on the processor clock (no interrupt); a
 * measurement must stay under 2^24 ticks. */
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

void m4_timer_start(void)
{
    SYST_CSR = 0;
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0; /* any write reloads */
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
    timer_start_value = SYST_CVR;
}

uint32_t m4_timer_ticks(void) { return (timer_start_value - SYST_CVR) & 0xFFFFFFu; }
#else
#define TIMER0_CTRL (*(volatile uint32_t *)0x40000000u)
#define TIMER0_VALUE (*(volatile uint32_t *)0x40000004u)
#define TIMER0_RELOAD (*(volatile uint32_t *)0x40000008u)

void m4_timer_start(void)
{
    TIMER0_CTRL = 0;
    TIMER0_RELOAD = 0xFFFFFFFFu;
    TIMER0_VALUE = 0xFFFFFFFFu;
    TIMER0_CTRL = 1u; /* enable, SYSCLK, no interrupt */
    timer_start_value = TIMER0_VALUE;
}

uint32_t m4_timer_ticks(void) { return timer_start_value - TIMER0_VALUE; }
#endif

double m4_timer_calibrate(void)
{
    /* 1 + 2 * n instructions between the two timer reads (plus the reads) */
    const uint32_t n = 1000000u;
    uint32_t t;
    m4_timer_start();
    __asm__ volatile("mov r0, %0\n"
                     "1: subs r0, r0, #1\n"
                     "bne 1b\n"
                     :
                     : "r"(n)
                     : "r0", "cc");
    t = m4_timer_ticks();
    return t != 0 ? (2.0 * (double)n + 1.0) / (double)t : 0.0;
}

/* ---- stack high-water mark ------------------------------------------------ */

extern uint32_t __stack_limit[];
extern uint32_t __stack_top[];

size_t m4_stack_used(void)
{
    const uint32_t *p = __stack_limit;
    while (p < __stack_top && *p == 0xDEADBEEFu) p++;
    return (size_t)((const char *)__stack_top - (const char *)p);
}

void m4_stack_repaint(void)
{
    uint32_t *p = __stack_limit;
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    sp -= 16;
    while (p < sp) *p++ = 0xDEADBEEFu;
}
