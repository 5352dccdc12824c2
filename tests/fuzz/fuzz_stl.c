/* fuzz_stl.c - fuzz target of the STL reader (wt_mesh_from_stl, binary and ASCII).
 *
 * Each input is read as an STL document in millimetres. A rejection must carry a message. An
 * accepted mesh must pass wt_mesh_check again, give finite mass properties, and survive the
 * writers: its ASCII STL (17 significant digits, exact) reads back to the same vertex and
 * triangle counts and volume; its binary STL (single precision) is read back without a crash.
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

static double volume(const wt_mesh *m)
{
    double v, first[3], second[3][3];
    wt_mesh_volume_moments(m, NULL, &v, first, second);
    return v;
}

static void round_trip(const wt_mesh *m)
{
    for (int binary = 0; binary <= 1; binary++) {
        char *buf = NULL;
        size_t len = 0;
        if (wt_mesh_to_stl(m, binary, &buf, &len) != WT_OK) fuzz_fail("a checked mesh cannot be written (binary %d)", binary);
        wt_mesh *back = NULL;
        wt_error err = {0};
        wt_status s = wt_mesh_from_stl(buf, len, 1.0, &back, &err);
        if (!binary) {
            if (s != WT_OK) fuzz_fail("the ASCII STL written from a checked mesh is refused: %s", err.message);
            if (back->n_triangles != m->n_triangles || back->n_vertices != m->n_vertices)
                fuzz_fail("ASCII round trip: %zu/%zu vertices/triangles became %zu/%zu", m->n_vertices,
                          m->n_triangles, back->n_vertices, back->n_triangles);
            double v0 = volume(m), v1 = volume(back);
            if (fabs(v1 - v0) > 1e-9 * fabs(v0)) fuzz_fail("ASCII round trip: volume %.17g became %.17g", v0, v1);
        }
        wt_mesh_free(back);
        free(buf);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wt_mesh *m = NULL;
    wt_error err = {0};
    if (wt_mesh_from_stl(data, size, 1e-3, &m, &err) != WT_OK) {
        if (m) fuzz_fail("a refused STL left a mesh");
        if (!err.message[0]) fuzz_fail("a refused STL without a message");
        return 0;
    }
    if (wt_mesh_check(m, &err) != WT_OK) fuzz_fail("an accepted mesh fails its check: %s", err.message);
    wt_mesh_properties p;
    if (wt_mesh_properties_of(m, &p, &err) == WT_OK) {
        if (!(p.volume > 0) || !isfinite(p.area) || !isfinite(p.presented_diameter))
            fuzz_fail("mass properties: volume %g, area %g, presented diameter %g", p.volume, p.area,
                      p.presented_diameter);
    }
    wt_mesh *copy = wt_mesh_copy(m);
    wt_mesh_free(copy);
    round_trip(m);
    wt_mesh_free(m);
    return 0;
}
