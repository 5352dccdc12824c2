/* mesh_parse.h - reading a projectile's triangulated surface from a case document.
 *
 * The case gives the mesh inline (the server never turns request data into a file path; the
 * CLI reads a file and passes its bytes the same way), as either
 *
 *     "mesh": {"stl_base64": "<base64 (RFC 4648) of a binary or ASCII STL>", "unit": "mm"}
 *     "mesh": {"vertices": [[x, y, z], ...], "triangles": [[i, j, k], ...], "unit": "mm"}
 *
 * unit is a length unit for the coordinates (default "m"; STL carries none); triangle indices
 * are 0-based and list each triangle counter-clockwise seen from outside. The mesh is welded
 * and checked as mesh.h says. The resolved form is always the second one, in metres:
 * {"vertices": [...], "triangles": [...], "unit": "m"}, so an STL and its vertex arrays resolve
 * (and hash) alike.
 */
#ifndef WT_MESH_PARSE_H
#define WT_MESH_PARSE_H

#include <jansson.h>

#include <wt/base64.h>
#include <wt/mesh.h>

#include "parse.h"

/* Reads member key of obj (the parser's current path is obj's). *out is a new mesh owned by the
 * caller (wt_mesh_free), NULL on error; the resolved form is stored in res[key] (res may be
 * NULL). Errors: WT_EINVAL / WT_EPARSE / WT_ETOOBIG / WT_EUNIT with the field's JSON pointer. */
wt_status wt__mesh_parse(wt_parser *p, json_t *obj, const char *key, wt_mesh **out, json_t *res);

#endif
