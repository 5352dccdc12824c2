/* export_pulse.c - the bleeding section as a Pulse scenario (Kitware's Pulse Physiology Engine
 * 4.2, pulse.cdm.bind.ScenarioData in src/schema/pulse/cdm/bind/Scenario.proto, JSON form):
 *
 *   {"Name", "Description", "PatientConfiguration": {"PatientFile": "StandardMale.json"},
 *    "AnyAction": [{"PatientAction": {"Hemorrhage": {"Compartment": "Aorta", "Type": "External",
 *                    "FlowRate": {"ScalarVolumePerTime": {"Value": mL/s, "Unit": "mL/s"}}}}},
 *                  {"AdvanceTime": {"Time": {"ScalarTime": {"Value": s, "Unit": "s"}}}}, ...,
 *                  the hemorrhage at 0 mL/s]}
 *
 * The physiology. The wound tract joins the left-ventricular cavity through the myocardium to
 * the pericardium. Into an intact pericardial sac the blood would stay in the chest and press on
 * the heart (tamponade): Pulse's PericardialEffusion, which fills the pericardium from ground (it
 * does not drain the circulation) and resets any rate above 1.0 mL/s to 1.0 mL/s
 * (CardiovascularModel::PericardialEffusion, src/cpp/engine/common/system/physiology/
 * CardiovascularModel.cpp). woundtract's bleeding flows against the pericardial_pressure_pa of
 * the case, 0 by default: the blood leaves the heart through a breached pericardium and is lost
 * to the circulation - a hemorrhage. Pulse's Hemorrhage has no heart compartment
 * (HemorrhageData.eCompartment in PatientActions.proto: Aorta, Brain, ..., VenaCava); the aorta
 * is the compartment at the ventricle's outflow pressure, so the default is "Aorta" (settable,
 * heart.pulse_compartment), External (Internal is for the abdominal compartments only). A
 * FlowRate (not a Severity) makes the hemorrhage a flow source of exactly that rate, not reduced
 * by falling pressure and not clamped (CardiovascularModel::Hemorrhage refuses only a negative
 * rate), so the computed rates are carried as they are.
 *
 * The stepping. Pulse's scenario executor (SEScenarioExec::ProcessActions, src/cpp/cdm/scenario/
 * SEScenarioExec.cpp) runs count = (int)((t + spare) / dt) steps of dt (1/50 s,
 * PulseConfiguration.cpp) for each AdvanceTime t, carrying the remainder to the next, and fails a
 * run whose final time differs from the sum of the advances. Each advance here is chosen so that
 * this rule gives exactly the interval's whole steps (the schedule of bleed_schedule.c), so every
 * rate acts for its steps and the run ends on time.
 */
#include <math.h>
#include <string.h>

#include "bleed_schedule.h"
#include <wt/jsontext.h>

static json_t *hemorrhage(const char *compartment, double rate_mlps)
{
    return json_pack("{s:{s:{s:s,s:s,s:{s:{s:f,s:s}}}}}", "PatientAction", "Hemorrhage", "Compartment", compartment, "Type",
                     "External", "FlowRate", "ScalarVolumePerTime", "Value", rate_mlps, "Unit", "mL/s");
}

/* The advance t (s) for which the executor's (int)((t + *spare) / dt) is exactly steps; updates
 * *spare as the executor does. */
static double advance_for(long steps, double dt, double *spare)
{
    double t = (double)steps * dt;
    for (int i = 0; i < 64 && (int)((t + *spare) / dt) < steps; i++) t = nextafter(t, INFINITY);
    for (int i = 0; i < 64 && (int)((t + *spare) / dt) > steps; i++) t = nextafter(t, 0.0);
    int count = (int)((t + *spare) / dt);
    *spare = t + *spare - count * dt;
    return t;
}

wt_status wt__export_pulse(const wt_bleed_src *v, char **buf, size_t *len, wt_error *err)
{
    wt_bleed_schedule sch;
    wt_status s = wt__bleed_schedule_make(v, &sch, err);
    if (s != WT_OK) return s;
    const char *comp = v->pulse_compartment ? v->pulse_compartment : "Aorta";
    const char *patient = v->pulse_patient_file ? v->pulse_patient_file : "StandardMale.json";
    json_t *doc = json_object(), *acts = json_array();
    json_object_set_new(doc, "Name", json_string("woundtract bleeding"));
    json_object_set_new(doc, "Description",
                        json_string("Bleeding through a wound tract of the left ventricle, as computed by woundtract: a "
                                    "Hemorrhage flow source at the mean flow over each interval of whole engine steps"));
    json_object_set_new(doc, "PatientConfiguration", json_pack("{s:s}", "PatientFile", patient));
    double spare = 0;
    for (size_t i = 0; i < sch.n; i++) {
        json_array_append_new(acts, hemorrhage(comp, sch.iv[i].rate * 1e6));
        double t = advance_for(sch.iv[i].steps, sch.dt, &spare);
        json_array_append_new(acts, json_pack("{s:{s:{s:{s:f,s:s}}}}", "AdvanceTime", "Time", "ScalarTime", "Value", t, "Unit", "s"));
    }
    json_array_append_new(acts, hemorrhage(comp, 0.0));
    json_object_set_new(doc, "AnyAction", acts);
    wt__bleed_schedule_free(&sch);
    char *text = wt_json_text(doc, WT_JSON_INDENT(1), WT_REAL_SHORTEST, NULL);
    json_decref(doc);
    if (!text) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    *buf = text;
    *len = strlen(text);
    return WT_OK;
}
