/* body.h - projectile geometry: shape, mass properties, surface quadrature and key points.
 *
 * Body frame (DESIGN.md): for a sphere the origin is its centre; for a cylinder or cut cylinder
 * the origin is the centre of the flat (uncut) base, x along the axis toward the cut end, y
 * toward the long side of the cut; for a disc the origin is the centre of its mid-plane with x
 * along the axis (normal to its faces); a mesh keeps its own coordinates. All lengths in m,
 * masses in kg, angles in rad.
 *
 * Shapes (seed §1.1.1, §2.2.3, Figure 29):
 *   sphere        diameter.
 *   cylinder      diameter, length.
 *   cut_cylinder  diameter, length = the long side, and the cut: cut_angle λ with
 *                 tan λ = (long - short) / diameter, or short_length. The cut plane passes
 *                 through x = length on the long side (y = +a) and x = short on the short side
 *                 (y = -a); short = 0 is the full wedge of seed §2.2.3.
 *   disc          the platelet (class I, L/D -> 0): diameter D = 2a, thickness t = length, and
 *                 the irregular rim of seed §1 (user-specified mean amplitude δ =
 *                 edge_amplitude): r(φ) = a + δ g(φ) in the y-z plane (y = r cos φ, z = r sin φ),
 *                 g a fixed trigonometric profile (harmonics 3, 4, 5 and 7, see body.c) with zero
 *                 mean and mean |g| = 1, so that δ is exactly the mean of |r - a| and a the mean
 *                 radius; δ g must stay within a/2 of the circle. t > 0 is a thin prism whose
 *                 mass properties are exact for that thickness (t <= D/2, else use cylinder);
 *                 t = 0 (or NaN) is the L/D -> 0 limit itself: a lamina of two coincident faces,
 *                 no rim, whose mass must be given (its volume is zero).
 *   mesh          a closed triangulated surface (mesh.h), body frame = the mesh coordinates.
 */
#ifndef WT_BODY_H
#define WT_BODY_H

#include <stddef.h>

#include <wt/base.h>
#include <wt/mesh.h>
#include "vec3.h"

typedef enum wt_shape {
    WT_SHAPE_SPHERE,
    WT_SHAPE_DISC,
    WT_SHAPE_CYLINDER,
    WT_SHAPE_CUT_CYLINDER,
    WT_SHAPE_MESH,
    WT_SHAPE_COUNT
} wt_shape;

/* "sphere", "disc", ... (NULL-terminated, indexable by wt_shape). */
extern const char *const wt__shape_names[];

/* A sensible surface-element count for a 6-DOF solve (the case default), and the largest
 * accepted. */
#define WT_BODY_DEFAULT_ELEMENTS 2000
#define WT_BODY_MAX_ELEMENTS 200000

typedef struct wt_body_spec {
    wt_shape shape;
    double diameter;       /* m (not used by mesh) */
    double length;         /* m: cylinder length, cut cylinder long side, disc thickness */
    double cut_angle;      /* rad: cut cylinder, tan(cut_angle) = (long - short) / diameter */
    double edge_amplitude; /* m: disc, mean amplitude of the irregular boundary (0 or NaN: circular) */
    double mass;           /* kg; NaN when derived from density */
    double density;        /* kg/m3; NaN when derived from mass */
    const wt_mesh *mesh;   /* WT_SHAPE_MESH only, borrowed (the body keeps its own copy) */
    long surface_elements; /* requested number of surface quadrature elements (0: none, mass
                            * properties only; the count made is close to it, see body.c) */
    double short_length;   /* m: cut cylinder short side, used only when cut_angle is NaN */
} wt_body_spec;

/* One surface quadrature element: point on the surface and outward unit normal there (body
 * frame), exact area of its cell, and what the 6-DOF integrator needs for the moment of Eq.
 * (1-15): r = p - centre of mass, and r x n. */
typedef struct wt_surface_element {
    wt_vec3 p, n;
    double area;
    int face; /* which smooth face it belongs to (see wt__body_face_name) */
    wt_vec3 r, rxn;
} wt_surface_element;

/* Faces of the primitive shapes (the seed's S1-S4 of appendix D for the cut cylinder). A
 * mesh's faces are its triangles (face = triangle index). */
enum {
    WT_FACE_SPHERE = 0,
    WT_FACE_BASE = 0,     /* cylinder, cut cylinder: flat base x = 0, normal -x (seed S3) */
    WT_FACE_TOP = 1,      /* cylinder: flat end x = length, normal +x */
    WT_FACE_CUT = 1,      /* cut cylinder: the cut plane, normal (cos λ, -sin λ, 0) (seed S4) */
    WT_FACE_SIDE = 2,     /* cylinder: curved surface; cut cylinder: its uncut part, x <= short (S1) */
    WT_FACE_SIDE_CUT = 3, /* cut cylinder: the curved surface beyond x = short (seed S2) */
    WT_FACE_BACK = 0,     /* disc: face x = -t/2, normal -x */
    WT_FACE_FRONT = 1,    /* disc: face x = +t/2, normal +x */
    WT_FACE_RIM = 2       /* disc: the rim (absent when t = 0) */
};

typedef struct wt_body wt_body;

/* Builds the body: exact mass properties and the surface elements. Exactly one of mass and
 * density must be finite. Errors (err may be NULL; the path names the case field):
 * WT_EINVAL (missing or inconsistent field, invalid mesh), WT_ERANGE (a value outside its
 * range), WT_ETOOBIG (surface_elements, or a mesh's triangles, over WT_BODY_MAX_ELEMENTS: a mesh
 * gets at least one element per triangle), WT_EUNSUPPORTED (unknown
 * shape), WT_ENOMEM. *out is owned by the caller (wt__body_free). */
wt_status wt__body_create(const wt_body_spec *spec, wt_body **out, wt_error *err);
void wt__body_free(wt_body *b);

/* The spec as given, except: cut_angle resolved (from short_length when it was NaN),
 * edge_amplitude 0 instead of NaN, mesh pointing to the body's own copy. */
const wt_body_spec *wt__body_get_spec(const wt_body *b);
double wt__body_mass(const wt_body *b);     /* kg */
double wt__body_volume(const wt_body *b);   /* m3 (0 for the lamina) */
double wt__body_density(const wt_body *b);  /* kg/m3 (NaN for the lamina, whose volume is 0) */
double wt__body_surface_area(const wt_body *b); /* m2, exact */
wt_vec3 wt__body_center_of_mass(const wt_body *b); /* m, body frame */
/* Inertia about the centre of mass along the body axes, matrix form (Eq. 1-16: products of
 * inertia enter with a minus sign off the diagonal), kg m2. */
void wt__body_inertia(const wt_body *b, double inertia[3][3]);
/* Its inverse (1/(kg m2)). */
void wt__body_inertia_inverse(const wt_body *b, double inv[3][3]);
/* Principal moments (ascending, kg m2) and axes (axes[i] is the unit vector of moments[i] in
 * the body frame, right-handed set). WT_ESOLVER when the eigensolver fails. */
wt_status wt__body_principal(const wt_body *b, double moments[3], wt_vec3 axes[3]);
/* Area of the body's projection on the plane normal to its x axis (m2) and the diameter of the
 * circle of that area (m): the D of the seed's (D/D_r)^2 scaling (Table 1, Eq. 1-13). Sphere,
 * cylinder, cut cylinder: πa^2; disc: its face area; mesh: (1/2) ∫|n_x| dS, exact when every
 * line parallel to x crosses the surface at most twice (an upper bound otherwise). */
double wt__body_presented_area(const wt_body *b);
double wt__body_presented_diameter(const wt_body *b);
/* Largest distance from the centre of mass to a point of the body (m). */
double wt__body_bounding_radius(const wt_body *b);
/* Support function: the largest d.p over the points p of the body (body frame, d need not be a
 * unit vector); *pt (may be NULL) receives a point where it is reached. */
double wt__body_support(const wt_body *b, wt_vec3 d, wt_vec3 *pt);

/* Surface elements (borrowed array, n returned), grouped by face in face order. */
size_t wt__body_elements(const wt_body *b, const wt_surface_element **els);
/* Faces: their number, a name ("base", "cut", "side", "side_cut", "top", "sphere", "back",
 * "front", "rim", "triangle"), exact area (m2) and the range of their elements. An invalid face
 * gives NULL / NaN / an empty range. */
size_t wt__body_face_count(const wt_body *b);
const char *wt__body_face_name(const wt_body *b, int face);
double wt__body_face_area(const wt_body *b, int face);
void wt__body_face_elements(const wt_body *b, int face, size_t *first, size_t *count);

/* Key points used to trace the swept cavity (seed §2.2.4, Figure 31), body frame. The first
 * four lie in the plane z = 0 and are the seed's: for a cut cylinder the corners of the
 * longitudinal section, tip (length, a, 0), short corner (short, -a, 0), base short side
 * (0, -a, 0), base long side (0, a, 0), whose largest and smallest lateral coordinate give the
 * upper and lower traces (a cylinder: the same corners, "end_plus_y" ...); the next four are
 * the section corners in the plane y = 0 (cut ellipse at x = l_m), for a 3-D trace; a disc gives
 * its section corners the same way (front/back faces at x = ±t/2).
 * A sphere gives (±r, 0, 0), (0, ±r, 0), then (0, 0, ±r); a mesh the vertices extreme along
 * +x, +y, -x, -y, then +z, -z. */
size_t wt__body_key_points(const wt_body *b, const wt_vec3 **pts);
const char *wt__body_key_point_name(const wt_body *b, size_t i); /* NULL past the end */

/* A closed triangulated copy of the body's surface with `segments` divisions around the axis
 * (>= 8; a sphere also gets segments/2 latitude bands), vertices on the true surface (an
 * inscribed polyhedron), for output (STL, VTK) and for independent checks of the mass
 * properties. A mesh body returns a copy of its mesh. Errors: WT_EINVAL (segments < 8),
 * WT_EUNSUPPORTED (the zero-thickness lamina has no volume to enclose), WT_ENOMEM. */
wt_status wt__body_tessellate(const wt_body *b, int segments, wt_mesh **out);

/* The disc's rim radius r(φ) = a + δ g(φ) (m) and dr/dφ; for other shapes r = diameter/2, 0. */
double wt__body_disc_radius(const wt_body *b, double phi, double *dr_dphi);

#endif
