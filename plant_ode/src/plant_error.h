/* plant_error.h — the error contract of plant.h in one place for the plant's sources. */
#ifndef PLANT_ERROR_H
#define PLANT_ERROR_H

#include <stddef.h>

/* Writes one formatted error line into err (when not NULL) and returns code. */
int plant_fail(char *err, size_t errlen, int code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif /* PLANT_ERROR_H */
