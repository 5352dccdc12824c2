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

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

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

#endif
