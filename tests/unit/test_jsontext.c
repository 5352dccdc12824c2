/* test_jsontext.c - the one number formatter (include/wt/jsontext.h): the shortest text that
 * reads back to the same double, in Jansson's layout; the fixed precisions byte for byte
 * Jansson's; the indented JSON text byte for byte json_dumps(JSON_INDENT(2)) when the reals
 * are printed alike; and the CSV export writing the same text as the JSON. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include <wt/wt.h>

static uint64_t rng = 0x2545F4914F6CDD1Du;
static uint64_t next_u64(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

/* The shortest %.Pg (P = 1..17) that reads back, in Jansson's layout via json_dumps. */
static void reference_shortest(double x, char out[40])
{
    for (int P = 15; P <= 17; P++) {
        char t[40];
        snprintf(t, sizeof t, "%.*g", P, x);
        if (strtod(t, NULL) == x || P == 17) {
            json_t *r = json_real(x);
            char *j = json_dumps(r, JSON_ENCODE_ANY | JSON_COMPACT | JSON_REAL_PRECISION(P));
            snprintf(out, 40, "%s", j ? j : "?");
            free(j);
            json_decref(r);
            return;
        }
    }
}

static int compare(double x, int *shown)
{
    char mine[32], ref[40];
    int n = wt_real_text(x, WT_REAL_SHORTEST, mine);
    reference_shortest(x, ref);
    int bad = n < 0 || (size_t)n != strlen(mine) || strcmp(mine, ref) != 0 || strtod(mine, NULL) != x;
    if (bad && (*shown)++ < 5) printf("# %.17g: %s, want %s\n", x, mine, ref);
    return bad;
}

int main(void)
{
    char t[32];
    wt_real_text(0.16407021004411068, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "0.16407021004411068"), "a value that needs 17 digits keeps them (%s)", t);
    wt_real_text(0.1, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "0.1"), "0.1 is written 0.1 (%s)", t);
    wt_real_text(0.1 + 0.2, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "0.30000000000000004"), "0.1 + 0.2 is written with the digits that tell it from 0.3 (%s)", t);
    wt_real_text(0.1220709432, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "0.1220709432"), "a 10-digit value keeps 10 digits (%s)", t);
    wt_real_text(2.0, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "2.0"), "an integral real keeps its .0 (%s)", t);
    wt_real_text(1e-5, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "1e-5"), "1e-5: no leading zero in the exponent (%s)", t);
    wt_real_text(-2.5e21, WT_REAL_SHORTEST, t);
    CHECK(!strcmp(t, "-2.5e21"), "-2.5e21: no '+' in the exponent (%s)", t);
    CHECK_STATUS(wt_real_text(NAN, WT_REAL_SHORTEST, t), -1, "NaN is refused");
    CHECK(!strcmp(t, "null"), "  ... and written null");
    wt_real_text(0.16407021004411068, 12, t);
    CHECK(!strcmp(t, "0.164070210044"), "a fixed precision is still available (%s)", t);

    int bad = 0, shown = 0;
    for (int i = 0; i < 300000; i++) {
        double x;
        uint64_t u = next_u64();
        memcpy(&x, &u, sizeof x);
        if (isfinite(x)) bad += compare(x, &shown);
    }
    CHECK_STATUS(bad, 0, "random bit patterns: the shortest %%.Pg that reads back, Jansson's layout");
    bad = 0;
    for (int i = 0; i < 200000; i++) { /* decimal-looking values: few digits, any scale */
        double m = (double)(next_u64() % 100000000), x = m * pow(10.0, (double)((int)(next_u64() % 60) - 40));
        bad += compare(x, &shown) + compare(-x / 3.0, &shown);
    }
    for (int k = -320; k <= 308; k++) bad += compare(pow(10.0, k), &shown) + compare(nextafter(pow(10.0, k), 0), &shown);
    bad += compare(5e-324, &shown) + compare(1.7976931348623157e308, &shown) + compare(9007199254740993.0, &shown);
    CHECK_STATUS(bad, 0, "decimal-looking values, powers of ten and their neighbours, extremes");

    /* the indented layout is Jansson's */
    json_t *doc = json_pack("{s:[f,f,i],s:{},s:[],s:{s:s,s:n,s:b},s:f}", "a", 0.5, 1e-3, 7, "e", "l", "o", "k", "v\"\n",
                            "z", "t", 1, "x", 2.25);
    char *mine = wt_json_text(doc, WT_JSON_INDENT(2), 17, NULL);
    char *ref = json_dumps(doc, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
    CHECK(mine && ref && !strcmp(mine, ref), "WT_JSON_INDENT(2) is Jansson's JSON_INDENT(2) layout");
    if (mine && ref && strcmp(mine, ref)) printf("# mine:\n%s\n# jansson:\n%s\n", mine, ref);
    free(mine);
    free(ref);
    mine = wt_json_text(doc, WT_JSON_SORT, 15, NULL);
    ref = json_dumps(doc, JSON_COMPACT | JSON_SORT_KEYS | JSON_REAL_PRECISION(15));
    CHECK(mine && ref && !strcmp(mine, ref), "compact and sorted at 15 digits: json_dumps()'s bytes");
    free(mine);
    free(ref);
    json_decref(doc);

    /* the CSV export writes a real as the JSON does */
    json_t *res = json_pack("{s:{s:[f,f],s:[f,f],s:f}}", "penetration", "t_s", 0.0, 0.16407021004411068, "depth_m",
                            0.1220709432, 1e-5, "depth_m_scalar", 0.1 + 0.2);
    char *csv;
    size_t len;
    wt_error err = {0};
    wt_status s = wt_report_export(res, "penetration", WT_FMT_CSV, &csv, &len, &err);
    CHECK(s == WT_OK && strstr(csv, "0.16407021004411068") &&
              strstr(csv, "0.1220709432") && strstr(csv, "1e-5") && strstr(csv, "0.30000000000000004"),
          "CSV cells are the JSON's numbers");
    if (s == WT_OK) printf("# %s", csv);
    free(csv);
    json_decref(res);
    return check_done();
}
