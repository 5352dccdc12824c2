/* body_surface.c - the body section's "surface": a triangulation of the projectile in its body
 * frame (wt__body_tessellate, 24 segments round; a mesh projectile's own triangles), which the
 * trajectory's time series (trajectory.tar) moves along the path, so that the export needs the
 * result document alone. null for the zero-thickness disc, which has no volume to draw.
 */
#include "report.h"
#include "body.h"

#include <wt/mesh.h>

json_t *wt__body_surface_json(const wt_body *b)
{
    wt_mesh *m = NULL;
    if (wt__body_tessellate(b, 24, &m) != WT_OK || !m) return json_null();
    json_t *v = json_array(), *t = json_array();
    for (size_t i = 0; i < m->n_vertices; i++)
        json_array_append_new(v, json_pack("[o,o,o]", wt__json_number(m->vertices[i][0]), wt__json_number(m->vertices[i][1]),
                                           wt__json_number(m->vertices[i][2])));
    for (size_t i = 0; i < m->n_triangles; i++)
        json_array_append_new(t, json_pack("[I,I,I]", (json_int_t)m->triangles[i][0], (json_int_t)m->triangles[i][1],
                                           (json_int_t)m->triangles[i][2]));
    wt_mesh_free(m);
    return json_pack("{s:o,s:o}", "vertices_m", v, "triangles", t);
}
