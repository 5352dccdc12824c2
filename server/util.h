/* util.h - small helpers shared by the wtd modules: clocks, SHA-256 in hex, RFC 3339 times,
 * growable byte buffers and JSON text. Nothing here keeps state. */
#ifndef WTD_UTIL_H
#define WTD_UTIL_H

#include <jansson.h>
#include <stddef.h>
#include <stdint.h>

/* Wall-clock time in milliseconds since the Unix epoch. */
int64_t wtd_now_ms(void);
/* Monotonic time in seconds (CLOCK_MONOTONIC), for durations and deadlines. */
double wtd_mono_s(void);
/* CPU seconds used by the calling thread. */
double wtd_thread_cpu_s(void);
/* Names the calling thread (at most 15 characters are kept), for top -H, perf and gdb. */
void wtd_thread_name(const char *name);

#define WTD_SHA256_HEX 65 /* 64 hex digits + NUL */
/* SHA-256 of the concatenation of n (data, len) parts, as 64 lower-case hex digits in out. */
void wtd_sha256_hex(char out[WTD_SHA256_HEX], size_t n, const void *const *data, const size_t *len);

/* "2026-12-14T20:19:01.123Z" for ms since the epoch (UTC); out holds >= 32 bytes.
 * ms <= 0 gives "" (no time). */
void wtd_rfc3339(int64_t ms, char out[32]);

/* Growable byte buffer; NUL-terminated at all times once anything was appended. */
typedef struct wtd_buf {
    char *data;
    size_t len, cap;
} wtd_buf;
/* Appends n bytes; returns 0, or -1 when allocation failed (buf unchanged). */
int wtd_buf_add(wtd_buf *b, const void *p, size_t n);
int wtd_buf_printf(wtd_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void wtd_buf_free(wtd_buf *b);

/* Compact JSON text of v (sorted keys when sort is nonzero, reals in the shortest form that reads back, as bin/wt prints them); caller
 * frees. NULL on failure. v is borrowed. */
char *wtd_json_text(const json_t *v, int sort);

/* Parses a decimal id ("1".."9223372036854775807", no sign, no leading zero); 0 if invalid. */
int64_t wtd_parse_id(const char *s, size_t len);

#endif
