/*
 * fmu_xml_main.c — `fmu-xml-<model> [stop_s]`: prints the modelDescription.xml
 * of the model it is linked with (mk/fmu.mk links one per FMU), so make fmu
 * writes the description from the very table the binary uses.
 */
#include <stdio.h>
#include <stdlib.h>

#include "fmu_xml.h"

int main(int argc, char **argv)
{
    const double stop_s = argc > 1 ? atof(argv[1]) : 10.0;
    fmu_var_t *vars = calloc(fmu_model.n_vars, sizeof *vars);
    if (vars == NULL) {
        fprintf(stderr, "fmu-xml: out of memory\n");
        return 1;
    }
    fmu_model.describe(vars);
    const int rc = fmu_write_xml(&fmu_model, vars, stop_s, stdout);
    free(vars);
    return rc == 0 ? 0 : 1;
}
