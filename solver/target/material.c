/* material.c - the material library (see material.h) and the reading of case materials.
 *
 * Basis of the numbers. The seed scales retardation coefficients with ratios of quasistatic
 * target properties (sections 1.1, 1.3, Table 1), so E, G and the viscosity below are
 * quasistatic for every soft material, taken from one source family where possible:
 *  - Gelatin E: the power law E = 277 kPa (c / 0.333)^n fitted through the two ends of the
 *    quasistatic compression series of Bonavia et al. (arXiv:2512.20502, 2025: 277 kPa at
 *    2:1 and 4.34 kPa at 20:1 water:gelatin by mass), n = ln(63.8)/ln(7.0) = 2.14, evaluated
 *    at the mass fraction c; the c^2 dependence agrees with the percolation exponent of about
 *    1.9-2 reported for gelatin gel rigidity.
 *  - Gelatin viscosity: 0.1 poise for 20% (seed Table 1); 10% and 15% scaled with the same
 *    power law (assumption: loss and storage moduli scale together).
 *  - Gelatin density: volume-additive mixing of water (998 kg/m3) and gelatin (1350 kg/m3).
 *  - Myocardium: failure stress 1.1 bar and strain 64% (seed section 1.2.2, after Yamada
 *    1970); E is the secant modulus to failure, 1.1 bar / 0.64.
 *  - Skin: human back skin in uniaxial tension, Ni Annaidh et al. (J Mech Behav Biomed Mater
 *    5:139-148, 2012, arXiv:1302.3022): initial slope 1.18 +- 0.88 MPa (E, low strain), linear-
 *    region modulus 83.3 +- 34.9 MPa (E_high_strain), UTS 21.6 +- 8.4 MPa, failure strain
 *    54 +- 17 %, strain energy to failure 3.6 +- 1.6 MJ/m3; density from the IT'IS database.
 *  - Pericardium: unfixed bovine 25-29 MPa and porcine 22-23 MPa tensile strength, adult bovine
 *    19.1 +- 2.2 MPa, calf 11.5 +- 4.6 MPa (as compiled by Sizeland et al., BioMed Res Int,
 *    2014); the failure strain, the toe and linear-region moduli are estimates of the
 *    order reported for collagenous membranes (marked so, with wide ranges).
 *  - Skin and pericardium are barriers (barrier.h): thin membranes perforated by tensile
 *    failure, not half-spaces.
 * The high-rate modulus of 20% gelatin (3.1e9 dyn/cm2 = 4.5e4 psi, seed Table 1 and appendix
 * M; Table 5 "Estimate" 3000 bar) is kept apart as E_dynamic for the stress-wave solvers.
 */
#include "material.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <wt/units.h>

typedef struct entry {
    wt_material m;
    const char *description;
    const char *source[WT_MP_COUNT];
    const char *basis[WT_MP_COUNT];
    double range[WT_MP_COUNT][2];  /* {0, 0}: none given */
    double thickness, thickness_range[2]; /* m, tissues only (0: none) */
    const char *thickness_source;
} entry;

#define NA NAN

static const char SRC_BONAVIA[] = "277 kPa (3c)^2.136: power law through Bonavia et al., arXiv:2512.20502 (2025), "
                                  "quasistatic compression";
static const char SRC_MIX[] = "volume-additive mixing of water (998 kg/m3) and gelatin (1350 kg/m3)";
static const char SRC_SEED_T5[] = "seed Table 5 (\"Estimate\" row) and appendix M";
static const char SRC_SEED_HR[] = "seed Table 1 / appendix M: 3.1e9 dyn/cm2 (4.5e4 psi)";
static const char SRC_DERIVED_G[] = "derived: E / (2 (1 + nu))";
static const char SRC_VISC_SCALED[] = "seed Table 1 (0.1 poise for 20%) times E/E(20%)";
static const char SRC_VISC_EQUIV[] = "equivalent viscosity: 0.1 poise (20% gelatin) times G/G(20% gelatin), "
                                     "seed section 1.3";
#define SRC_NIANNAIDH "Ni Annaidh et al., J Mech Behav Biomed Mater 5:139 (2012), mean +- sd"
static const char SRC_PERI_UTS[] = "unfixed porcine pericardium 22-23 MPa; range: calf 11.5 MPa to unfixed bovine "
                                   "29 MPa (compiled by Sizeland et al., BioMed Res Int, 2014)";
static const char SRC_PERI_H[] = "1.2 +- 0.5 mm by MRI (Sechtem et al., AJR 1986), 1.7-1.8 mm by CT, upper limit of "
                                 "normal 2 mm (Delille et al., Eur Radiol 9:1183, 1999)";
static const char SRC_GEL_FAIL[] = "seed section 2.2.6 (hydrocode correlation: failure stress 25 bar, "
                                   "principal strain 10-20%)";
/* Derived numbers are written out (tests/unit/test_material.c recomputes each from its
 * formula): gelatin E = 277e3 (3c)^2.136 Pa, density = 1/((1-c)/998 + c/1350), G = E/(2(1+nu)),
 * viscosity as the sources say. */
static const entry library[] = {
    {.m = {"gelatin-10", {1024.72, 21164.6, NA, 0.48, 7150.21, 0.0022751, 25e5, 0.15, NA}, 0},
     .description = "10% (by mass) ordnance gelatin",
     .source = {SRC_MIX, SRC_BONAVIA, "not known", SRC_SEED_T5, SRC_DERIVED_G, SRC_VISC_SCALED,
                "assumed as 20% gelatin", "assumed as 20% gelatin", "not known"},
     .basis = {"static", "quasistatic", "-", "high-rate", "quasistatic", "quasistatic", "high-rate", "high-rate", "-"}},
    {.m = {"gelatin-15", {1038.62, 50320.1, NA, 0.48, 17000.0, 0.00540917, 25e5, 0.15, NA}, 0},
     .description = "15% (by mass) ordnance gelatin",
     .source = {SRC_MIX, SRC_BONAVIA, "not known", SRC_SEED_T5, SRC_DERIVED_G, SRC_VISC_SCALED,
                "assumed as 20% gelatin", "assumed as 20% gelatin", "not known"},
     .basis = {"static", "quasistatic", "-", "high-rate", "quasistatic", "quasistatic", "high-rate", "high-rate", "-"}},
    {.m = {"gelatin-20", {1052.91, 93027.4, 3.1e8, 0.48, 31428.2, 0.01, 25e5, 0.15, NA}, 0},
     .description = "20% (by mass) ordnance gelatin: the seed's reference target",
     .source = {SRC_MIX, SRC_BONAVIA, SRC_SEED_HR, SRC_SEED_T5, SRC_DERIVED_G, "seed Table 1 (0.1 poise)",
                SRC_GEL_FAIL, SRC_GEL_FAIL, "not known"},
     .basis = {"static", "quasistatic", "high-rate", "high-rate", "quasistatic", "quasistatic", "high-rate",
               "high-rate", "-"}},
    {.m = {"myocardium", {1081.0, 171875.0, NA, 0.49, 57676.2, 0.0183517, 1.1e5, 0.64, NA}, 0},
     .description = "human left-ventricle myocardium (fibre direction)",
     .source = {"IT'IS Foundation tissue database v4.1 (heart muscle)",
                "secant modulus to failure, 1.1 bar / 0.64, from seed section 1.2.2 (Yamada 1970)", "not known",
                "assumed: nearly incompressible soft tissue", SRC_DERIVED_G, SRC_VISC_EQUIV,
                "seed section 1.2.2 (Yamada 1970, fibre direction, 20-29 year olds)",
                "seed section 1.2.2 (Yamada 1970)", "not known"},
     .basis = {"static", "quasistatic", "-", "quasistatic", "quasistatic", "quasistatic", "quasistatic",
               "quasistatic", "-"},
     .thickness = 10e-3, .thickness_range = {6e-3, 12e-3},
     .thickness_source = "LV wall 0.6-1.0 cm (Lang et al., JASE 28:1, 2015), CMR upper limit 12 mm"},
    {.m = {"pericardium", {1050.0, 2.0e6, NA, 0.45, 689655.0, 0.219439, 22e6, 0.30, 50e6}, 0, 1},
     .description = "fibrous (parietal) pericardium: a barrier membrane",
     .source = {"estimate: soft collagenous tissue",
                "estimate: compliant (toe) region of fibrous pericardium in uniaxial tension; the seed's "
                "Table 3 gives only the model form (linear, yield, strength)",
                "not known", "estimate", SRC_DERIVED_G, SRC_VISC_EQUIV, SRC_PERI_UTS,
                "estimate: order of the failure strains of unfixed pericardium in uniaxial tension",
                "estimate: tens of MPa in the linear (collagen-recruited) region"},
     .basis = {"static", "quasistatic", "-", "quasistatic", "quasistatic", "quasistatic", "quasistatic",
               "quasistatic", "quasistatic"},
     .range = {[WT_MP_E] = {0.5e6, 4e6}, [WT_MP_FAILURE_STRESS] = {11.5e6, 29e6},
               [WT_MP_FAILURE_STRAIN] = {0.20, 0.40}, [WT_MP_E_HIGH_STRAIN] = {20e6, 100e6}},
     .thickness = 1.5e-3, .thickness_range = {0.7e-3, 2.0e-3}, .thickness_source = SRC_PERI_H},
    {.m = {"skin", {1109.0, 1.18e6, NA, 0.48, 398649.0, 0.126844, 21.6e6, 0.54, 83.3e6}, 0, 1},
     .description = "human skin (dermis with epidermis), back, in uniaxial tension: a barrier membrane",
     .source = {"IT'IS Foundation tissue database v4.1 (skin)", SRC_NIANNAIDH " (initial slope)", "not known",
                "assumed: nearly incompressible soft tissue", SRC_DERIVED_G, SRC_VISC_EQUIV,
                SRC_NIANNAIDH " (ultimate tensile strength)", SRC_NIANNAIDH " (failure strain)",
                SRC_NIANNAIDH " (linear-region modulus)"},
     .basis = {"static", "quasistatic", "-", "quasistatic", "quasistatic", "quasistatic", "quasistatic",
               "quasistatic", "quasistatic"},
     .range = {[WT_MP_E] = {0.30e6, 2.06e6}, [WT_MP_FAILURE_STRESS] = {13.2e6, 30.0e6},
               [WT_MP_FAILURE_STRAIN] = {0.37, 0.71}, [WT_MP_E_HIGH_STRAIN] = {48.4e6, 118.2e6}},
     .thickness = 2.0e-3, .thickness_range = {1.5e-3, 2.5e-3},
     .thickness_source = "dermis about 2 mm ('Skin mechanics', ch. 16 of Biomechanics of Living Organs, "
                         "2017); the range is an estimate"},
    {.m = {"blood", {1060.0, 0.0, 0.0, 0.5, 0.0, 3.5e-3, 0.0, NA, NA}, 1},
     .description = "whole blood (Newtonian approximation)",
     .source = {"typical whole blood", "fluid", "fluid", "fluid (incompressible limit)", "fluid",
                "typical whole blood at high shear rate (3-4 mPa s)", "fluid", "not applicable", "fluid"},
     .basis = {"static", "-", "-", "-", "-", "quasistatic", "-", "-", "-"}},
    {.m = {"water", {998.2, 0.0, 0.0, 0.5, 0.0, 1.002e-3, 0.0, NA, NA}, 1},
     .description = "water at 20 C",
     .source = {"standard tables, 20 C", "fluid", "fluid", "fluid (incompressible limit)", "fluid",
                "standard tables, 20 C", "fluid", "not applicable", "fluid"},
     .basis = {"static", "-", "-", "-", "-", "static", "-", "-", "-"}},
    {.m = {"steel", {7850.0, 210e9, 210e9, 0.30, 80.7692e9, NA, 355e6, NA, NA}, 0},
     .description = "carbon steel (projectiles); the seed's Table 1 uses 8.0 g/cc",
     .source = {"EN 1993-1-1 section 3.2.6", "EN 1993-1-1 section 3.2.6", "EN 1993-1-1 section 3.2.6",
                "EN 1993-1-1 section 3.2.6", SRC_DERIVED_G, "not applicable", "EN 1993-1-1 Table 3.1 (S355)",
                "not applicable", "not applicable: linear elastic"},
     .basis = {"static", "static", "static", "static", "static", "-", "static", "-", "-"}},
    {.m = {"polypropylene", {905.0, 1.5e9, NA, 0.42, 528.169e6, NA, 33e6, NA, NA}, 0},
     .description = "polypropylene homopolymer (projectiles); the seed's section 1.1.3 uses 1 g/cc",
     .source = {"typical homopolymer (0.900-0.910 g/cm3)", "typical homopolymer (1.3-1.8 GPa)", "not known",
                "typical homopolymer", SRC_DERIVED_G, "not applicable", "typical tensile yield", "not applicable", "not applicable: linear elastic"},
     .basis = {"static", "static", "-", "static", "static", "-", "static", "-", "-"}},
};

#define N_LIB (sizeof library / sizeof library[0])

static const char *const material_names[N_LIB + 1] = {"gelatin-10", "gelatin-15", "gelatin-20", "myocardium",
                                                      "pericardium", "skin", "blood", "water", "steel",
                                                      "polypropylene", NULL};

static const char *const prop_keys[WT_MP_COUNT] = {"density", "E", "E_dynamic", "poisson", "shear_modulus",
                                                   "viscosity", "failure_stress", "failure_strain", "E_high_strain"};
static const wt_dim prop_dims[WT_MP_COUNT] = {WT_DIM_DENSITY, WT_DIM_PRESSURE, WT_DIM_PRESSURE, WT_DIM_NONE,
                                              WT_DIM_PRESSURE, WT_DIM_VISCOSITY, WT_DIM_PRESSURE, WT_DIM_NONE,
                                              WT_DIM_PRESSURE};

const char *wt__material_prop_key(wt_material_prop p) { return p < WT_MP_COUNT ? prop_keys[p] : NULL; }
wt_dim wt__material_prop_dim(wt_material_prop p) { return p < WT_MP_COUNT ? prop_dims[p] : WT_DIM_NONE; }
size_t wt_material_count(void) { return N_LIB; }
const char *const *wt_material_names(void) { return material_names; }
const wt_material *wt_material_at(size_t i) { return i < N_LIB ? &library[i].m : NULL; }

const wt_material *wt_material_find(const char *name)
{
    for (size_t i = 0; i < N_LIB; i++)
        if (strcmp(library[i].m.name, name) == 0) return &library[i].m;
    return NULL;
}

static const entry *entry_of(const wt_material *m)
{
    for (size_t i = 0; i < N_LIB; i++)
        if (strcmp(library[i].m.name, m->name) == 0) return &library[i];
    return NULL;
}

const char *wt_material_source(const wt_material *m, wt_material_prop p)
{
    const entry *e = entry_of(m);
    return e && p < WT_MP_COUNT ? e->source[p] : "case";
}

const char *wt_material_basis(const wt_material *m, wt_material_prop p)
{
    const entry *e = entry_of(m);
    return e && p < WT_MP_COUNT ? e->basis[p] : "-";
}

const char *wt_material_description(const wt_material *m)
{
    const entry *e = entry_of(m);
    return e ? e->description : "";
}

int wt_material_range(const wt_material *m, wt_material_prop p, double range[2])
{
    const entry *e = entry_of(m);
    if (!e || p >= WT_MP_COUNT || !(e->range[p][1] > e->range[p][0])) return 0;
    range[0] = e->range[p][0];
    range[1] = e->range[p][1];
    return 1;
}

int wt_material_thickness(const wt_material *m, double *typical, double range[2], const char **source)
{
    const entry *e = entry_of(m);
    if (!e || !(e->thickness > 0)) return 0;
    *typical = e->thickness;
    range[0] = e->thickness_range[0];
    range[1] = e->thickness_range[1];
    *source = e->thickness_source;
    return 1;
}
