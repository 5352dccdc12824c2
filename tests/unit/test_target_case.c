/* test_target_case.c - the target section of a case: every error path named by its JSON
 * pointer, the resolved values (SI, defaults, canonical forms, idempotent), the
 * overlap test of inclusions against closed-form distances, the CLI's file inlining, the
 * example cases, and the 1-DOF flight through the new targets against hand-built layers.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "check.h"
#include "target_case.h"
#include "traj1d.h"

#define SPHERE "\"projectile\": {\"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"}"
#define IMPACT "\"impact\": {\"velocity\": \"1170 ft/s\"}"

/* Parses a target section alone; returns the status and fills err. */
static wt_status parse_target(const char *json, wt_error *err, json_t **res_out)
{
    wt_error_clear(err);
    json_error_t je;
    json_t *sec = json_loads(json, 0, &je);
    if (!sec) {
        printf("# bad test JSON: %s: %s\n", json, je.text);
        return WT_EPARSE;
    }
    json_t *res = json_object();
    wt_parser p;
    wt__parser_init(&p, err);
    wt__parser_push(&p, "target");
    wt_target_spec spec;
    memset(&spec, 0, sizeof spec);
    wt_status s = wt__target_spec_parse(&p, sec, res, &spec);
    if (s == WT_OK) { /* what parses must build */
        wt_target *t = NULL;
        wt_error e2 = {0};
        if (wt__target_create(&spec, &t, &e2) != WT_OK) {
            printf("# parsed but did not build: %s\n", e2.message);
            s = WT_ESOLVER;
        }
        wt__target_free(t);
    }
    wt__target_spec_clear(&spec);
    json_decref(sec);
    if (res_out)
        *res_out = res;
    else
        json_decref(res);
    return s;
}

static void reject(const char *json, wt_status st, const char *path, const char *msg)
{
    wt_error err;
    wt_status s = parse_target(json, &err, NULL);
    int ok = s == st && strcmp(err.path, path) == 0 && (!msg || strstr(err.message, msg));
    CHECK(ok, "rejected at '%s' (%s): got %s at '%s': %s", path, msg ? msg : "", wt_status_code(s), err.path, err.message);
}

static void accept(const char *json, const char *what)
{
    wt_error err;
    wt_status s = parse_target(json, &err, NULL);
    CHECK(s == WT_OK, "accepted: %s%s%s", what, s ? " -- " : "", s ? err.message : "");
}

/* The resolved section re-parses to itself. */
static json_t *resolve_twice(const char *json, const char *what)
{
    wt_error err;
    json_t *r1 = NULL, *r2 = NULL;
    wt_status s = parse_target(json, &err, &r1);
    char *t1 = json_dumps(r1, JSON_SORT_KEYS | JSON_COMPACT);
    wt_status s2 = s == WT_OK && t1 ? parse_target(t1, &err, &r2) : WT_EINVAL;
    CHECK(s == WT_OK && s2 == WT_OK && json_equal(r1, r2), "%s: the resolved target is valid and resolves to itself", what);
    free(t1);
    json_decref(r2);
    return r1;
}

static double num(json_t *o, const char *key) { return json_number_value(json_object_get(o, key)); }
/* A resolved angle, written "X rad". */
static double angle(json_t *o, const char *key)
{
    double v = NAN;
    const char *t = json_string_value(json_object_get(o, key));
    return t && wt_quantity_parse(t, WT_DIM_ANGLE, &v, NULL, 0) == WT_OK ? v : NAN;
}

/* ---- errors ------------------------------------------------------------------------------ */

static void test_errors(void)
{
    /* the section */
    reject("{}", WT_EINVAL, "/target/layers", "required");
    reject("{\"layer\": []}", WT_EINVAL, "/target/layer", "did you mean 'layers'");
    reject("[1]", WT_EINVAL, "/target", "must be an object");
    reject("{\"model\": \"left_ventricle\", \"voxels\": {}}", WT_EINVAL, "/target/voxels", "not both");
    reject("{\"model\": \"left_ventricle\", \"layers\": [{\"material\": \"water\"}]}", WT_EINVAL, "/target/layers",
           "belongs to a layered target");
    reject("{\"voxels\": {}, \"inclusions\": []}", WT_EINVAL, "/target/inclusions", "not to a voxel grid");
    reject("{\"layers\": [{\"material\": \"water\"}], \"wall_thickness\": \"1 cm\"}", WT_EINVAL, "/target/wall_thickness",
           "left_ventricle");
    reject("{\"model\": \"left_ventricel\"}", WT_EINVAL, "/target/model", "did you mean 'left_ventricle'");
    reject("{\"model\": 3}", WT_EINVAL, "/target/model", "must be one of");

    /* layers */
    const char *L = "\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"10 cm\"}]";
    char buf[2048];
#define T(...) (snprintf(buf, sizeof buf, __VA_ARGS__), buf)
    reject(T("{%s, \"stack_direction\": [0, 0, 0]}", L), WT_ERANGE, "/target/stack_direction", "zero vector");
    reject(T("{%s, \"stack_direction\": [-1, 1, 0]}", L), WT_ERANGE, "/target/stack_direction", "must not point out");
    reject(T("{%s, \"stack_direction\": [1, \"a\", 0]}", L), WT_EINVAL, "/target/stack_direction/1", "number");
    reject(T("{%s, \"first_face\": \"1 kg\"}", L), WT_EUNIT, "/target/first_face", NULL);
    reject("{\"layers\": {}}", WT_EINVAL, "/target/layers", "must be an array");

    /* inclusions: form */
    reject(T("{%s, \"inclusions\": {}}", L), WT_EINVAL, "/target/inclusions", "must be an array");
    reject(T("{%s, \"inclusions\": []}", L), WT_EINVAL, "/target/inclusions", "at least 1");
    reject(T("{%s, \"inclusions\": [3]}", L), WT_EINVAL, "/target/inclusions/0", "must be an object");
    const char *C = "\"center\": [\"3 cm\", 0, 0]";
#define INC(body) T("{%s, \"inclusions\": [{%s}]}", L, body)
    reject(INC("\"material\": \"water\", \"center\": [0.03, 0, 0], \"radius\": 0.01"), WT_EINVAL,
           "/target/inclusions/0/shape", "required");
    reject(INC("\"shape\": \"cube\""), WT_EINVAL, "/target/inclusions/0/shape", "must be one of");
    reject(INC("\"shape\": \"sphere\", \"center\": [0.03, 0, 0], \"radius\": 0.01"), WT_EINVAL,
           "/target/inclusions/0/material", "required");
    reject(INC("\"shape\": \"sphere\", \"material\": \"watr\", \"center\": [0.03, 0, 0], \"radius\": 0.01"), WT_ENOTFOUND,
           "/target/inclusions/0/material", "did you mean 'water'");
    reject(INC("\"shape\": \"sphere\", \"material\": \"water\", \"radius\": 0.01"), WT_EINVAL, "/target/inclusions/0/center",
           "required");
    reject(INC("\"shape\": \"sphere\", \"material\": \"water\", \"centre\": [0, 0, 0]"), WT_EINVAL,
           "/target/inclusions/0/centre", "did you mean 'center'");
    char inc[512];
#define SPH(extra) (snprintf(inc, sizeof inc, "\"shape\": \"sphere\", \"material\": \"water\", %s, %s", C, extra), INC(inc))
#define CYL(extra) (snprintf(inc, sizeof inc, "\"shape\": \"cylinder\", \"material\": \"water\", %s, %s", C, extra), INC(inc))
#define ELL(extra) (snprintf(inc, sizeof inc, "\"shape\": \"ellipsoid\", \"material\": \"water\", %s, %s", C, extra), INC(inc))
    reject(SPH("\"radius\": \"-1 cm\""), WT_ERANGE, "/target/inclusions/0/radius", "greater than zero");
    reject(SPH("\"radius\": 0"), WT_ERANGE, "/target/inclusions/0/radius", "greater than zero");
    reject(SPH("\"diameter\": \"0 cm\""), WT_ERANGE, "/target/inclusions/0/diameter", "greater than zero");
    reject(SPH("\"radius\": \"1 cm\", \"diameter\": \"2 cm\""), WT_EINVAL, "/target/inclusions/0/diameter", "not both");
    reject(SPH("\"radius\": \"1 s\""), WT_EUNIT, "/target/inclusions/0/radius", NULL);
    reject(SPH("\"length\": \"1 cm\""), WT_EINVAL, "/target/inclusions/0/length", "only a cylinder");
    reject(SPH("\"axis\": [0, 0, 1]"), WT_EINVAL, "/target/inclusions/0/axis", "only a cylinder");
    reject(SPH("\"semi_axes\": [1, 1, 1]"), WT_EINVAL, "/target/inclusions/0/semi_axes", "has no semi_axes");
    reject(SPH("\"axes\": []"), WT_EINVAL, "/target/inclusions/0/axes", "has no axes");
    reject(SPH("\"material\": \"water\""), WT_EINVAL, "/target/inclusions/0/radius", "required");
    reject(CYL("\"radius\": \"1 cm\""), WT_EINVAL, "/target/inclusions/0/length", "required");
    reject(CYL("\"radius\": \"1 cm\", \"length\": 0"), WT_ERANGE, "/target/inclusions/0/length", "greater than zero");
    reject(CYL("\"radius\": \"1 cm\", \"length\": \"1 cm\", \"axis\": [0, 0, 0]"), WT_ERANGE,
           "/target/inclusions/0/axis", "zero vector");
    reject(CYL("\"radius\": \"1 cm\", \"length\": \"1 cm\", \"axis\": [0, 1]"), WT_EINVAL, "/target/inclusions/0/axis",
           "three");
    reject(ELL("\"radius\": \"1 cm\""), WT_EINVAL, "/target/inclusions/0/radius", "has no radius");
    reject(ELL("\"axis\": [1, 0, 0]"), WT_EINVAL, "/target/inclusions/0/axis", "only a cylinder");
    reject(ELL("\"axes\": [[1, 0, 0], [0, 1, 0]]"), WT_EINVAL, "/target/inclusions/0/semi_axes", "required");
    reject(ELL("\"semi_axes\": [\"1 cm\", 0, \"1 cm\"]"), WT_ERANGE, "/target/inclusions/0/semi_axes/1", "greater than zero");
    reject(ELL("\"semi_axes\": [\"1 cm\", \"-1 cm\", \"1 cm\"]"), WT_ERANGE, "/target/inclusions/0/semi_axes/1", NULL);
    reject(ELL("\"semi_axes\": \"1 cm\""), WT_EINVAL, "/target/inclusions/0/semi_axes", "three");
    reject(ELL("\"semi_axes\": [\"1 cm\", \"1 cm\", \"1 kg\"]"), WT_EUNIT, "/target/inclusions/0/semi_axes/2", NULL);
    const char *SA = "\"semi_axes\": [\"1 cm\", \"0.5 cm\", \"0.5 cm\"]";
    char e2[256];
#define ELLA(axes) (snprintf(e2, sizeof e2, "%s, \"axes\": %s", SA, axes), ELL(e2))
    reject(ELLA("[[1, 0, 0]]"), WT_EINVAL, "/target/inclusions/0/axes", "two perpendicular");
    reject(ELLA("[[1, 0, 0], [0, 0, 0]]"), WT_ERANGE, "/target/inclusions/0/axes/1", "zero vector");
    reject(ELLA("[[1, 0, 0], [0.1, 1, 0]]"), WT_EINVAL, "/target/inclusions/0/axes/1", "perpendicular to axes/0");
    reject(ELLA("[[1, 0, 0], [1, 0, 0]]"), WT_EINVAL, "/target/inclusions/0/axes/1", "0 deg apart");
    reject(ELLA("[[1, 0, \"1 m\"], [0, 1, 0]]"), WT_EUNIT, "/target/inclusions/0/axes/0/2", NULL);
    reject(ELLA("[[1, 0], [0, 1, 0]]"), WT_EINVAL, "/target/inclusions/0/axes/0", "three");

    /* inclusions: inside the target */
    reject(T("{%s, \"inclusions\": [{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [\"0.5 cm\", 0, 0], "
             "\"radius\": \"0.6 cm\"}]}", L),
           WT_ERANGE, "/target/inclusions/0", "front face");
    reject(T("{%s, \"inclusions\": [{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [\"9 cm\", 0, 0], "
             "\"radius\": \"0.5 cm\", \"length\": \"3 cm\", \"axis\": [1, 0, 0]}]}", L),
           WT_ERANGE, "/target/inclusions/0", "past the back of the last layer");
    reject("{\"layers\": [{\"material\": \"gelatin-20\"}], \"stack_direction\": [0, 1, 0], \"first_face\": \"-1 cm\", "
           "\"inclusions\": [{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [\"3 cm\", \"-0.5 cm\", 0], "
           "\"radius\": \"0.6 cm\"}]}",
           WT_ERANGE, "/target/inclusions/0", "in front of the first layer");
    accept(T("{%s, \"inclusions\": [{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [\"0.5 cm\", 0, 0], "
             "\"radius\": \"0.5 cm\"}]}", L),
           "a sphere touching the front face from inside");
    /* a tilted ellipsoid whose bounding box would cross x = 0 but whose surface does not */
    accept(T("{%s, \"inclusions\": [{\"shape\": \"ellipsoid\", \"material\": \"water\", \"center\": [\"1.1 cm\", 0, 0], "
             "\"semi_axes\": [\"3 cm\", \"1 cm\", \"1 cm\"], \"axes\": [[0, 1, 0], [1, 0, 0]]}]}", L),
           "an ellipsoid lying along y, 1 mm behind the front face");
    reject(T("{%s, \"inclusions\": [{\"shape\": \"ellipsoid\", \"material\": \"water\", \"center\": [\"1.1 cm\", 0, 0], "
             "\"semi_axes\": [\"3 cm\", \"1 cm\", \"1 cm\"], \"axes\": [[1, 1, 0], [-1, 1, 0]]}]}", L),
           WT_ERANGE, "/target/inclusions/0", "front face");
    {
        char big[16384];
        size_t used = (size_t)snprintf(big, sizeof big, "{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": [");
        for (int i = 0; i < 65; i++)
            used += (size_t)snprintf(big + used, sizeof big - used,
                                     "%s{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [%g, 0, 0], \"radius\": 0.001}",
                                     i ? ", " : "", 0.01 + 0.003 * i);
        snprintf(big + used, sizeof big - used, "]}");
        reject(big, WT_ETOOBIG, "/target/inclusions", "at most 64");
    }

    /* left ventricle */
    const char *M = "\"model\": \"left_ventricle\"";
#define LV(body) T("{%s, %s}", M, body)
    reject(LV("\"cavity_diameter\": \"5 cm\", \"outer_diameter\": \"7 cm\""), WT_EINVAL, "/target/outer_diameter", "not both");
    reject(LV("\"cavity_length\": \"8 cm\", \"outer_length\": \"9 cm\""), WT_EINVAL, "/target/outer_length", "not both");
    reject(LV("\"cavity_diameter\": \"-5 cm\""), WT_ERANGE, "/target/cavity_diameter", "greater than zero");
    reject(LV("\"cavity_length\": 0"), WT_ERANGE, "/target/cavity_length", "greater than zero");
    reject(LV("\"cavity_diameter\": \"5 kg\""), WT_EUNIT, "/target/cavity_diameter", NULL);
    reject(LV("\"wall_thickness\": 0"), WT_ERANGE, "/target/wall_thickness", "greater than zero");
    reject(LV("\"apex_thickness\": \"-1 mm\""), WT_ERANGE, "/target/apex_thickness", "greater than zero");
    reject(LV("\"pericardium_thickness\": \"-1 mm\""), WT_ERANGE, "/target/pericardium_thickness", "negative");
    reject(LV("\"truncation\": 1"), WT_ERANGE, "/target/truncation", "base plane must cut the cavity");
    reject(LV("\"truncation\": -0.1"), WT_ERANGE, "/target/truncation", "base plane must cut the cavity");
    reject(LV("\"truncation\": \"0.5 m\""), WT_EUNIT, "/target/truncation", NULL);
    reject(LV("\"outer_diameter\": \"22 mm\""), WT_ERANGE, "/target/wall_thickness", "thicker than the spheroid");
    reject(LV("\"outer_diameter\": \"10 cm\", \"wall_thickness\": \"4 cm\", \"pericardium_thickness\": \"1 cm\""),
           WT_ERANGE, "/target/wall_thickness", "thicker than the spheroid");
    reject(LV("\"outer_length\": \"9 mm\""), WT_ERANGE, "/target/apex_thickness", "thicker than the spheroid's outer length");
    reject(LV("\"outer_length\": \"-9 mm\""), WT_ERANGE, "/target/outer_length", "greater than zero");
    reject(LV("\"outer_diameter\": \"x\""), WT_EINVAL, "/target/outer_diameter", "number");
    reject(LV("\"septum_angle\": \"360 deg\""), WT_ERANGE, "/target/septum_angle", "between 0 and 360");
    reject(LV("\"septum_angle\": \"0 deg\""), WT_ERANGE, "/target/septum_angle", "0 rad = 0 deg is not between 0 and 360");
    reject(LV("\"septum_angle\": 2"), WT_EUNIT, "/target/septum_angle", "write \"2 deg\"");
    reject(LV("\"impact_height\": \"3 cm\""), WT_ERANGE, "/target/impact_height", "base plane");
    reject(LV("\"impact_height\": \"-7 cm\""), WT_ERANGE, "/target/impact_height", "apex");
    reject(LV("\"impact_height\": \"1 s\""), WT_EUNIT, "/target/impact_height", NULL);
    reject(LV("\"materials\": []"), WT_EINVAL, "/target/materials", "must be an object");
    reject(LV("\"materials\": {\"blood\": \"blood\"}"), WT_EINVAL, "/target/materials/blood", "unknown field");
    reject(LV("\"materials\": {\"myocardium\": \"myocardum\"}"), WT_ENOTFOUND, "/target/materials/myocardium",
           "did you mean 'myocardium'");
    reject(LV("\"materials\": {\"cavity\": {\"name\": \"blood\", \"viscosity\": \"1 m\"}}"), WT_EUNIT,
           "/target/materials/cavity/viscosity", NULL);
    reject(LV("\"materials\": {\"septum\": 4}"), WT_EINVAL, "/target/materials/septum", "material name");
    reject(LV("\"cavity_radius\": 1"), WT_EINVAL, "/target/cavity_radius", "unknown field");
    accept(LV("\"pericardium_thickness\": 0"), "a ventricle without pericardium");
    accept(LV("\"truncation\": 0, \"impact_height\": \"-2 cm\""), "a half-spheroid hit below its equator");

    /* voxels */
    reject("{\"voxels\": \"grid.json\"}", WT_EUNSUPPORTED, "/target/voxels", "command-line tool");
    reject("{\"voxels\": {\"dimensions\": [1, 1, 1], \"data_file\": \"a.raw\"}}", WT_EUNSUPPORTED,
           "/target/voxels/data_file", "command-line tool");
    reject("{\"voxels\": 3}", WT_EINVAL, "/target/voxels", "must be an object");
    reject("{\"voxels\": {\"dims\": [1, 1, 1]}}", WT_EINVAL, "/target/voxels/dims", "unknown field");
    const char *SP = "\"spacing\": [\"1 mm\", \"1 mm\", \"1 mm\"]";
    const char *MT = "\"materials\": [{\"value\": 1, \"material\": \"myocardium\"}]";
#define VOX(body) T("{\"voxels\": {%s}}", body)
    char vb[1024];
#define VX(dims, sp, mats, data) (snprintf(vb, sizeof vb, "%s%s%s%s%s%s%s", dims, *(sp) ? ", " : "", sp, *(mats) ? ", " : "", mats, *(data) ? ", " : "", data), VOX(vb))
    reject(VX("\"spacing\": [1, 1, 1]", "", MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/dimensions", "required");
    reject(VX("\"dimensions\": [1, 1]", SP, MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/dimensions", "at least 3");
    reject(VX("\"dimensions\": [1, 0, 1]", SP, MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/dimensions/1",
           "positive integer");
    reject(VX("\"dimensions\": [1, 1.5, 1]", SP, MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/dimensions/1",
           "positive integer");
    reject(VX("\"dimensions\": [100000, 100000, 100]", SP, MT, "\"data\": \"AQ==\""), WT_ETOOBIG,
           "/target/voxels/dimensions/1", "more than");
    reject(VX("\"dimensions\": [1, 1, 1]", "", MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/spacing", "required");
    reject(VX("\"dimensions\": [1, 1, 1]", "\"spacing\": [1, 0, 1]", MT, "\"data\": \"AQ==\""), WT_ERANGE,
           "/target/voxels/spacing", "greater than zero");
    reject(VX("\"dimensions\": [1, 1, 1]", "\"spacing\": [1, 1, 1], \"origin\": [\"x\", 0, 0]", MT, "\"data\": \"AQ==\""),
           WT_EINVAL, "/target/voxels/origin/0", "number");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "", "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/materials", "required");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "\"materials\": [3]", "\"data\": \"AQ==\""), WT_EINVAL,
           "/target/voxels/materials/0", "must be an object");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "\"materials\": [{\"value\": 256, \"material\": \"blood\"}]", "\"data\": \"AQ==\""),
           WT_ERANGE, "/target/voxels/materials/0/value", "between 0 and 255");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "\"materials\": [{\"material\": \"blood\"}]", "\"data\": \"AQ==\""), WT_EINVAL,
           "/target/voxels/materials/0/value", "required");
    reject(VX("\"dimensions\": [1, 1, 1]", SP,
              "\"materials\": [{\"value\": 1, \"material\": \"blood\"}, {\"value\": 1, \"material\": \"water\"}]",
              "\"data\": \"AQ==\""),
           WT_EINVAL, "/target/voxels/materials/1/value", "already mapped by materials/0");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "\"materials\": [{\"value\": 1, \"material\": \"blod\"}]", "\"data\": \"AQ==\""),
           WT_ENOTFOUND, "/target/voxels/materials/0/material", "did you mean 'blood'");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, "\"materials\": [{\"value\": 1}]", "\"data\": \"AQ==\""), WT_EINVAL,
           "/target/voxels/materials/0/material", "required");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, MT, ""), WT_EINVAL, "/target/voxels/data", "required");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, MT, "\"data\": [1]"), WT_EINVAL, "/target/voxels/data", "base64 string");
    reject(VX("\"dimensions\": [1, 1, 1]", SP, MT, "\"data\": \"A$==\""), WT_EPARSE, "/target/voxels/data",
           "not valid base64 (at character 2, counting from 1)");
    reject(VX("\"dimensions\": [2, 1, 1]", SP, MT, "\"data\": \"AQ==\""), WT_EINVAL, "/target/voxels/data",
           "decodes to 1 bytes; dimensions 2 x 1 x 1 need 2");
    reject(VX("\"dimensions\": [2, 2, 1]", SP, MT, "\"data\": \"AQUBAQ==\""), WT_EINVAL, "/target/voxels/data",
           "value 5 (first at cell [1, 0, 0]) has no entry in materials");
    accept(VX("\"dimensions\": [2, 2, 1]", SP, MT, "\"data\": \"AQABAA==\""), "value 0 is air unless mapped");
    accept(VX("\"dimensions\": [2, 1, 1]", SP, "\"materials\": [{\"value\": 1, \"material\": \"air\"}, {\"value\": 0, "
              "\"material\": \"water\"}]", "\"data\": \"AAE=\""),
           "values mapped to air and 0 mapped to water");
#undef T
}

/* ---- resolved values --------------------------------------------------------------------- */

static void test_resolved(void)
{
    json_t *r = resolve_twice("{\"layers\": [{\"material\": \"water\"}]}", "default layered");
    CHECK(r && json_array_size(json_object_get(r, "stack_direction")) == 3 && num(r, "first_face") == 0 &&
              !json_object_get(r, "inclusions"),
          "layered defaults written: stack_direction, first_face");
    json_decref(r);
    r = resolve_twice("{\"layers\": [{\"material\": \"water\"}], \"stack_direction\": [0, 3, 4], \"first_face\": \"1 in\"}",
                      "tilted stack");
    json_t *n = json_object_get(r, "stack_direction");
    CHECK_REL(json_number_value(json_array_get(n, 2)), 0.8, 1e-15, "stack_direction normalised");
    CHECK_REL(num(r, "first_face"), 0.0254, 1e-15, "first_face in m");
    json_decref(r);
    r = resolve_twice("{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": [{\"shape\": \"cylinder\", "
                      "\"material\": \"water\", \"center\": [\"2 in\", 0, 0], \"diameter\": \"0.5 in\", \"length\": \"6 in\"},"
                      "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [\"5 in\", 0, 0],"
                      " \"semi_axes\": [\"1 cm\", \"2 cm\", \"3 cm\"], \"axes\": [[0, 2, 0], [-0.7071068, 0, 0.7071068]]}]}",
                      "inclusions");
    json_t *i0 = json_array_get(json_object_get(r, "inclusions"), 0), *i1 = json_array_get(json_object_get(r, "inclusions"), 1);
    CHECK_REL(num(i0, "radius"), 0.00635, 1e-14, "diameter resolved to radius");
    CHECK(!json_object_get(i0, "diameter") && json_array_size(json_object_get(i0, "axis")) == 3,
          "cylinder: radius, length and the default axis written");
    CHECK_ABS(json_number_value(json_array_get(json_array_get(json_object_get(i1, "axes"), 0), 1)), 1.0, 1e-15,
              "ellipsoid axes normalised");
    CHECK_ABS(json_number_value(json_array_get(json_array_get(json_object_get(i1, "axes"), 1), 0)), -M_SQRT1_2, 1e-15,
              "ellipsoid second axis made exactly perpendicular and unit");
    json_decref(r);

    r = resolve_twice("{\"model\": \"left_ventricle\"}", "default ventricle");
    CHECK_REL(num(r, "cavity_diameter"), 0.048, 1e-15, "default cavity diameter 48 mm");
    CHECK_REL(num(r, "cavity_length"), 0.085, 1e-15, "default cavity length 85 mm");
    CHECK_REL(num(r, "wall_thickness"), 0.010, 1e-15, "default wall 10 mm");
    CHECK_REL(num(r, "apex_thickness"), 0.008, 1e-15, "default apex 8 mm");
    CHECK_REL(num(r, "pericardium_thickness"), 0.0015, 1e-15, "default pericardium 1.5 mm");
    CHECK_REL(num(r, "truncation"), 0.5, 1e-15, "default truncation 0.5");
    CHECK_REL(angle(r, "septum_angle"), 2 * M_PI / 3, 1e-15, "default septum 120 deg, resolved as \"X rad\"");
    CHECK(num(r, "impact_height") == 0, "default impact at the equator");
    json_t *m = json_object_get(r, "materials");
    CHECK(strcmp(json_string_value(json_object_get(json_object_get(m, "cavity"), "name")), "blood") == 0 &&
              json_equal(json_object_get(m, "septum"), json_object_get(m, "myocardium")),
          "default materials: blood cavity, septum of the myocardium's material");
    json_decref(r);
    r = resolve_twice("{\"model\": \"left_ventricle\", \"outer_diameter\": \"70 mm\", \"outer_length\": \"10 cm\", "
                      "\"wall_thickness\": \"12 mm\", \"materials\": {\"myocardium\": {\"name\": \"myocardium\", \"E\": \"200 kPa\"}}}",
                      "ventricle from outer dimensions");
    CHECK_REL(num(r, "cavity_diameter"), 0.070 - 2 * 0.0135, 1e-14, "cavity diameter = outer - 2 (wall + pericardium)");
    CHECK_REL(num(r, "cavity_length"), 0.100 - 0.0095, 1e-14, "cavity length = outer - apex - pericardium");
    CHECK(!json_object_get(r, "outer_diameter") && !json_object_get(r, "outer_length"), "resolved in the cavity form only");
    m = json_object_get(r, "materials");
    CHECK_REL(num(json_object_get(m, "septum"), "E"), 2e5, 1e-15, "the septum follows an overridden myocardium");
    json_decref(r);

    char json[512];
    snprintf(json, sizeof json,
             "{\"voxels\": {\"dimensions\": [2, 2, 1], \"spacing\": [\"1 mm\", \"2 mm\", \"3 mm\"], \"materials\": "
             "[{\"value\": 1, \"material\": \"myocardium\"}], \"data\": \"A QAA\\nAQ\"}}");
    r = resolve_twice(json, "voxels");
    json_t *v = json_object_get(r, "voxels");
    CHECK(v && strcmp(json_string_value(json_object_get(v, "data")), "AQAAAQ==") == 0, "voxel data re-encoded canonically");
    CHECK_ABS(json_number_value(json_array_get(json_object_get(v, "origin"), 1)), -0.002, 1e-15, "default origin centred in y");
    CHECK_ABS(json_number_value(json_array_get(json_object_get(v, "origin"), 2)), -0.0015, 1e-15, "default origin centred in z");
    json_decref(r);
}

/* ---- overlap of inclusions against closed-form distances ---------------------------------- */

static int overlaps(const char *a, const char *b)
{
    char json[1024];
    snprintf(json, sizeof json, "{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": [%s, %s]}", a, b);
    wt_error err;
    wt_status s = parse_target(json, &err, NULL);
    if (s != WT_OK && !(s == WT_EINVAL && strstr(err.message, "overlaps inclusions/0"))) printf("# unexpected: %s\n", err.message);
    return s != WT_OK;
}

static void test_overlap(void)
{
    char a[256], b[256];
    const double eps[2] = {-1e-6, 1e-6}; /* relative to the touching distance */
    for (int k = 0; k < 2; k++) {
        /* spheres r = 1 cm and 2 cm: touch at centre distance 3 cm */
        double dz = 0.03 * (1 + eps[k]);
        snprintf(a, sizeof a, "{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [0.05, 0, 0], \"radius\": 0.01}");
        snprintf(b, sizeof b, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [0.05, 0, %.17g], \"radius\": 0.02}", dz);
        CHECK(overlaps(a, b) == (k == 0), "spheres at %s the sum of their radii: %s", k ? "1e-6 beyond" : "1e-6 within",
              k ? "accepted" : "rejected as overlapping");
        /* sphere beside a cylinder's curved side, at an angle around its axis (1, 1, 0) */
        double r = 0.005 + 0.01, dist = r * (1 + eps[k]);
        double ux = M_SQRT1_2, uy = M_SQRT1_2; /* the axis */
        double px = -uy * dist, py = ux * dist; /* perpendicular offset in the xy plane */
        snprintf(a, sizeof a, "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.06, 0, 0], \"radius\": 0.005,"
                              " \"length\": 0.04, \"axis\": [1, 1, 0]}");
        snprintf(b, sizeof b, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [%.17g, %.17g, 0], \"radius\": 0.01}",
                 0.06 + px + 0.003 * ux, py + 0.003 * uy);
        CHECK(overlaps(a, b) == (k == 0), "sphere %s the side of a tilted cylinder: %s", k ? "1e-6 clear of" : "1e-6 into",
              k ? "accepted" : "rejected");
        /* sphere off a cylinder's cap: centre on the axis at half-length + r */
        dist = (0.02 + 0.01) * (1 + eps[k]);
        snprintf(b, sizeof b, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [%.17g, %.17g, 0], \"radius\": 0.01}",
                 0.06 + dist * ux, dist * uy);
        CHECK(overlaps(a, b) == (k == 0), "sphere %s the cap of a tilted cylinder: %s", k ? "1e-6 clear of" : "1e-6 into",
              k ? "accepted" : "rejected");
        /* sphere at the rim of a cylinder: nearest point the cap's edge */
        double edge = 0.005, cap = 0.02, rs = 0.004, diag = rs * (1 + eps[k]) / M_SQRT2;
        snprintf(b, sizeof b, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [%.17g, %.17g, 0], \"radius\": %g}",
                 0.06 + (cap + diag) * ux - (edge + diag) * uy, (cap + diag) * uy + (edge + diag) * ux, rs);
        CHECK(overlaps(a, b) == (k == 0), "sphere %s the rim of a tilted cylinder: %s", k ? "1e-6 clear of" : "1e-6 into",
              k ? "accepted" : "rejected");
        /* ellipsoid and sphere along the ellipsoid's long axis (rotated 30 deg about z) */
        double c30 = cos(M_PI / 6), s30 = sin(M_PI / 6), reach = (0.03 + 0.01) * (1 + eps[k]);
        snprintf(a, sizeof a, "{\"shape\": \"ellipsoid\", \"material\": \"water\", \"center\": [0.08, 0, 0], \"semi_axes\": "
                              "[0.03, 0.01, 0.015], \"axes\": [[%.17g, %.17g, 0], [%.17g, %.17g, 0]]}",
                 c30, s30, -s30, c30);
        snprintf(b, sizeof b, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [%.17g, %.17g, 0], \"radius\": 0.01}",
                 0.08 + reach * c30, reach * s30);
        CHECK(overlaps(a, b) == (k == 0), "sphere %s the tip of a rotated ellipsoid: %s", k ? "1e-6 clear of" : "1e-6 into",
              k ? "accepted" : "rejected");
        /* two ellipsoids side by side along their short axes */
        reach = (0.01 + 0.01) * (1 + eps[k]);
        snprintf(b, sizeof b, "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [%.17g, %.17g, 0], \"semi_axes\": "
                              "[0.03, 0.01, 0.015], \"axes\": [[%.17g, %.17g, 0], [%.17g, %.17g, 0]]}",
                 0.08 - reach * s30, reach * c30, c30, s30, -s30, c30);
        CHECK(overlaps(a, b) == (k == 0), "parallel ellipsoids %s touching: %s", k ? "1e-6 short of" : "1e-6 past",
              k ? "accepted" : "rejected");
    }
    for (int k = 0; k < 2; k++) {
        const char *how = k ? "accepted" : "rejected";
        double e = k ? 1e-6 : -1e-6;
        /* parallel cylinders side by side: axes 8 mm (1 + e) apart, radii 4 mm */
        snprintf(a, sizeof a, "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.05, 0, 0], \"radius\": 0.004, "
                              "\"length\": 0.06, \"axis\": [0, 1, 0]}");
        snprintf(b, sizeof b, "{\"shape\": \"cylinder\", \"material\": \"blood\", \"center\": [0.05, 0.005, %.17g], \"radius\": 0.004, "
                              "\"length\": 0.03, \"axis\": [0, -1, 0]}", 0.008 * (1 + e));
        CHECK(overlaps(a, b) == (k == 0), "parallel cylinders %s apart: %s", k ? "1e-6 more than touching" : "1e-6 less than touching", how);
        /* the tip of an ellipsoid against the flat cap of a cylinder */
        snprintf(a, sizeof a, "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.05, 0, 0], \"radius\": 0.005, "
                              "\"length\": 0.02, \"axis\": [1, 0, 0]}");
        snprintf(b, sizeof b, "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [%.17g, 0.001, 0], \"semi_axes\": "
                              "[0.02, 0.005, 0.008]}", 0.08 + 0.08 * e);
        CHECK(overlaps(a, b) == (k == 0), "ellipsoid tip %s a cylinder's cap: %s", k ? "1e-6 clear of" : "1e-6 into", how);
        /* coaxial cylinders cap to cap */
        snprintf(b, sizeof b, "{\"shape\": \"cylinder\", \"material\": \"blood\", \"center\": [%.17g, 0.002, 0], \"radius\": 0.003, "
                              "\"length\": 0.01, \"axis\": [1, 0, 0]}", 0.065 * (1 + e));
        CHECK(overlaps(a, b) == (k == 0), "cylinders cap to cap %s: %s", k ? "1e-6 apart" : "1e-6 overlapping", how);
    }
    /* crossed cylinders (a cross): overlap; the same cross lifted by more than the radii: none */
    const char *c1 = "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.05, 0, 0], \"radius\": 0.004, "
                     "\"length\": 0.06, \"axis\": [0, 1, 0]}";
    CHECK(overlaps(c1, "{\"shape\": \"cylinder\", \"material\": \"blood\", \"center\": [0.05, 0, 0.0079], \"radius\": 0.004, "
                       "\"length\": 0.06, \"axis\": [1, 0, 1]}"),
          "cylinders crossed at 45 deg, axes 5.6 mm apart (radii 4 mm): overlap");
    CHECK(!overlaps(c1, "{\"shape\": \"cylinder\", \"material\": \"blood\", \"center\": [0.05, 0, 0.0081], \"radius\": 0.004, "
                        "\"length\": 0.02, \"axis\": [1, 0, 0]}"),
          "cylinders crossed at 90 deg, axes 8.1 mm apart (radii 4 mm): no overlap");
    CHECK(overlaps(c1, "{\"shape\": \"sphere\", \"material\": \"blood\", \"center\": [0.05, 0.01, 0], \"radius\": 0.001}"),
          "a sphere inside a cylinder overlaps it");
}

/* ---- the CLI's file inlining (a fake file system) ----------------------------------------- */

static const char *const fs_names[] = {"cases/grid.json", "cases/sub/cells.raw", "cases/cells.raw", "cases/bad.json", NULL};
static const char *const fs_data[] = {
    "{\"dimensions\": [2, 1, 1], \"spacing\": [0.001, 0.001, 0.001], \"materials\": [{\"value\": 2, \"material\": "
    "\"blood\"}], \"data_file\": \"sub/cells.raw\"}",
    "\x02\x00", "\x00\x02", "{nope", NULL};
static const size_t fs_len[] = {0, 2, 2, 0};

static wt_status fake_read(const char *path, size_t max, char **buf, size_t *len, wt_error *err)
{
    for (int i = 0; fs_names[i]; i++)
        if (strcmp(path, fs_names[i]) == 0) {
            size_t n = fs_len[i] ? fs_len[i] : strlen(fs_data[i]);
            if (n > max) return wt_error_set(err, WT_ETOOBIG, "", "too big");
            *buf = malloc(n);
            memcpy(*buf, fs_data[i], n);
            *len = n;
            return WT_OK;
        }
    return wt_error_set(err, WT_EIO, "", "cannot open %s", path);
}

static void test_inline(void)
{
    const char *text = "{" SPHERE ", " IMPACT ", \"target\": {\"voxels\": \"grid.json\"}}";
    json_t *doc = json_loads(text, 0, NULL);
    wt_error err = {0};
    wt_status s = wt_target_inline_files(doc, "cases/case.json", fake_read, &err);
    json_t *v = json_object_get(json_object_get(doc, "target"), "voxels");
    CHECK(s == WT_OK && json_is_object(v) && strcmp(json_string_value(json_object_get(v, "data")), "AgA=") == 0 &&
              !json_object_get(v, "data_file"),
          "header file read relative to the case, its data_file relative to the header, data inlined");
    wt_case *c = NULL;
    CHECK(s == WT_OK && wt_case_from_json(doc, &c, &err) == WT_OK && c->target.kind == WT_TARGET_VOXELS &&
              c->target.voxels->data[0] == 2,
          "the inlined case parses");
    wt_case_free(c);
    json_decref(doc);

    doc = json_loads("{\"target\": {\"voxels\": {\"data_file\": \"cells.raw\"}}}", 0, NULL);
    wt_error_clear(&err);
    s = wt_target_inline_files(doc, "cases/case.json", fake_read, &err);
    CHECK(s == WT_OK && strcmp(json_string_value(json_object_get(json_object_get(json_object_get(doc, "target"), "voxels"), "data")),
                               "AAI=") == 0,
          "data_file relative to the case file");
    json_decref(doc);
    struct {
        const char *doc, *base;
        wt_status st;
        const char *path;
    } bad[] = {
        {"{\"target\": {\"voxels\": \"missing.json\"}}", "cases/c.json", WT_EIO, "/target/voxels"},
        {"{\"target\": {\"voxels\": \"bad.json\"}}", "cases/c.json", WT_EPARSE, "/target/voxels"},
        {"{\"target\": {\"voxels\": {\"data_file\": \"nope.raw\"}}}", "cases/c.json", WT_EIO, "/target/voxels/data_file"},
        {"{\"target\": {\"voxels\": {\"data_file\": \"cells.raw\", \"data\": \"AA==\"}}}", "cases/c.json", WT_EINVAL,
         "/target/voxels/data_file"},
        {"{\"target\": {\"voxels\": {\"data_file\": 3}}}", "cases/c.json", WT_EINVAL, "/target/voxels/data_file"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        doc = json_loads(bad[i].doc, 0, NULL);
        wt_error_clear(&err);
        s = wt_target_inline_files(doc, bad[i].base, fake_read, &err);
        CHECK(s == bad[i].st && strcmp(err.path, bad[i].path) == 0, "inline error %s at %s (got %s at %s: %s)",
              wt_status_code(bad[i].st), bad[i].path, wt_status_code(s), err.path, err.message);
        json_decref(doc);
    }
    doc = json_loads("{\"target\": {\"layers\": [{\"material\": \"water\"}]}}", 0, NULL);
    json_t *copy = json_deep_copy(doc);
    CHECK(wt_target_inline_files(doc, NULL, fake_read, &err) == WT_OK && json_equal(doc, copy), "no voxels: unchanged");
    json_decref(doc);
    json_decref(copy);
}

/* ---- examples and whole cases ------------------------------------------------------------- */

static json_t *load_example(const char *name)
{
    char path[256];
    snprintf(path, sizeof path, "clients/examples/%s", name);
    json_error_t je;
    json_t *doc = json_load_file(path, JSON_REJECT_DUPLICATES, &je);
    if (!doc) printf("# %s: %s\n", path, je.text);
    return doc;
}

static void test_examples(void)
{
    static const char *const names[] = {"lv-cylinder-3mm.json", "lv-wedge-7mm.json", "gelatin-water-inclusion.json"};
    static const wt_target_kind kinds[] = {WT_TARGET_LEFT_VENTRICLE, WT_TARGET_LEFT_VENTRICLE, WT_TARGET_LAYERS};
    for (int i = 0; i < 3; i++) {
        json_t *doc = load_example(names[i]);
        json_t *sec = doc ? json_object_get(doc, "target") : NULL;
        wt_error err = {0};
        wt_parser p;
        wt__parser_init(&p, &err);
        wt_target_spec spec;
        memset(&spec, 0, sizeof spec);
        wt_status s = sec ? wt__target_spec_parse(&p, sec, NULL, &spec) : WT_EIO;
        CHECK(s == WT_OK && spec.kind == kinds[i], "example %s: the target section validates (%s)", names[i],
              s ? err.message : "ok");
        wt__target_spec_clear(&spec);
        json_decref(doc);
    }
}

/* A 1-DOF run through target; the crossings must match traj1d on hand-built layers. */
static void run_matches(const char *target, const double *thick, size_t n_want, const char *const *regions,
                        const char *what)
{
    char text[2048];
    snprintf(text, sizeof text, "{" SPHERE ", " IMPACT ", \"target\": %s, \"outputs\": [\"penetration\"]}", target);
    wt_case *c = NULL;
    wt_error err = {0};
    wt_result *r = NULL;
    wt_status s = wt_case_parse(text, strlen(text), &c, &err);
    if (s == WT_OK) s = wt_run(c, &r, NULL);
    if (s != WT_OK) {
        CHECK(0, "%s: runs (%s)", what, err.message);
        wt_case_free(c);
        return;
    }
    json_t *pen = json_object_get(wt_result_json(r), "penetration");
    json_t *lay = json_object_get(pen, "layers");
    /* the hand-built layers use the coefficients the run reports for each material */
    wt_traj1d_layer L[16];
    for (size_t i = 0; i < n_want && i < json_array_size(lay); i++) {
        json_t *co = json_object_get(json_array_get(lay, i), "coefficients");
        L[i].coef = (wt_retard){num(co, "alpha_mps2"), num(co, "beta_per_s"), num(co, "gamma_per_m")};
        L[i].thickness = thick[i];
    }
    wt_traj1d t1;
    int ok = json_array_size(lay) <= n_want &&
             wt__traj1d_solve(L, n_want, 1170 * 0.3048, c->model.stop_speed, 0, &t1, &err) == WT_OK;
    for (size_t i = 0; ok && i < json_array_size(lay); i++) {
        json_t *o = json_array_get(lay, i);
        ok &= strcmp(json_string_value(json_object_get(o, "region")), regions[i]) == 0;
        ok &= fabs(num(o, "entry_depth_m") - t1.cross[i].x_in) < 1e-12 && fabs(num(o, "exit_depth_m") - t1.cross[i].x_out) < 1e-9;
    }
    CHECK(ok && fabs(num(pen, "depth_m") - t1.depth) < 1e-9, "%s: 1-DOF crossings and depth %.5g m match hand-built layers",
          what, num(pen, "depth_m"));
    if (ok) wt__traj1d_clear(&t1);
    wt_result_free(r);
    wt_case_free(c);
}

static void test_runs(void)
{
    /* ventricle along its x axis */
    double lv[5] = {0.0015, 0.010, 0.048, 0.010, 0.0015};
    const char *lvr[] = {"pericardium", "free_wall", "cavity", "septum", "pericardium"};
    run_matches("{\"model\": \"left_ventricle\"}", lv, 5, lvr, "left ventricle");
    /* water cylinder crossing the path: gelatin 2 in - r, water 2 r, then gelatin */
    double r = 0.25 * 0.0254, x = 2 * 0.0254;
    double inc[3] = {x - r, 2 * r, INFINITY};
    const char *incr[] = {"layers/0", "inclusions/0", "layers/0"};
    run_matches("{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": [{\"shape\": \"cylinder\", \"material\": "
                "\"water\", \"center\": [\"2 in\", 0, 0], \"diameter\": \"0.5 in\", \"length\": \"6 in\"}]}",
                inc, 3, incr, "water inclusion");
    /* a stack along (0.6, 0.8, 0) flown along its normal equals the same stack along x */
    double st[2] = {0.02, INFINITY};
    const char *str[] = {"layers/0", "layers/1"};
    char text[1024];
    snprintf(text, sizeof text, "{" SPHERE ", \"impact\": {\"velocity\": \"1170 ft/s\", \"direction\": [0.6, 0.8, 0]}, "
                                "\"target\": {\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": \"2 cm\"}, "
                                "{\"material\": \"gelatin-20\"}], \"stack_direction\": [0.6, 0.8, 0]}}");
    wt_case *c = NULL;
    wt_result *res = NULL;
    wt_error err = {0};
    double d_tilt = NAN, d_x = NAN;
    if (wt_case_parse(text, strlen(text), &c, &err) == WT_OK && wt_run(c, &res, NULL) == WT_OK)
        d_tilt = num(json_object_get(wt_result_json(res), "penetration"), "depth_m");
    wt_result_free(res);
    wt_case_free(c);
    run_matches("{\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": \"2 cm\"}, {\"material\": \"gelatin-20\"}]}", st, 2,
                str, "two layers along x");
    snprintf(text, sizeof text, "{" SPHERE ", " IMPACT ", \"target\": {\"layers\": [{\"material\": \"gelatin-10\", "
                                "\"thickness\": \"2 cm\"}, {\"material\": \"gelatin-20\"}]}}");
    if (wt_case_parse(text, strlen(text), &c, &err) == WT_OK && wt_run(c, &res, NULL) == WT_OK)
        d_x = num(json_object_get(wt_result_json(res), "penetration"), "depth_m");
    wt_result_free(res);
    wt_case_free(c);
    CHECK_REL(d_tilt, d_x, 1e-12, "a tilted stack flown along its normal: the depth of the same stack along x");
    /* an entry point given beyond the surface is moved back along the line of flight */
    snprintf(text, sizeof text, "{" SPHERE ", \"impact\": {\"velocity\": \"1170 ft/s\", \"point\": [\"1 cm\", 0, 0]}, "
                                "\"target\": {\"model\": \"left_ventricle\"}, \"outputs\": [\"penetration\"]}");
    if (wt_case_parse(text, strlen(text), &c, &err) == WT_OK && wt_run(c, &res, NULL) == WT_OK) {
        json_t *l0 = json_array_get(json_object_get(json_object_get(wt_result_json(res), "penetration"), "layers"), 0);
        CHECK(strcmp(json_string_value(json_object_get(l0, "region")), "pericardium") == 0,
              "entry point inside the wall: the flight starts at the pericardium");
    } else
        CHECK(0, "entry point inside the wall: runs (%s)", err.message);
    wt_result_free(res);
    wt_case_free(c);
    snprintf(text, sizeof text, "{" SPHERE ", \"impact\": {\"velocity\": \"1170 ft/s\", \"point\": [0, \"10 cm\", 0]}, "
                                "\"target\": {\"model\": \"left_ventricle\"}}");
    wt_progress pg;
    wt_progress_init(&pg);

    wt_status s = wt_case_parse(text, strlen(text), &c, &err);
    if (s == WT_OK) s = wt_run(c, &res, &pg);
    CHECK(s == WT_EINVAL && strcmp(pg.err.path, "/impact/point") == 0, "a line of flight missing the ventricle: error at /impact/point");
    wt_case_free(c);
}

int main(void)
{
    wt_init();
    test_errors();
    test_resolved();
    test_overlap();
    test_inline();
    test_examples();
    test_runs();
    return check_done();
}
