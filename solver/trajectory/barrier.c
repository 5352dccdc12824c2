/* barrier.c - the membrane-failure model of a thin layer (see barrier.h, Eq. B-1 to B-3). */
#include "barrier.h"

#include <math.h>

double wt__barrier_pressure(const wt_material *m)
{
    double s = m->prop[WT_MP_FAILURE_STRESS], e = m->prop[WT_MP_FAILURE_STRAIN];
    if (!(s > 0) || !(e > 0)) return NAN;
    return WT_BARRIER_K * s * e;
}

double wt__barrier_energy_density(const wt_material *m, double h) { return wt__barrier_pressure(m) * h; }

double wt__barrier_perforation_velocity(const wt_material *m, double h, double m_kg, double area_m2)
{
    return sqrt(2.0 * wt__barrier_energy_density(m, h) * area_m2 / m_kg);
}

double wt__barrier_residual_velocity(double v, double v_b) { return v > v_b ? sqrt(v * v - v_b * v_b) : 0.0; }
