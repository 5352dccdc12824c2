/* cli.c - bin/wt, the command-line front end of libwt.
 *
 *   wt run [--section NAME --format json|csv|vtk|stl|pulse|biogears|tar [--dir DIR]] CASE.json   solve; result on stdout
 *                                (--dir: the files of a tar time series written to DIR instead)
 *   wt run --summary [--units si|imperial] CASE.json   a short summary, 4 significant digits
 *   wt COMMAND --help            what a command does
 *   wt validate CASE.json        print the resolved case (SI, defaults filled)
 *   wt calibrate [--select col=val,...] DATA.csv    fit the retardation law
 *   wt materials [NAME]          the material library
 *   wt mesh [--unit U] FILE.stl  check a mesh; print its mass properties and the case projectile
 *   wt sections                  the table of result sections: keys, units, formats
 *   wt version
 * CASE may be "-" for standard input. Exit status: 0 success, 1 solver failure, 2 invalid
 * input (a JSON error object on stderr names the field by its JSON pointer), 64 usage.
 * Unlike the server, wt reads the file references of a voxel target ("voxels": "HEADER.json",
 * "data_file": "RAW"), relative to the case file (wt_target_inline_files, include/wt/case.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include <wt/base64.h>
#include <wt/wt.h>

#define EXIT_INVALID 2
#define EXIT_USAGE 64

/* Each command: its synopsis and what it does (wt CMD --help). */
static const struct command_help {
    const char *name, *synopsis, *text;
} help_table[] = {
    {"run", "wt run [--section NAME --format FMT [--dir DIR] | --summary [--units si|imperial]] CASE.json",
     "Solves the case and prints the result JSON (schema/result.schema.json), one section in a format\n"
     "(NAME: penetration body trajectory tract strain bleeding waves; FMT: json csv vtk stl pulse biogears tar,\n"
     "as defined for the section), or a short summary to 4 significant digits in SI or imperial units.\n"
     "VTK for ParaView: tract.vtk (the permanent tract with radii, materials and wall strains), strain.vtk\n"
     "(cylinders at the strain offsets), tract.tar and trajectory.tar (the temporary cavity and the\n"
     "projectile's surface over time: a .pvd collection of .vtp files; --dir DIR writes them to DIR,\n"
     "made if missing, instead of a tar archive on standard output).\n"
     "CASE may be - for standard input."},
    {"validate", "wt validate CASE.json", "Prints the resolved case: SI values, every default filled."},
    {"calibrate", "wt calibrate [--select col=val,...] DATA.csv",
     "Fits the retardation law R(v) = alpha + beta v + gamma v^2 to penetration data whose column names end\n"
     "in their unit (velocity_fps or velocity_mps, depth_in or depth_m; optionally diameter_in, mass_g)."},
    {"materials", "wt materials [NAME]", "Prints the material library, or one entry, with sources."},
    {"mesh", "wt mesh [--unit mm|in|...] FILE.stl", "Checks an STL mesh; prints its mass properties and the case projectile."},
    {"sections", "wt sections", "Prints the table of result sections: stage, formats, keys with units."},
    {"study", "wt study STUDY.json [--table FILE.csv] [--workers N] [--resume]",
     "Runs a study (schema/study.schema.json) locally and prints its analysis JSON; --table writes the member table."},
    {"version", "wt version", "Prints the version and the commit built."},
};
#define N_COMMANDS (sizeof help_table / sizeof *help_table)

static const struct command_help *command_help_of(const char *name)
{
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (!strcmp(help_table[i].name, name)) return &help_table[i];
    return NULL;
}

/* The synopsis of cmd on stderr; exit status 64. */
static int usage(const char *cmd)
{
    fprintf(stderr, "usage: %s\n", command_help_of(cmd)->synopsis);
    return EXIT_USAGE;
}

static int print_help(const char *cmd)
{
    const struct command_help *h = cmd ? command_help_of(cmd) : NULL;
    if (h) {
        printf("usage: %s\n\n%s\n\nExit status: 0 success, 1 solver failure, 2 invalid input (a JSON error on stderr\n"
               "names the field by its JSON pointer), 64 usage.\n", h->synopsis, h->text);
        return 0;
    }
    printf("wt - woundtract: what a low-velocity fragment does to soft tissue\n\n");
    for (size_t i = 0; i < N_COMMANDS; i++) printf("  %s\n", help_table[i].synopsis);
    printf("\nwt COMMAND --help describes one command.\n");
    return 0;
}

static int is_help(const char *a) { return !strcmp(a, "--help") || !strcmp(a, "-h"); }

void print_error(const wt_error *e)
{
    json_t *o = json_pack("{s:{s:s,s:s,s:s}}", "error", "code", wt_status_code(e->status), "message",
                          e->message[0] ? e->message : wt_strerror(e->status), "path", e->path);
    char *t = json_dumps(o, JSON_COMPACT);
    fprintf(stderr, "%s\n", t ? t : "{\"error\":{\"code\":\"no-memory\"}}");
    free(t);
    json_decref(o);
}

/* Reads a whole file (or stdin for "-") up to max bytes. */
wt_status read_input(const char *path, size_t max, char **buf, size_t *len, wt_error *err)
{
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    if (!f) return wt_error_set(err, WT_EIO, "", "cannot open %s: %s", path, strerror(errno));
    size_t cap = 65536, n = 0;
    char *p = malloc(cap);
    wt_status s = WT_OK;
    while (p) {
        size_t got = fread(p + n, 1, cap - n, f);
        n += got;
        if (n > max) {
            s = wt_error_set(err, WT_ETOOBIG, "", "%s is over the limit of %zu bytes", path, max);
            break;
        }
        if (got == 0) break;
        if (n == cap) {
            char *q = realloc(p, cap * 2);
            if (!q) {
                free(p);
                p = NULL;
                break;
            }
            p = q;
            cap *= 2;
        }
    }
    if (ferror(f) && s == WT_OK) s = wt_error_set(err, WT_EIO, "", "error reading %s", path);
    if (f != stdin) fclose(f);
    if (!p && s == WT_OK) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
    if (s != WT_OK) {
        free(p);
        return s;
    }
    *buf = p;
    *len = n;
    return WT_OK;
}

int print_json(json_t *o)
{
    size_t n;
    char *t = wt_json_text(o, WT_JSON_INDENT(2), WT_REAL_SHORTEST, &n);
    int rc = t && fwrite(t, 1, n, stdout) == n && putchar('\n') != EOF ? 0 : 1;
    free(t);
    return rc;
}

/* Parses a case, first reading in its voxel file references (relative to path). */
static wt_status parse_case(const char *text, size_t len, const char *path, wt_case **c, wt_error *err)
{
    json_t *doc = len <= WT_CASE_MAX_BYTES ? json_loadb(text, len, JSON_REJECT_DUPLICATES, NULL) : NULL;
    if (!json_is_object(doc)) { /* let the library report it */
        json_decref(doc);
        return wt_case_parse(text, len, c, err);
    }
    wt_status s = wt_target_inline_files(doc, strcmp(path, "-") == 0 ? NULL : path, read_input, err);
    if (s == WT_OK) s = wt_case_from_json(doc, c, err);
    json_decref(doc);
    return s;
}

static int load_case(const char *path, wt_case **c)
{
    wt_error err = {0};
    char *buf;
    size_t len;
    if (read_input(path, WT_CASE_MAX_BYTES + 1, &buf, &len, &err) != WT_OK) {
        print_error(&err);
        return EXIT_INVALID;
    }
    wt_status s = parse_case(buf, len, path, c, &err);
    free(buf);
    if (s != WT_OK) {
        print_error(&err);
        return EXIT_INVALID;
    }
    return 0;
}

/* Writes one file of a time series into the directory ctx. */
static int write_file(void *ctx, const char *name, const char *data, size_t len)
{
    char path[4096];
    if ((size_t)snprintf(path, sizeof path, "%s/%s", (const char *)ctx, name) >= sizeof path) return -1;
    FILE *f = fopen(path, "wb");
    if (!f) return -1;
    int bad = fwrite(data, 1, len, f) != len;
    return fclose(f) != 0 || bad ? -1 : 0;
}

/* The files of an archive format into dir (made when missing). */
static int write_series(json_t *result, const char *section, int fmt, const char *dir)
{
    wt_error err = {0};
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        wt_error_set(&err, WT_EIO, "", "cannot make %s: %s", dir, strerror(errno));
        print_error(&err);
        return 1;
    }
    if (wt_report_files(result, section, (wt_format)fmt, write_file, (void *)dir, &err) != WT_OK) {
        print_error(&err);
        return err.status == WT_EIO ? 1 : EXIT_INVALID;
    }
    return 0;
}

/* Prints the result as asked: the whole document, one section in a format (written from the
 * result's typed results), or the summary. */
static int print_result(const wt_result *r, const char *section, int fmt, int units)
{
    char *buf = NULL;
    size_t len = 0;
    wt_error err = {0};
    json_t *doc = section && units < 0 ? NULL : wt_result_json(r);
    wt_status s = (units >= 0 || !section) && !doc ? wt_error_set(&err, WT_ENOMEM, "", "out of memory building the result")
                  : units >= 0     ? wt_report_summary(doc, (wt_unit_system)units, &buf, &err)
                  : section        ? wt_result_export(r, section, (wt_format)fmt, &buf, &len, &err)
                                   : WT_OK;
    if (s == WT_OK && !section && units < 0) return print_json(doc);
    if (s != WT_OK) {
        print_error(&err);
        return EXIT_INVALID;
    }
    if (units >= 0) len = strlen(buf);
    int rc = fwrite(buf, 1, len, stdout) == len ? 0 : 1;
    free(buf);
    return rc;
}

/* "penetration, body, ..." : the names of the result's sections (static buffer). */
static const char *section_list(void)
{
    static char list[256];
    size_t n = 0;
    list[0] = 0;
    for (size_t i = 0; wt_section_at(i) && n < sizeof list; i++)
        n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", i ? ", " : "", wt_section_at(i)->name);
    return list;
}

static int cmd_run(int argc, char **argv)
{
    const char *section = NULL, *format = "json", *path = NULL, *units = NULL, *dir = NULL;
    int summary = 0;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--section") == 0 && i + 1 < argc)
            section = argv[++i];
        else if (strcmp(argv[i], "--dir") == 0 && i + 1 < argc)
            dir = argv[++i];
        else if (strcmp(argv[i], "--format") == 0 && i + 1 < argc)
            format = argv[++i];
        else if (strcmp(argv[i], "--summary") == 0)
            summary = 1;
        else if (strcmp(argv[i], "--units") == 0 && i + 1 < argc)
            units = argv[++i];
        else if (!path)
            path = argv[i];
        else
            path = NULL, i = argc;
    }
    int fmt = wt_format_from_name(format);
    int usys = summary ? wt_unit_system_from_name(units ? units : "si") : -1;
    if (!path || fmt < 0 || (fmt != WT_FMT_JSON && !section) || (summary && (section || usys < 0)) || (units && !summary) ||
        (dir && fmt != WT_FMT_TAR))
        return usage("run");
    if (section) { /* the table of sections says what exists and which formats it offers */
        const wt_section *row = wt_section_find(section);
        wt_error err = {0};
        if (!row)
            wt_error_set(&err, WT_ENOTFOUND, "", "no result section '%s' (%s)", section, section_list());
        else if (!wt_section_offers(row, (wt_format)fmt))
            wt_error_set(&err, WT_EUNSUPPORTED, "", "format '%s' is not defined for the '%s' section", format, section);
        if (err.status != WT_OK) {
            print_error(&err);
            return EXIT_INVALID;
        }
    }
    wt_case *c;
    int rc = load_case(path, &c);
    if (rc) return rc;
    wt_progress pg;
    wt_progress_init(&pg);
    wt_result *r;
    wt_status s = wt_run(c, &r, &pg);
    wt_case_free(c);
    if (s != WT_OK) {
        print_error(&pg.err);
        return s == WT_EINVAL || s == WT_ERANGE || s == WT_EUNSUPPORTED ? EXIT_INVALID : 1;
    }
    rc = dir ? write_series(wt_result_json(r), section, fmt, dir) : print_result(r, section, fmt, usys);
    wt_result_free(r);
    return rc;
}

static int cmd_validate(int argc, char **argv)
{
    if (argc != 1) return usage("validate");
    wt_case *c;
    int rc = load_case(argv[0], &c);
    if (rc) return rc;
    rc = print_json(wt_case_resolved(c));
    wt_case_free(c);
    return rc;
}

static int cmd_calibrate(int argc, char **argv)
{
    const char *select = NULL, *path = NULL;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--select") == 0 && i + 1 < argc)
            select = argv[++i];
        else if (strncmp(argv[i], "--select=", 9) == 0)
            select = argv[i] + 9;
        else if (!path)
            path = argv[i];
        else {
            path = NULL;
            break;
        }
    }
    if (!path) return usage("calibrate");
    wt_error err = {0};
    char *buf;
    size_t len;
    if (read_input(path, 16u << 20, &buf, &len, &err) != WT_OK) {
        print_error(&err);
        return EXIT_INVALID;
    }
    wt_csv *t;
    wt_status s = wt_csv_parse(buf, len, &t, &err);
    free(buf);
    if (s != WT_OK) {
        print_error(&err);
        return EXIT_INVALID;
    }
    json_t *o;
    s = wt_calib_table(t, select, &o, &err);
    wt_csv_free(t);
    if (s != WT_OK) {
        print_error(&err);
        return s == WT_ENOCONV || s == WT_ESOLVER ? 1 : EXIT_INVALID;
    }
    int rc = print_json(o);
    json_decref(o);
    return rc;
}

static int cmd_materials(int argc, char **argv)
{
    if (argc > 1) return usage("materials");
    json_t *o;
    if (argc == 1) {
        const wt_material *m = wt_material_find(argv[0]);
        if (!m) {
            wt_error err = {0};
            wt_error_set(&err, WT_ENOTFOUND, "", "unknown material '%s'", argv[0]);
            print_error(&err);
            return EXIT_INVALID;
        }
        o = wt_material_to_json(m);
    } else {
        o = json_array();
        for (size_t i = 0; i < wt_material_count(); i++) json_array_append_new(o, wt_material_to_json(wt_material_at(i)));
    }
    int rc = print_json(o);
    json_decref(o);
    return rc;
}

/* An STL file (binary or ASCII) checked as a projectile surface; prints the projectile object
 * for a case (the file inline as base64: the server never reads files) and the mesh's volume
 * properties per unit density. */
static int cmd_mesh(int argc, char **argv)
{
    const char *unit = "m", *path = NULL;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--unit") == 0 && i + 1 < argc)
            unit = argv[++i];
        else if (!path)
            path = argv[i];
        else
            path = NULL, i = argc;
    }
    if (!path) return usage("mesh");
    wt_error err = {0};
    char *buf = NULL, why[160];
    size_t len = 0;
    double scale;
    wt_mesh *m = NULL;
    wt_mesh_properties mp;
    wt_status s = wt_unit_factor(unit, WT_DIM_LENGTH, &scale, why, sizeof why);
    if (s != WT_OK) wt_error_set(&err, s, "", "--unit: %s", why);
    if (s == WT_OK) s = read_input(path, (size_t)64 << 20, &buf, &len, &err);
    if (s == WT_OK) s = wt_mesh_from_stl(buf, len, scale, &m, &err);
    if (s == WT_OK) s = wt_mesh_properties_of(m, &mp, &err);
    char *b64 = s == WT_OK ? wt_base64_encode(buf, len) : NULL;
    if (s == WT_OK && !b64) s = wt_error_set(&err, WT_ENOMEM, "", "out of memory");
    if (s == WT_OK && strlen(b64) + 200 > WT_CASE_MAX_BYTES)
        s = wt_error_set(&err, WT_ETOOBIG, "", "as base64 the %zu-byte STL is over the case limit of %u bytes: decimate it",
                         len, WT_CASE_MAX_BYTES);
    int rc = EXIT_INVALID;
    if (s == WT_OK) {
        const double(*I)[3] = mp.inertia_per_density;
        const double *g = mp.center_of_mass;
        json_t *o = json_pack("{s:{s:s,s:{s:s,s:s}},s:I,s:I,s:f,s:f,s:[fff],s:f,s:[[fff][fff][fff]]}", "projectile", "shape",
                              "mesh", "mesh", "stl_base64", b64, "unit", unit, "vertices", (json_int_t)m->n_vertices,
                              "triangles", (json_int_t)m->n_triangles, "volume_m3", mp.volume, "area_m2", mp.area,
                              "center_of_mass_m", g[0], g[1], g[2], "presented_diameter_m", mp.presented_diameter,
                              "inertia_per_density_m5", I[0][0], I[0][1], I[0][2], I[1][0], I[1][1], I[1][2], I[2][0],
                              I[2][1], I[2][2]);
        rc = o ? print_json(o) : 1;
        json_decref(o);
    } else {
        print_error(&err);
    }
    free(b64);
    wt_mesh_free(m);
    free(buf);
    return rc;
}

/* The table of result sections (include/wt/result.h) as JSON. */
static int cmd_sections(int argc, char **argv)
{
    (void)argv;
    if (argc != 0) {
        fprintf(stderr, "usage: wt sections\n");
        return EXIT_USAGE;
    }
    json_t *a = json_array();
    for (size_t i = 0; wt_section_at(i); i++) {
        const wt_section *sec = wt_section_at(i);
        json_t *formats = json_array(), *keys = json_array();
        for (int f = 0; f < WT_FMT_COUNT; f++)
            if (wt_section_offers(sec, (wt_format)f)) json_array_append_new(formats, json_string(wt_format_names[f]));
        for (size_t k = 0; k < sec->n_keys; k++) {
            const wt_section_key *key = &sec->keys[k];
            json_array_append_new(keys, json_pack("{s:s,s:s?,s:s?}", "key", key->key, "unit", key->unit, "what", key->what));
        }
        json_array_append_new(a, json_pack("{s:s,s:s,s:b,s:o,s:o}", "name", sec->name, "stage", sec->stage, "output",
                                           sec->output, "formats", formats, "keys", keys));
    }
    int rc = print_json(a);
    json_decref(a);
    return rc;
}

int main(int argc, char **argv)
{
    wt_init();
    if (argc >= 2 && (is_help(argv[1]) || !strcmp(argv[1], "help"))) return print_help(argc >= 3 ? argv[2] : NULL);
    if (argc >= 3 && command_help_of(argv[1]))
        for (int i = 2; i < argc; i++)
            if (is_help(argv[i])) return print_help(argv[1]);
    if (argc >= 2 && strcmp(argv[1], "run") == 0) return cmd_run(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "validate") == 0) return cmd_validate(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "calibrate") == 0) return cmd_calibrate(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "materials") == 0) return cmd_materials(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "mesh") == 0) return cmd_mesh(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "sections") == 0) return cmd_sections(argc - 2, argv + 2);
    if (argc >= 2 && strcmp(argv[1], "study") == 0) return cmd_study(argc - 2, argv + 2);
    if (argc == 2 && (strcmp(argv[1], "version") == 0 || strcmp(argv[1], "--version") == 0)) {
        printf("wt %s (%s)\n", wt_version(), wt_git_commit());
        return 0;
    }
    fprintf(stderr, "usage: wt run|validate|calibrate|materials|mesh|version ... (wt --help)\n");
    for (size_t i = 0; i < N_COMMANDS; i++) fprintf(stderr, "  %s\n", help_table[i].synopsis);
    return EXIT_USAGE;
}
