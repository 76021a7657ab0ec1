/*
 * fmu_xml.c — modelDescription.xml of an ade-sil FMU, written from its model
 * table (FMI 2.0 §2.2): the unit definitions of every unit the table uses,
 * one ScalarVariable per entry (value reference = index), and the model
 * structure. Outputs are computed from the state at the communication point
 * (no direct feed-through in any of these FMUs), hence empty dependencies.
 */
#include "fmu_xml.h"

#include <string.h>

/* SI base-unit exponents of the units the models use. */
static const struct {
    const char *name;
    const char *base;
} units[] = {
    { "A", "A=\"1\"" },
    { "V", "kg=\"1\" m=\"2\" s=\"-3\" A=\"-1\"" },
    { "m", "m=\"1\"" },
    { "m/s", "m=\"1\" s=\"-1\"" },
    { "rad", "rad=\"1\"" },
    { "rad/s", "rad=\"1\" s=\"-1\"" },
    { "rad/s2", "rad=\"1\" s=\"-2\"" },
    { "N", "kg=\"1\" m=\"1\" s=\"-2\"" },
    { "N.m", "kg=\"1\" m=\"2\" s=\"-2\"" },
    { "s", "s=\"1\"" },
    { "degC", "K=\"1\" offset=\"273.15\"" },
};

static bool unit_used(const fmu_var_t *v, size_t n, const char *u)
{
    for (size_t i = 0; i < n; i++) {
        if (v[i].unit != NULL && strcmp(v[i].unit, u) == 0) {
            return true;
        }
    }
    return false;
}

static void write_units(FILE *fp, const fmu_var_t *v, size_t n)
{
    fprintf(fp, "  <UnitDefinitions>\n");
    for (size_t k = 0; k < sizeof units / sizeof units[0]; k++) {
        if (unit_used(v, n, units[k].name)) {
            fprintf(fp, "    <Unit name=\"%s\"><BaseUnit %s/></Unit>\n", units[k].name, units[k].base);
        }
    }
    fprintf(fp, "  </UnitDefinitions>\n");
}

static const char *type_tag(fmu_type_t t)
{
    switch (t) {
    case FMU_INTEGER:
        return "Integer";
    case FMU_BOOLEAN:
        return "Boolean";
    case FMU_STRING:
        return "String";
    case FMU_REAL:
    default:
        return "Real";
    }
}

static void write_start(FILE *fp, const fmu_var_t *v)
{
    switch (v->type) {
    case FMU_INTEGER:
        fprintf(fp, " start=\"%ld\"", (long)v->start);
        break;
    case FMU_BOOLEAN:
        fprintf(fp, " start=\"%s\"", v->start != 0.0 ? "true" : "false");
        break;
    case FMU_STRING:
        fprintf(fp, " start=\"%s\"", v->start_str ? v->start_str : "");
        break;
    case FMU_REAL:
    default:
        fprintf(fp, " start=\"%.17g\"", v->start);
        break;
    }
}

static void write_variable(FILE *fp, const fmu_var_t *v, size_t vr)
{
    static const char *const caus[] = { "parameter", "input", "output" };
    const char *var =
        v->causality == FMU_PARAMETER ? "fixed" : (v->type == FMU_REAL ? "continuous" : "discrete");
    fprintf(fp,
            "    <!-- %zu -->\n    <ScalarVariable name=\"%s\" valueReference=\"%zu\" causality=\"%s\" "
            "variability=\"%s\"%s",
            vr + 1, v->name, vr, caus[v->causality], var,
            v->causality == FMU_PARAMETER ? " initial=\"exact\""
                                          : (v->causality == FMU_OUTPUT ? " initial=\"calculated\"" : ""));
    if (v->description != NULL) {
        fprintf(fp, " description=\"%s\"", v->description);
    }
    fprintf(fp, ">\n      <%s", type_tag(v->type));
    if (v->type == FMU_REAL && v->unit != NULL) {
        fprintf(fp, " unit=\"%s\"", v->unit);
    }
    if (v->causality != FMU_OUTPUT) {
        write_start(fp, v);
    }
    fprintf(fp, "/>\n    </ScalarVariable>\n");
}

static void write_structure(FILE *fp, const fmu_var_t *v, size_t n)
{
    fprintf(fp, "  <ModelStructure>\n    <Outputs>\n");
    for (size_t i = 0; i < n; i++) {
        if (v[i].causality == FMU_OUTPUT) {
            fprintf(fp, "      <Unknown index=\"%zu\" dependencies=\"\"/>\n", i + 1);
        }
    }
    fprintf(fp, "    </Outputs>\n    <InitialUnknowns>\n");
    for (size_t i = 0; i < n; i++) {
        if (v[i].causality == FMU_OUTPUT) {
            fprintf(fp, "      <Unknown index=\"%zu\"/>\n", i + 1);
        }
    }
    fprintf(fp, "    </InitialUnknowns>\n  </ModelStructure>\n");
}

int fmu_write_xml(const fmu_model_t *m, const fmu_var_t *vars, double stop_s, FILE *fp)
{
    fprintf(fp,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"%s\" guid=\"%s\"\n"
            "  description=\"%s\" generationTool=\"ade-sil fmu-xml\" variableNamingConvention=\"flat\"\n"
            "  numberOfEventIndicators=\"0\">\n"
            "  <CoSimulation modelIdentifier=\"%s\" canHandleVariableCommunicationStepSize=\"true\"\n"
            "    canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\"\n"
            "    canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\"\n"
            "    providesDirectionalDerivative=\"false\"/>\n",
            m->name, m->guid, m->description, m->name);
    write_units(fp, vars, m->n_vars);
    fprintf(fp, "  <DefaultExperiment startTime=\"0\" stopTime=\"%g\" stepSize=\"0.001\"/>\n", stop_s);
    fprintf(fp, "  <ModelVariables>\n");
    for (size_t i = 0; i < m->n_vars; i++) {
        write_variable(fp, &vars[i], i);
    }
    fprintf(fp, "  </ModelVariables>\n");
    write_structure(fp, vars, m->n_vars);
    fprintf(fp, "</fmiModelDescription>\n");
    return ferror(fp) ? -1 : 0;
}
