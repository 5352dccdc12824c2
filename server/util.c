/* util.c - clocks, SHA-256 (GNU Nettle), RFC 3339 formatting, byte buffers and JSON text for
 * the wtd modules. No seed equations: this is plumbing for the service. */
#include "util.h"

#include <nettle/sha2.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>

#include "jsonout.h"
#include <time.h>

int64_t wtd_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

double wtd_mono_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double wtd_thread_cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void wtd_thread_name(const char *name)
{
    char n[16];
    snprintf(n, sizeof n, "%s", name);
    prctl(PR_SET_NAME, n, 0, 0, 0);
}

void wtd_sha256_hex(char out[WTD_SHA256_HEX], size_t n, const void *const *data, const size_t *len)
{
    struct sha256_ctx ctx;
    uint8_t d[SHA256_DIGEST_SIZE];
    static const char hex[] = "0123456789abcdef";
    sha256_init(&ctx);
    for (size_t i = 0; i < n; i++) sha256_update(&ctx, len[i], data[i]);
    sha256_digest(&ctx, sizeof d, d);
    for (size_t i = 0; i < sizeof d; i++) {
        out[2 * i] = hex[d[i] >> 4];
        out[2 * i + 1] = hex[d[i] & 15];
    }
    out[2 * sizeof d] = '\0';
}

void wtd_rfc3339(int64_t ms, char out[32])
{
    if (ms <= 0) {
        out[0] = '\0';
        return;
    }
    /* the civil date of the UTC day by counting years and months from 1970: gmtime_r takes
     * the time zone lock of glibc, and every status answer formats up to four times */
    static const int mdays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    int64_t secs = ms / 1000, days = secs / 86400;
    int sod = (int)(secs % 86400);
    int y = 1970;
    for (;;) {
        int leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
        if (days < 365 + leap) break;
        days -= 365 + leap;
        y++;
    }
    int leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0, mo = 0;
    while (days >= mdays[mo] + (mo == 1 && leap)) days -= mdays[mo] + (mo == 1 && leap), mo++;
    char t[64];
    snprintf(t, sizeof t, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", y % 10000, mo + 1, (int)days + 1, sod / 3600,
             sod / 60 % 60, sod % 60, (int)(ms % 1000));
    memcpy(out, t, 25); /* 24 characters and the NUL */
}

int wtd_buf_add(wtd_buf *b, const void *p, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        while (cap < b->len + n + 1) cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) return -1;
        b->data = d;
        b->cap = cap;
    }
    if (n) memcpy(b->data + b->len, p, n);
    b->len += n;
    b->data[b->len] = '\0';
    return 0;
}

int wtd_buf_printf(wtd_buf *b, const char *fmt, ...)
{
    char tmp[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0) return -1;
    if ((size_t)n < sizeof tmp) return wtd_buf_add(b, tmp, (size_t)n);
    char *big = malloc((size_t)n + 1);
    if (!big) return -1;
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    int rc = wtd_buf_add(b, big, (size_t)n);
    free(big);
    return rc;
}

void wtd_buf_free(wtd_buf *b)
{
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
}

char *wtd_json_text(const json_t *v, int sort)
{
    return wtd_json_dump(v, sort ? WTD_JSON_SORT : 0, WTD_REAL_SHORTEST); /* bin/wt's numbers */
}

int64_t wtd_parse_id(const char *s, size_t len)
{
    if (len == 0 || len > 19 || s[0] == '0') return 0;
    int64_t v = 0;
    for (size_t i = 0; i < len; i++) {
        if (s[i] < '0' || s[i] > '9') return 0;
        int d = s[i] - '0';
        if (v > (INT64_MAX - d) / 10) return 0;
        v = v * 10 + d;
    }
    return v;
}
