/* barrier.h - the perforation of a layer that is thin against the projectile: a membrane
 * (pericardium, fascia, skin) whose resistance is its failure in tension, not the flow of a
 * half-space that the retardation law of retard.h describes.
 *
 * Model (membrane failure, energy form). While the body is engaged with the layer, every
 * advancing element of its surface inside the layer carries a static pressure
 *     p_b = K sigma_u eps_f                                                      (B-1)
 * (sigma_u the tensile strength, eps_f the failure strain of the membrane; K dimensionless),
 * so a body of presented area A crossing a layer of thickness h spends the energy
 * E_b = p_b A h: the energy per unit presented area to perforate is
 *     e_b = E_b / A = K sigma_u eps_f h,                                          (B-2)
 * proportional to the work of fracture per unit membrane area (sigma_u eps_f h) with K the
 * ratio of the membrane area strained to failure to the presented area, times the fraction
 * sigma_u eps_f that the strain energy to failure of a J-shaped collagenous tissue is of
 * (for human skin, 3.6 MJ/m3 against 21.6 MPa x 0.54 = 11.7 MJ/m3: 0.31; Ni Annaidh et al.,
 * J Mech Behav Biomed Mater 5:139, 2012). Hence the perforation velocity
 *     v_b = sqrt(2 p_b h A / m)                                                   (B-3)
 * (the V50 law of the energy-density criterion, in sectional density m/A), and, by the energy
 * balance, the residual velocity v_r = sqrt(v^2 - v_b^2): the Lambert-Jonas form
 * v_r = a (v^p - v_b^p)^(1/p) with a = 1 and p = 2 (Lambert & Jonas, BRL-R-1852, 1976). A body
 * slower than v_b stops inside the layer at the depth h (v / v_b)^2.
 * K is fitted (least squares in velocity) to the perforation velocities of human skin by lead
 * projectiles of DiMaio et al. (J Forensic Sci 27:894, 1982) with the skin of the material
 * library; tests/validation/val_barrier.c repeats the fit and reports its errors.
 *
 * A material is a barrier when its `barrier` flag is set (the library's skin and pericardium);
 * the 1-D closed form gives the layer the law R = p_b A / m (alpha only), the rigid-body engine
 * gives each element inside it the pressure p_b, so a yawed body engages it partially. The
 * layers behind keep their half-space law.
 */
#ifndef WT_BARRIER_H
#define WT_BARRIER_H

#include "material.h"

/* K of (B-1), fitted to DiMaio et al. (1982): see val_barrier. */
#define WT_BARRIER_K 6.63

/* p_b of (B-1), Pa; NaN when the material lacks a tensile strength or failure strain. */
double wt__barrier_pressure(const wt_material *m);
/* e_b of (B-2), J/m2, for a layer of thickness h (m). */
double wt__barrier_energy_density(const wt_material *m, double h);
/* v_b of (B-3), m/s, for a body of mass m_kg and presented area area_m2. */
double wt__barrier_perforation_velocity(const wt_material *m, double h, double m_kg, double area_m2);
/* The residual velocity after perforation at speed v (0 when v <= v_b). */
double wt__barrier_residual_velocity(double v, double v_b);

#endif
