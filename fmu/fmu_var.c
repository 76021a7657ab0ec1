/* fmu_var.c — filling a model's variable table (fmu_model.h). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmu_model.h"

void fmu_var(fmu_var_t *v, fmu_type_t type, fmu_causality_t c, const char *unit, double start,
             const char *description, const char *name_fmt, ...)
{
    memset(v, 0, sizeof *v);
    va_list ap;
    va_start(ap, name_fmt);
    vsnprintf(v->name, sizeof v->name, name_fmt, ap);
    va_end(ap);
    v->type = type;
    v->causality = c;
    v->unit = unit;
    v->start = start;
    v->description = description;
}

const char *fmu_str(const fmu_inst_t *fi, size_t vr)
{
    return (vr < fi->model->n_vars && fi->str[vr] != NULL) ? fi->str[vr] : "";
}

int fmu_rover_path(const fmu_inst_t *fi, const char *rover, char *path, size_t n)
{
    if (rover[0] == '\0') {
        return -1;
    }
    const size_t len = strlen(rover);
    if (strchr(rover, '/') != NULL || (len > 5 && strcmp(rover + len - 5, ".yaml") == 0)) {
        snprintf(path, n, "%s", rover);
    } else {
        snprintf(path, n, "%s/rovers/%s.yaml", fi->resources, rover);
    }
    return 0;
}
