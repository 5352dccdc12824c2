/* circ_fe.h - the circumferential model (E(theta) = E (1 + sum c_l cos l theta), plane strain,
 * seed appendix M section 2) by nine-node finite elements in (r, theta) with the explicit
 * central-difference scheme (fe2d.h): the `finite_elements` method, beside the seed's Galerkin
 * method of circ.h.
 *
 * E(theta) and the uniform bore pressure are even in theta and periodic with 2 pi / g (g the gcd
 * of the orders l), so the field is symmetric about theta = 0 and theta = pi / g: the mesh covers
 * that sector with v = 0 on both edges, and a station elsewhere is mapped into it (v and tau_rt
 * change sign on reflection).
 */
#ifndef WT_WAVES_CIRC_FE_H
#define WT_WAVES_CIRC_FE_H

#include "waves.h"

/* The sector's half-width pi / g (rad) for the spec's modulation (a homogeneous cylinder: pi / 4). */
double wt__circ_fe_sector(const wt_waves_spec *s);

/* The WT_CIRC_NF histories (u, v, sigma_rr, sigma_tt, sigma_zz, tau_rt, sigma_tt_bc, as
 * wt__circ_history) of every station of s at the n_t times t on a mesh of n_radial x n_sector
 * elements (radial sizes graded 1:3 from the bore): out[(k * WT_CIRC_NF + m) * n_t + i].
 * *steps (may be NULL) receives the time steps taken. WT_EINVAL (mesh), WT_ENOMEM, WT_ECANCELED. */
wt_status wt__circ_fe_histories(const wt_waves_spec *s, int n_radial, int n_sector, const double *t, size_t n_t,
                               double *out, long *steps, wt_progress *pg);

#endif
