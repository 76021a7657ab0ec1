/*
 * fmi2_cs.c — the FMI 2.0 Co-Simulation C API of every ade-sil FMU, once, over
 * the model table of fmu_model.h. Compiled against the fmi2Functions.h that
 * the pinned fmpy package ships (mk/fmu.mk), not a committed copy.
 *
 * Life cycle (FMI 2.0 §2.2.1, §4.2.4): instantiated -> initialization mode
 * -> step mode -> terminated. Parameters may be set until
 * fmi2ExitInitializationMode, which calls the model's start; inputs at any
 * time before a step. A failed start or step puts the instance in the error
 * state (only free and reset are then accepted). Nothing here exits or
 * prints: every error goes to the importer's logger and is returned.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fmi2_comp.h"

void fmu_log(const comp_t *c, fmi2Status st, const char *fmt, ...)
{
    if (c == NULL || c->cb.logger == NULL || (st == fmi2OK && !c->logging)) {
        return;
    }
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* The message is passed as the format itself (importers written in other
     * languages often read only that argument), its own '%' doubled. */
    char fmt_safe[2 * sizeof buf];
    size_t k = 0;
    for (const char *p = buf; *p != '\0' && k + 2 < sizeof fmt_safe; p++) {
        fmt_safe[k++] = *p;
        if (*p == '%') {
            fmt_safe[k++] = '%';
        }
    }
    fmt_safe[k] = '\0';
    c->cb.logger(c->cb.componentEnvironment, c->name, st, st == fmi2OK ? "logAll" : "logStatusError",
                 fmt_safe);
}

/* "file:///a/b%20c/" or "file:/a/b" -> "/a/b c" (RFC 3986 percent-decoding). */
static int uri_to_path(const char *uri, char *out, size_t n)
{
    if (uri == NULL || strncmp(uri, "file:", 5) != 0) {
        return -1;
    }
    const char *p = uri + 5;
    if (strncmp(p, "//", 2) == 0) {
        p += 2;
        if (strncmp(p, "localhost", 9) == 0) {
            p += 9;
        }
    }
    size_t k = 0;
    for (; *p != '\0' && k + 1 < n; p++) {
        if (p[0] == '%' && isxdigit((unsigned char)p[1]) && isxdigit((unsigned char)p[2])) {
            char hex[3] = { p[1], p[2], '\0' };
            out[k++] = (char)strtol(hex, NULL, 16);
            p += 2;
        } else {
            out[k++] = *p;
        }
    }
    out[k] = '\0';
    while (k > 1 && out[k - 1] == '/') {
        out[--k] = '\0';
    }
    struct stat st;
    return (*p == '\0' && stat(out, &st) == 0 && S_ISDIR(st.st_mode)) ? 0 : -1;
}

static void set_starts(comp_t *c)
{
    fmu_inst_t *fi = &c->fi;
    for (size_t i = 0; i < fi->model->n_vars; i++) {
        const fmu_var_t *v = &fi->vars[i];
        fi->val[i] = v->start;
        if (v->type == FMU_STRING) {
            snprintf(fi->str[i], FMU_STR_MAX, "%s", v->start_str ? v->start_str : "");
        }
    }
    fi->time_s = 0.0;
}

static void free_comp(comp_t *c)
{
    if (c == NULL) {
        return;
    }
    fmu_inst_t *fi = &c->fi;
    if (fi->str != NULL) {
        for (size_t i = 0; i < fi->model->n_vars; i++) {
            free(fi->str[i]);
        }
    }
    free(fi->str);
    free(fi->val);
    free(fi->vars);
    free(c);
}

static comp_t *alloc_comp(const fmu_model_t *m)
{
    comp_t *c = calloc(1, sizeof *c);
    if (c == NULL) {
        return NULL;
    }
    c->fi.model = m;
    c->fi.vars = calloc(m->n_vars, sizeof *c->fi.vars);
    c->fi.val = calloc(m->n_vars, sizeof *c->fi.val);
    c->fi.str = calloc(m->n_vars, sizeof *c->fi.str);
    if (c->fi.vars == NULL || c->fi.val == NULL || c->fi.str == NULL) {
        free_comp(c);
        return NULL;
    }
    m->describe(c->fi.vars);
    for (size_t i = 0; i < m->n_vars; i++) {
        if (c->fi.vars[i].type == FMU_STRING && (c->fi.str[i] = calloc(1, FMU_STR_MAX)) == NULL) {
            free_comp(c);
            return NULL;
        }
    }
    return c;
}

/* ------------------------------------------------------------------ inquiry, logging */

const char *fmi2GetTypesPlatform(void)
{
    return fmi2TypesPlatform;
}

const char *fmi2GetVersion(void)
{
    return fmi2Version;
}

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    (void)n, (void)cats;
    if (comp == NULL) {
        return fmi2Error;
    }
    ((comp_t *)comp)->logging = on != fmi2False;
    return fmi2OK;
}

/* ------------------------------------------------------------------ life cycle */

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging)
{
    (void)visible;
    comp_t probe;
    memset(&probe, 0, sizeof probe);
    if (cb != NULL) {
        probe.cb = *cb;
    }
    snprintf(probe.name, sizeof probe.name, "%s", name ? name : "?");
    const fmu_model_t *m = &fmu_model;
    if (type != fmi2CoSimulation) {
        fmu_log(&probe, fmi2Error, "%s: only Co-Simulation is implemented", m->name);
        return NULL;
    }
    if (guid == NULL || strcmp(guid, m->guid) != 0) {
        fmu_log(&probe, fmi2Error, "%s: GUID %s is not this FMU's (%s)", m->name, guid ? guid : "(null)",
                m->guid);
        return NULL;
    }
    char path[FMU_STR_MAX];
    if (uri_to_path(resources, path, sizeof path) != 0) {
        fmu_log(&probe, fmi2Error, "%s: resource location %s is not a readable folder", m->name,
                resources ? resources : "(null)");
        return NULL;
    }
    comp_t *c = alloc_comp(m);
    if (c == NULL) {
        fmu_log(&probe, fmi2Error, "%s: out of memory", m->name);
        return NULL;
    }
    c->cb = probe.cb;
    snprintf(c->name, sizeof c->name, "%s", probe.name);
    snprintf(c->fi.resources, sizeof c->fi.resources, "%s", path);
    c->logging = logging != fmi2False;
    set_starts(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    comp_t *c = comp;
    if (c != NULL) {
        c->fi.model->stop(&c->fi);
        free_comp(c);
    }
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tol_on, fmi2Real tol, fmi2Real t0,
                               fmi2Boolean stop_on, fmi2Real t_stop)
{
    (void)tol_on, (void)tol, (void)stop_on, (void)t_stop;
    comp_t *c = comp;
    if (c == NULL || c->phase != PH_INSTANTIATED) {
        return fmi2Error;
    }
    if (t0 != 0.0) {
        fmu_log(c, fmi2Error, "start time %g: the model starts at t = 0", t0);
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    comp_t *c = comp;
    if (c == NULL || c->phase != PH_INSTANTIATED) {
        return fmi2Error;
    }
    c->phase = PH_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    comp_t *c = comp;
    if (c == NULL || c->phase != PH_INIT) {
        return fmi2Error;
    }
    char err[512] = "";
    if (c->fi.model->start(&c->fi, err, sizeof err) != 0) {
        fmu_log(c, fmi2Error, "%s", err);
        c->phase = PH_ERROR;
        return fmi2Error;
    }
    c->phase = PH_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    comp_t *c = comp;
    if (c == NULL || c->phase != PH_STEP) {
        return fmi2Error;
    }
    c->phase = PH_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    comp_t *c = comp;
    if (c == NULL) {
        return fmi2Error;
    }
    c->fi.model->stop(&c->fi);
    set_starts(c);
    c->phase = PH_INSTANTIATED;
    return fmi2OK;
}
