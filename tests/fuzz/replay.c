/* replay.c - the corpus replay of a fuzz target, for compilers without libFuzzer (make test,
 * make asan): calls the target's LLVMFuzzerTestOneInput once on each file named or found in
 * each directory named, in name order, and prints a TAP line per file.
 *
 *   fuzz_NAME DIR|FILE...
 * A broken property aborts (fuzz_fail) and a sanitizer stops the program, so the file being
 * replayed is announced on stderr before each call: the log names the input that failed.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz.h"

/* LLVMFuzzerInitialize is optional: a weak reference is NULL when the target has none. */
#pragma weak LLVMFuzzerInitialize

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int replay_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        printf("not ok - %s cannot be read\n", path);
        return 1;
    }
    size_t cap = 4096, n = 0, got;
    uint8_t *buf = malloc(cap);
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            uint8_t *b = realloc(buf, cap *= 2);
            if (!b) free(buf);
            buf = b;
        }
    }
    fclose(f);
    if (!buf) {
        printf("not ok - %s: out of memory\n", path);
        return 1;
    }
    fprintf(stderr, "replaying %s (%zu bytes)\n", path, n);
    /* an exact-size copy, so that the sanitizers see a read past the input's end */
    uint8_t *exact = malloc(n ? n : 1);
    if (n) memcpy(exact, buf, n);
    free(buf);
    LLVMFuzzerTestOneInput(exact, n);
    free(exact);
    printf("ok - %s\n", path);
    return 0;
}

static int replay_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        printf("not ok - %s cannot be opened\n", dir);
        return 1;
    }
    char **names = NULL;
    size_t nn = 0;
    struct dirent *de;
    while ((de = readdir(d))) {
        if (de->d_name[0] == '.') continue;
        char **t = realloc(names, (nn + 1) * sizeof *names);
        if (!t) break;
        names = t;
        size_t l = strlen(dir) + strlen(de->d_name) + 2;
        if (!(names[nn] = malloc(l))) break;
        snprintf(names[nn++], l, "%s/%s", dir, de->d_name);
    }
    closedir(d);
    qsort(names, nn, sizeof *names, by_name);
    int failed = 0;
    if (nn == 0) {
        printf("not ok - %s holds no corpus file\n", dir);
        failed = 1;
    }
    for (size_t i = 0; i < nn; i++) {
        failed += replay_file(names[i]);
        free(names[i]);
    }
    free(names);
    return failed;
}

int main(int argc, char **argv)
{
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    int failed = 0;
    for (int i = 1; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode))
            failed += replay_dir(argv[i]);
        else
            failed += replay_file(argv[i]);
    }
    return failed ? 1 : 0;
}
