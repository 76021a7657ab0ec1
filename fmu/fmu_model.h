/*
 * fmu_model.h — what one FMI 2.0 Co-Simulation unit of ade-sil is: a
 * variable table and three functions (start, step, stop). fmi2_cs.c
 * implements the FMI C API once over this; fmu_xml.c writes
 * modelDescription.xml from the same table, so the description and the
 * binary cannot disagree.
 *
 * Value reference = index in the variable table. Every Real, Integer and
 * Boolean value of an instance lives in one array of doubles (val[vr]), every
 * String in str[vr]. Nothing is shared between instances (no globals), so an
 * FMU can be instantiated any number of times in one process.
 *
 * Each shared object links exactly one model and defines fmu_model; the
 * version script fmu/fmi2.map hides every symbol but the fmi2* ones, so two
 * FMUs in one process do not see each other's.
 */
#ifndef FMU_MODEL_H
#define FMU_MODEL_H

#include <stdbool.h>
#include <stddef.h>

typedef enum { FMU_REAL = 0, FMU_INTEGER, FMU_BOOLEAN, FMU_STRING } fmu_type_t;

typedef enum { FMU_PARAMETER = 0, FMU_INPUT, FMU_OUTPUT } fmu_causality_t;

#define FMU_NAME_MAX 64
#define FMU_STR_MAX  1024

typedef struct {
    char name[FMU_NAME_MAX];
    fmu_type_t type;
    fmu_causality_t causality;
    const char *unit;      /* Real only; NULL = none */
    double start;          /* parameters and inputs: start value; outputs: the value before start */
    const char *start_str; /* String parameters */
    const char *description;
} fmu_var_t;

struct fmu_inst;

typedef struct {
    const char *name; /* modelName and modelIdentifier */
    const char *guid;
    const char *description;
    size_t n_vars;
    /* Fills vars[0 .. n_vars-1] (value reference = index). */
    void (*describe)(fmu_var_t *vars);
    /* After the parameters are set (fmi2ExitInitializationMode): build the
     * model and write its initial outputs. 0, or -1 with one line in err. */
    int (*start)(struct fmu_inst *fi, char *err, size_t errlen);
    /* One communication step of ms whole milliseconds from the instance's
     * time. 0, or -1 with one line in err. */
    int (*step)(struct fmu_inst *fi, unsigned ms, char *err, size_t errlen);
    /* Frees what start made (safe after a failed or missing start). */
    void (*stop)(struct fmu_inst *fi);
} fmu_model_t;

/* One instance: the values, the resource folder, the model's own state. */
typedef struct fmu_inst {
    const fmu_model_t *model;
    fmu_var_t *vars;             /* the instance's copy of the table */
    double *val;                 /* n_vars */
    char **str;                  /* n_vars; NULL for non-strings */
    char resources[FMU_STR_MAX]; /* resources/ folder of the unzipped FMU, a plain path */
    double time_s;
    void *state; /* the model's */
} fmu_inst_t;

/* The one model of this shared object (plant_fmu.c, ade_fmu.c, rover_fmu.c). */
extern const fmu_model_t fmu_model;

/* Writes one table entry (name printf-style). */
void fmu_var(fmu_var_t *v, fmu_type_t type, fmu_causality_t c, const char *unit, double start,
             const char *description, const char *name_fmt, ...) __attribute__((format(printf, 7, 8)));

/* A String parameter, for a model's start: "" when unset. */
const char *fmu_str(const fmu_inst_t *fi, size_t vr);

/* The rover parameter as a file: a name is resources/rovers/<name>.yaml, a
 * value with '/' or ending in ".yaml" the path itself. -1 when empty. */
int fmu_rover_path(const fmu_inst_t *fi, const char *rover, char *path, size_t n);

#endif /* FMU_MODEL_H */
