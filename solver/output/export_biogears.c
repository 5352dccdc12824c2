/* export_biogears.c - the bleeding section as a BioGears scenario (BioGears 8.x, the Scenario
 * element of share/xsd/cdm/Scenario.xsd, namespace uri:/mil/tatrc/physiology/datamodel):
 *
 *   <Scenario><Name/><Description/><InitialParameters><PatientFile>StandardMale.xml</PatientFile>
 *   </InitialParameters><Actions>
 *     <Action xsi:type="HemorrhageData" Compartment="Myocardium"><InitialRate value unit="mL/min"/></Action>
 *     <Action xsi:type="AdvanceTimeData"><Time value unit="s"/></Action> ... rate 0 ...</Actions></Scenario>
 *
 * The compartment must have a bleed path in BioGears' cardiovascular circuit (the path
 * "<Compartment>Bleed" that Cardiovascular::Hemorrhage looks up; the heart's is MyocardiumBleed,
 * from Myocardium1 to ground, BioGears.cpp), so the default is "Myocardium" (settable,
 * heart.compartment). InitialRate sets the bleed path's resistance once, from the pressure of
 * the compartment at that moment (Cardiovascular::Hemorrhage, projects/biogears/libBiogears/src/
 * engine/Systems/Cardiovascular.cpp); after that the flow follows the pressure. Every new
 * HemorrhageData clears the old one and sets the resistance again (PatientActions::UnMarshall in
 * src/io/cdm/PatientActions.cpp), so an action per interval of whole engine steps keeps the flow
 * at the computed rate to within the pressure change over one interval; a rate of 0 removes the
 * hemorrhage (SEHemorrhage::IsActive). A rate above the cardiac output is fatal to the engine.
 *
 * The stepping. BioGears' scenario executor (SEScenarioExec::RunActions, src/cdm/scenario/
 * SEScenarioExec.cpp) runs int(t / dt) + 1 steps of dt (1/50 s) for each AdvanceTime t, without
 * carrying a remainder: an interval of k steps is written as t = (k - 1/2) dt, which gives k.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bleed_schedule.h"
#include <wt/jsontext.h>

/* The XML-safe value of a name (may be NULL), or dflt. */
static const char *xml_name(const char *v, const char *dflt)
{
    const char *s = v ? v : dflt;
    if (!*s || strpbrk(s, "\"<>&'")) return dflt;
    return s;
}

static void hemorrhage(FILE *f, const char *comp, double rate_mlpmin)
{
    char v[32];
    wt_real_text(rate_mlpmin, WT_REAL_SHORTEST, v);
    fprintf(f, "    <Action xsi:type=\"HemorrhageData\" Compartment=\"%s\">\n      <InitialRate value=\"%s\" unit=\"mL/min\"/>\n"
               "    </Action>\n", comp, v);
}

wt_status wt__export_biogears(const wt_bleed_src *v, char **buf, size_t *len, wt_error *err)
{
    wt_bleed_schedule sch;
    wt_status s = wt__bleed_schedule_make(v, &sch, err);
    if (s != WT_OK) return s;
    const char *comp = xml_name(v->compartment, "Myocardium");
    const char *patient = xml_name(v->biogears_patient_file, "StandardMale.xml");
    FILE *f = open_memstream(buf, len);
    if (!f) {
        wt__bleed_schedule_free(&sch);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<Scenario xmlns=\"uri:/mil/tatrc/physiology/datamodel\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n"
               "  <Name>woundtract bleeding</Name>\n"
               "  <Description>Bleeding through a wound tract of the left ventricle, as computed by woundtract: a hemorrhage "
               "at the mean flow over each interval of whole engine steps</Description>\n"
               "  <InitialParameters>\n    <PatientFile>%s</PatientFile>\n  </InitialParameters>\n  <Actions>\n", patient);
    for (size_t i = 0; i < sch.n; i++) {
        hemorrhage(f, comp, sch.iv[i].rate * 6e7);
        char t[32];
        wt_real_text(((double)sch.iv[i].steps - 0.5) * sch.dt, WT_REAL_SHORTEST, t);
        fprintf(f, "    <Action xsi:type=\"AdvanceTimeData\">\n      <Time value=\"%s\" unit=\"s\"/>\n    </Action>\n", t);
    }
    hemorrhage(f, comp, 0.0);
    fprintf(f, "  </Actions>\n</Scenario>\n");
    wt__bleed_schedule_free(&sch);
    if (fclose(f) != 0) {
        free(*buf);
        *buf = NULL;
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    return WT_OK;
}
