/*
 * fmi2_comp.h — the fmi2Component of every ade-sil FMU (private to
 * fmi2_cs.c, the life cycle, and fmi2_values.c, values and steps).
 */
#ifndef FMI2_COMP_H
#define FMI2_COMP_H

#include <stdbool.h>

#include <fmi2Functions.h>
#include "fmu_model.h"

typedef enum { PH_INSTANTIATED = 0, PH_INIT, PH_STEP, PH_TERMINATED, PH_ERROR } phase_t;

typedef struct {
    fmu_inst_t fi;
    char name[FMU_NAME_MAX];
    fmi2CallbackFunctions cb;
    bool logging;
    phase_t phase;
} comp_t;

/* A message to the importer's logger (fmi2OK ones only with debug logging on). */
void fmu_log(const comp_t *c, fmi2Status st, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif /* FMI2_COMP_H */
