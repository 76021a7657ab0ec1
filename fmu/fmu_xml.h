/* fmu_xml.h — modelDescription.xml from a model table (fmu_xml.c). */
#ifndef FMU_XML_H
#define FMU_XML_H

#include <stdio.h>

#include "fmu_model.h"

/* Writes the description of m (its table filled into vars) to fp. 0 or -1 (write error). */
int fmu_write_xml(const fmu_model_t *m, const fmu_var_t *vars, double stop_s, FILE *fp);

#endif /* FMU_XML_H */
