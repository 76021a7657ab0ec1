/*
 * fmi2_values.c — getting and setting values, the communication step, and the
 * optional parts of FMI 2.0 Co-Simulation that these FMUs do not offer
 * (FMU state, directional derivatives, input derivatives, asynchronous steps:
 * canGetAndSetFMUstate etc. are false in modelDescription.xml, so a
 * conforming importer never calls them; they return fmi2Error).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fmi2_comp.h"

/* vr names a variable of type t that may be written now. */
static bool settable(comp_t *c, fmi2ValueReference vr, fmu_type_t t)
{
    const fmu_model_t *m = c->fi.model;
    if (vr >= m->n_vars || c->fi.vars[vr].type != t) {
        fmu_log(c, fmi2Error, "value reference %u is not a variable of that type", (unsigned)vr);
        return false;
    }
    const fmu_var_t *v = &c->fi.vars[vr];
    if (v->causality == FMU_OUTPUT ||
        (v->causality == FMU_PARAMETER && c->phase != PH_INSTANTIATED && c->phase != PH_INIT)) {
        fmu_log(c, fmi2Error, "%s cannot be set now", v->name);
        return false;
    }
    return true;
}

static bool gettable(comp_t *c, fmi2ValueReference vr, fmu_type_t t)
{
    if (vr >= c->fi.model->n_vars || c->fi.vars[vr].type != t) {
        fmu_log(c, fmi2Error, "value reference %u is not a variable of that type", (unsigned)vr);
        return false;
    }
    return true;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Real value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!gettable(c, vr[i], FMU_REAL)) {
            return fmi2Error;
        }
        value[i] = c->fi.val[vr[i]];
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Integer value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!gettable(c, vr[i], FMU_INTEGER)) {
            return fmi2Error;
        }
        value[i] = (fmi2Integer)c->fi.val[vr[i]];
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!gettable(c, vr[i], FMU_BOOLEAN)) {
            return fmi2Error;
        }
        value[i] = c->fi.val[vr[i]] != 0.0 ? fmi2True : fmi2False;
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2String value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!gettable(c, vr[i], FMU_STRING)) {
            return fmi2Error;
        }
        value[i] = c->fi.str[vr[i]];
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Real value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!settable(c, vr[i], FMU_REAL)) {
            return fmi2Error;
        }
        c->fi.val[vr[i]] = value[i];
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!settable(c, vr[i], FMU_INTEGER)) {
            return fmi2Error;
        }
        c->fi.val[vr[i]] = (double)value[i];
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!settable(c, vr[i], FMU_BOOLEAN)) {
            return fmi2Error;
        }
        c->fi.val[vr[i]] = value[i] != fmi2False ? 1.0 : 0.0;
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                         const fmi2String value[])
{
    comp_t *c = comp;
    for (size_t i = 0; c != NULL && i < n; i++) {
        if (!settable(c, vr[i], FMU_STRING)) {
            return fmi2Error;
        }
        snprintf(c->fi.str[vr[i]], FMU_STR_MAX, "%s", value[i] != NULL ? value[i] : "");
    }
    return c != NULL ? fmi2OK : fmi2Error;
}

/* ------------------------------------------------------------------ the step */

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean no_prior)
{
    (void)no_prior;
    comp_t *c = comp;
    if (c == NULL || c->phase != PH_STEP) {
        return fmi2Error;
    }
    const double ms = h * 1e3;
    const double whole = round(ms);
    if (!(whole >= 1.0) || fabs(ms - whole) > 1e-6 || fabs(t - c->fi.time_s) > 1e-6) {
        fmu_log(c, fmi2Error, "step of %g s at %g s: the step must be a whole number of ms from %g s", h, t,
                c->fi.time_s);
        return fmi2Error;
    }
    char err[512] = "";
    if (c->fi.model->step(&c->fi, (unsigned)whole, err, sizeof err) != 0) {
        fmu_log(c, fmi2Error, "%s", err);
        c->phase = PH_ERROR;
        return fmi2Error;
    }
    c->fi.time_s = t + h;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    (void)comp;
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    (void)comp, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    comp_t *c = comp;
    if (c == NULL || s != fmi2LastSuccessfulTime) {
        return fmi2Discard;
    }
    *value = c->fi.time_s;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)comp, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    (void)comp, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    (void)comp, (void)s, (void)value;
    return fmi2Discard;
}

/* ------------------------------------------------------------------ not offered */

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *st)
{
    (void)comp, (void)st;
    return fmi2Error;
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate st)
{
    (void)comp, (void)st;
    return fmi2Error;
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *st)
{
    (void)comp, (void)st;
    return fmi2Error;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate st, size_t *size)
{
    (void)comp, (void)st, (void)size;
    return fmi2Error;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate st, fmi2Byte buf[], size_t size)
{
    (void)comp, (void)st, (void)buf, (void)size;
    return fmi2Error;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte buf[], size_t size, fmi2FMUstate *st)
{
    (void)comp, (void)buf, (void)size, (void)st;
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                        fmi2Real dz[])
{
    (void)comp, (void)u, (void)nu, (void)z, (void)nz, (void)dv, (void)dz;
    return fmi2Error;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)comp, (void)vr, (void)n, (void)order, (void)value;
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)comp, (void)vr, (void)n, (void)order, (void)value;
    return fmi2Error;
}
