/* material.h - the material library and per-case material properties (the library's API:
 * include/wt/materials.h).
 *
 * Each library entry gives density, Young's modulus on a quasistatic basis (the basis of the
 * seed's scaling method, which takes ratios of quasistatic properties between a target and
 * the reference target, sections 1.1 and 1.3), a high-rate modulus where one is known (the
 * stress-wave solvers need it), Poisson ratio, shear modulus, viscosity, failure stress and
 * strain, and the source of every number. A case may override any property.
 */
#ifndef WT_MATERIAL_H
#define WT_MATERIAL_H

#include <wt/base.h>
#include <wt/materials.h>
#include <wt/units.h>

/* Case keys of the properties ("density", "E", "E_dynamic", ...), with their dimensions. */
const char *wt__material_prop_key(wt_material_prop p);
wt_dim wt__material_prop_dim(wt_material_prop p);

/* A material given in a case is read by solver/input/material_case.c (wt__material_parse). */

#endif
