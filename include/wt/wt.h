/* wt.h - the public API of libwt, the woundtract solver library (the umbrella header).
 *
 * A case (JSON, see schema/case.schema.json) is parsed and validated into a wt_case (case.h);
 * wt_run() solves it and returns a wt_result whose JSON document is what `wt run` prints and
 * what the server stores, and whose sections export to other formats (result.h). The material
 * library (materials.h), the retardation-law calibration (calibration.h, csv.h), projectile
 * meshes (mesh.h) and unit conversion (units.h) are the other parts the CLI and the server use.
 * The library does no I/O of its own and keeps no global state: any number of cases may be
 * solved at once on different threads, each with its own wt_progress (base.h).
 *
 * Naming: every name declared under include/wt/ is API and starts with `wt_` (types, functions)
 * or `WT_` (constants). Symbols libwt exports only for its own modules are declared in the
 * headers under solver/ and are not API: new ones and the helpers shared inside one stage take
 * the internal prefix `wt__` (two underscores, as libuv's `uv__`), e.g. wt__axi_combine; the
 * module-prefixed solver names older than that rule (wt_traj_..., wt_cavity_...) are internal
 * too unless a header here declares them. The CLI and the server are built with include/ alone
 * on their include path, so they cannot reach an internal header.
 */
#ifndef WT_H
#define WT_H

#include <wt/base.h>
#include <wt/calibration.h>
#include <wt/case.h>
#include <wt/csv.h>
#include <wt/jsontext.h>
#include <wt/materials.h>
#include <wt/mesh.h>
#include <wt/result.h>
#include <wt/units.h>

#define WT_VERSION "0.1.0"
/* The version of schema/result.schema.json the result follows (its key "schema_version"). */
#define WT_RESULT_SCHEMA_VERSION "1.0.0"

/* Call once at program start-up (turns the GSL abort handler off). Thread-safe to repeat. */
void wt_init(void);

const char *wt_version(void);
const char *wt_git_commit(void);
const char *wt_build_flags(void);

#endif
