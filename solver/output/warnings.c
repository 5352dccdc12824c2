/* warnings.c - range checks behind the result's "warnings" list (see warnings.h).
 *
 * The ranges are those of the data behind the models, not physical limits (a case outside them
 * still runs; its answer is an extrapolation):
 *   velocity_outside_calibration  impact speed outside the speeds the retardation law was fitted
 *       to (the built-in reference: the 0.25 in steel spheres of seed Table 7, 185-1750 ft/s;
 *       a case's own calibration: its points' range);
 *   diameter_ratio  presented diameter / reference diameter outside 0.68-1.5, the span of the
 *       seed's sphere data (0.17 in to 0.375 in against the 0.25 in reference, section 1.3), over
 *       which the Table 1 scaling was checked;
 *   density_ratio  projectile density / reference density outside 0.8-1.25: every projectile of
 *       the seed's gelatin data is steel (ratio 1), so another density is untested scaling;
 *   depth_beyond_target  a depth beyond the target's extent along the line of flight, or for a
 *       semi-infinite target beyond the 20 in (0.508 m) gelatin blocks of the seed's tests.
 * Messages give the value and the range in SI and in the seed's units.
 */
#include "warnings.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include <wt/units.h>

#define DIAMETER_RATIO_LO 0.68
#define DIAMETER_RATIO_HI 1.5
#define DENSITY_RATIO_LO 0.8
#define DENSITY_RATIO_HI 1.25
#define SEED_BLOCK_M (20.0 * WT_INCH)

static void add(json_t *warnings, const char *code, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void add(json_t *warnings, const char *code, const char *path, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    json_array_append_new(warnings, json_pack("{s:s,s:s,s:s}", "code", code, "path", path, "message", msg));
}

static int outside(double x, double lo, double hi) { return isfinite(x) && (x < lo || x > hi); }

void wt__warnings_validity(const wt_validity *v, json_t *warnings)
{
    if (v->v_cal_hi > v->v_cal_lo && outside(v->velocity, v->v_cal_lo, v->v_cal_hi))
        add(warnings, "velocity_outside_calibration", "/impact/velocity",
            "impact speed %.4g m/s = %.4g ft/s is outside the %.4g-%.4g m/s (%.4g-%.4g ft/s) the retardation law was "
            "fitted to",
            v->velocity, v->velocity / WT_FOOT, v->v_cal_lo, v->v_cal_hi, v->v_cal_lo / WT_FOOT, v->v_cal_hi / WT_FOOT);
    double dr = v->diameter / v->ref_diameter;
    if (outside(dr, DIAMETER_RATIO_LO, DIAMETER_RATIO_HI))
        add(warnings, "diameter_ratio", "/projectile/diameter",
            "presented diameter %.4g m = %.4g in is %.3g times the reference's %.4g in; the scaling was checked from "
            "%.2g to %.2g times",
            v->diameter, v->diameter / WT_INCH, dr, v->ref_diameter / WT_INCH, DIAMETER_RATIO_LO, DIAMETER_RATIO_HI);
    double rr = v->density / v->ref_density;
    if (outside(rr, DENSITY_RATIO_LO, DENSITY_RATIO_HI))
        add(warnings, "density_ratio", "/projectile/density",
            "projectile density %.4g kg/m3 = %.4g g/cm3 is %.3g times the reference's %.4g g/cm3; the data behind the "
            "law are steel (%.2g to %.3g times is taken as tested)",
            v->density, v->density * 1e-3, rr, v->ref_density * 1e-3, DENSITY_RATIO_LO, DENSITY_RATIO_HI);
    double extent = isfinite(v->target_extent) ? v->target_extent : SEED_BLOCK_M;
    if (isfinite(v->depth) && v->depth > extent * (1 + 1e-9))
        add(warnings, "depth_beyond_target", "/penetration/depth_m",
            "depth %.4g m = %.4g in is beyond %s (%.4g m = %.4g in)", v->depth, v->depth / WT_INCH,
            isfinite(v->target_extent) ? "the target along the line of flight" : "the 20 in gelatin blocks of the seed's tests",
            extent, extent / WT_INCH);
}
