/* fuzz_voxels.c - fuzz target of the voxel grid decoder: the CLI's reading of a header file and
 * its raw cells (wt_target_inline_files), the base64 decoding and the checks of the grid
 * (dimensions, spacing, origin, the value-to-material table, the cells against it), and the
 * target's lookups on an accepted grid.
 *
 * An input is HEADER, a NUL byte, then CELLS (no NUL: all of it is the header, no cells).
 * HEADER is the voxel header JSON, given to a fixed case as the file "voxels.json"; a header
 * naming a "data_file" reads CELLS from it, a header with neither "data" nor "data_file" gets
 * CELLS base64-encoded as its "data". An accepted case must resolve to canonical text that
 * parses to the same text, and is solved for at most WT_FUZZ_RUN_S seconds (default 0.2).
 */
#include <wt/base64.h>
#include <wt/wt.h>

#include "fuzz.h"

static const char *const base_case =
    "{\"projectile\": {\"diameter\": \"1 mm\"}, \"impact\": {\"velocity\": \"100 m/s\"}, \"target\": {\"voxels\": "
    "\"voxels.json\"}}";

static const char *hdr, *cells;
static size_t hdr_len, cells_len;
static double run_budget_s;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    wt_init();
    run_budget_s = fuzz_run_seconds(0.2);
    return 0;
}

/* The files of this input: the header by its name, anything else is the cells. */
static wt_status read_part(const char *path, size_t max, char **buf, size_t *len, wt_error *err)
{
    size_t pl = strlen(path);
    int is_hdr = pl >= 11 && strcmp(path + pl - 11, "voxels.json") == 0;
    const char *src = is_hdr ? hdr : cells;
    size_t n = is_hdr ? hdr_len : cells_len;
    if (n > max) return wt_error_set(err, WT_ETOOBIG, "", "%s is over %zu bytes", path, max);
    *buf = malloc(n + 1);
    if (!*buf) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    if (n) memcpy(*buf, src, n);
    (*buf)[n] = '\0';
    *len = n;
    return WT_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *nul = memchr(data, 0, size);
    hdr = (const char *)data;
    hdr_len = nul ? (size_t)(nul - data) : size;
    cells = nul ? (const char *)nul + 1 : "";
    cells_len = nul ? size - hdr_len - 1 : 0;

    json_t *doc = json_loads(base_case, 0, NULL);
    wt_error err = {0};
    wt_status s = wt_target_inline_files(doc, "fuzz/case.json", read_part, &err);
    if (s != WT_OK) {
        if (!err.message[0]) fuzz_fail("a refused voxel header without a message");
        json_decref(doc);
        return 0;
    }
    json_t *vox = json_object_get(json_object_get(doc, "target"), "voxels");
    if (json_is_object(vox) && !json_object_get(vox, "data") && !json_object_get(vox, "data_file")) {
        char *enc = wt_base64_encode(cells, cells_len);
        if (!enc) fuzz_fail("out of memory");
        json_object_set_new(vox, "data", json_string(enc));
        free(enc);
    }
    wt_case *c = NULL;
    s = wt_case_from_json(doc, &c, &err);
    json_decref(doc);
    if (s != WT_OK) {
        if (c) fuzz_fail("a refused voxel case left a case");
        if (!err.message[0] || !err.path[0]) fuzz_fail("a refused voxel case without a message or a field");
        return 0;
    }
    fuzz_check_round_trip(c);
    wt_result *r;
    if (run_budget_s > 0 && fuzz_run_bounded(c, run_budget_s, &r) == WT_OK) wt_result_free(r);
    wt_case_free(c);
    return 0;
}
