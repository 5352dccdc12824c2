/* waves_run.c - the stress-wave stage: picks the model that solves a wt_waves_spec, runs it
 * returning its wt_waves_out (solver/output/waves_json.c writes the `waves` section).
 *
 * One entry point per model (waves.h): plane_strain, plane_stress and pure_shear, with or
 * without radial segments (appendices G, K-C/D, M section 3) in waves_plane.c; plane_strain
 * with a circumferential inhomogeneity (appendix M section 2) in waves_circ.c; the finite
 * axisymmetric cylinder (section 2.3.2, appendices E, F, K, L) in waves_axisym.c; the acoustic
 * disk (appendix J) in waves_acoustic.c.
 */
#include "waves.h"

wt_waves_model_fn wt__waves_model_for(const wt_waves_spec *s)
{
    switch (s->model) {
    case WT_WAVES_PLANE_STRAIN:
        if (s->inhomogeneity == WT_INHOM_CIRCUMFERENTIAL) return wt__waves_circ_run;
        return s->load.release > 0 ? wt__waves_mixed_run : wt__waves_plane_run; /* NaN: no release */
    case WT_WAVES_PLANE_STRESS:
    case WT_WAVES_PURE_SHEAR: return s->inhomogeneity == WT_INHOM_CIRCUMFERENTIAL ? NULL : wt__waves_plane_run;
    case WT_WAVES_AXISYMMETRIC: return wt__waves_axisym_run;
    case WT_WAVES_ACOUSTIC: return wt__waves_acoustic_run;
    default: return NULL;
    }
}

wt_status wt__waves_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **result)
{
    *result = NULL;
    wt_waves_model_fn fn = wt__waves_model_for(s);
    if (!fn)
        return wt_error_set(wt_progress_error(pg), WT_EUNSUPPORTED, "/waves/model",
                            "no wave model solves this combination of model and inhomogeneity");
    wt_progress_report(pg, 0.0, "waves");
    wt_waves_out *out = NULL;
    wt_status st = fn(s, pg, &out);
    if (st != WT_OK) {
        wt__waves_out_free(out);
        if (wt_progress_error(pg) && wt_progress_error(pg)->status == WT_OK)
            wt_error_set(wt_progress_error(pg), st, "/waves", "%s", wt_strerror(st));
        return st;
    }
    wt_progress_report(pg, 1.0, "waves");
    *result = out;
    return WT_OK;
}
