/* fuzz.h - the entry points every fuzz target defines (tests/fuzz/fuzz_*.c).
 *
 * Each target is one LLVMFuzzerTestOneInput. Built with clang -fsanitize=fuzzer (make fuzz),
 * libFuzzer drives it; built with any compiler and tests/fuzz/replay.c (make test, make asan),
 * the same function is called once on each file of the target's corpus, tests/fuzz/corpus/NAME/.
 * A target reports a broken property (not a mere rejection) by calling fuzz_fail, which aborts:
 * libFuzzer keeps the input as a crash, the replay names the file.
 */
#ifndef WT_FUZZ_H
#define WT_FUZZ_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <wt/wt.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Optional one-time set-up (libFuzzer calls it before the first input; so does the replay). */
int LLVMFuzzerInitialize(int *argc, char ***argv);

#define fuzz_fail(...)                                                                                   \
    do {                                                                                                 \
        fprintf(stderr, "fuzz property broken (%s:%d): ", __FILE__, __LINE__);                           \
        fprintf(stderr, __VA_ARGS__);                                                                    \
        fputc('\n', stderr);                                                                             \
        abort();                                                                                         \
    } while (0)

/* The resolved case of an accepted case must parse again to the same canonical text (the
 * server stores that text and hashes it for idempotency). */
static inline void fuzz_check_round_trip(const wt_case *c)
{
    char *canon = wt_case_canonical(c);
    if (!canon) fuzz_fail("no canonical text for an accepted case");
    wt_case *c2;
    wt_error e2 = {0};
    if (wt_case_parse(canon, strlen(canon), &c2, &e2) != WT_OK)
        fuzz_fail("the resolved case does not parse: %s at %s\n%s", e2.message, e2.path, canon);
    char *canon2 = wt_case_canonical(c2);
    if (!canon2 || strcmp(canon, canon2) != 0)
        fuzz_fail("the resolved case resolves to other text:\n%s\n%s", canon, canon2 ? canon2 : "(none)");
    free(canon2);
    wt_case_free(c2);
    free(canon);
}

typedef struct fuzz_budget {
    struct timespec start;
    double seconds;
    atomic_int cancel;
} fuzz_budget;

static inline void fuzz_budget_check(void *user, double percent, const char *stage)
{
    fuzz_budget *b = user;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if ((double)(now.tv_sec - b->start.tv_sec) + 1e-9 * (double)(now.tv_nsec - b->start.tv_nsec) > b->seconds)
        atomic_store(&b->cancel, 1);
}

/* Solves c, cancelled (through the progress reports) once it has run for seconds, so that a
 * mutated resolution does not stall the fuzzer. WT_OK with *r, or the failure. */
static inline wt_status fuzz_run_bounded(const wt_case *c, double seconds, wt_result **r)
{
    fuzz_budget b = {.seconds = seconds};
    clock_gettime(CLOCK_MONOTONIC, &b.start);
    atomic_init(&b.cancel, 0);
    wt_progress pg;
    wt_progress_init(&pg);
    pg.report = fuzz_budget_check;
    pg.user = &b;
    pg.cancel = &b.cancel;
    return wt_run(c, r, &pg);
}

/* The time budget of a solve: the environment's WT_FUZZ_RUN_S, else dflt seconds (0: none). */
static inline double fuzz_run_seconds(double dflt)
{
    const char *b = getenv("WT_FUZZ_RUN_S");
    return b ? atof(b) : dflt;
}

#endif
