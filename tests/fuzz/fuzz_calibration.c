/* fuzz_calibration.c - fuzz target of the calibration table reader: the CSV parser (wt_csv_parse)
 * and the fit of the retardation law to the table (wt_calib_table, `wt calibrate`,
 * POST /v1/calibrations).
 *
 * An input whose first line is "select: EXPR" fits with --select EXPR and the rest as the table;
 * any other input is the table alone. A rejected table must carry a message; an accepted one
 * must answer every cell lookup within its shape and find each header by its name (the first
 * column of that name); a fit that succeeds gives finite coefficients.
 */
#include <math.h>
#include <string.h>

#include <wt/wt.h>

#include "fuzz.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    wt_init();
    return 0;
}

static void check_table(const wt_csv *t)
{
    size_t rows = wt_csv_rows(t), cols = wt_csv_cols(t);
    for (size_t c = 0; c < cols; c++) {
        const char *h = wt_csv_header(t, c);
        if (!h) fuzz_fail("column %zu has no header", c);
        long f = wt_csv_find(t, h);
        if (f < 0 || (size_t)f > c || strcmp(wt_csv_header(t, (size_t)f), h) != 0)
            fuzz_fail("header '%s' of column %zu is found at %ld", h, c, f);
    }
    for (size_t r = 0; r < rows; r++)
        for (size_t c = 0; c < cols; c++)
            if (!wt_csv_cell(t, r, c)) fuzz_fail("cell %zu,%zu is NULL", r, c);
}

static void check_fit(json_t *out)
{
    static const char *const keys[] = {"alpha_mps2", "beta_per_s", "gamma_per_m", NULL};
    for (int i = 0; keys[i]; i++) {
        json_t *v = json_object_get(out, keys[i]);
        if (!json_is_number(v) || !isfinite(json_number_value(v))) fuzz_fail("a successful fit has no finite %s", keys[i]);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *text = (const char *)data;
    char *select = NULL;
    if (size >= 8 && memcmp(text, "select: ", 8) == 0) {
        const char *eol = memchr(text, '\n', size);
        size_t l = eol ? (size_t)(eol - text) - 8 : size - 8;
        select = strndup(text + 8, l);
        size_t skip = 8 + l + (eol ? 1 : 0);
        text += skip;
        size -= skip;
    }
    wt_csv *t = NULL;
    wt_error err = {0};
    if (wt_csv_parse(text, size, &t, &err) != WT_OK) {
        if (t || !err.message[0]) fuzz_fail("a refused table without a message (or with a table)");
        free(select);
        return 0;
    }
    check_table(t);
    json_t *out = NULL;
    wt_status s = wt_calib_table(t, select, &out, &err);
    if (s == WT_OK) check_fit(out);
    else if (!err.message[0]) fuzz_fail("a refused fit without a message");
    json_decref(out);
    wt_csv_free(t);
    free(select);
    return 0;
}
