/**
 * @file axis_params.h
 * @brief Every tunable of one actuator axis, their defaults for the DRV and
 *        STR actuators of the ADE, and their validation.
 *
 * The parameters are the rows of axis_param_table.h: this header makes the
 * axis_params_t fields and the axis_param_id_t constants of them. The struct
 * is deliberately flat (plain float / uint8_t / uint16_t fields and three
 * fixed-size arrays); params.h exposes it as the CAN parameter table.
 *
 * Units are in the names (and in the table). "Joint" side unless the name
 * says motor: positions in rad, rates in rad/s, accelerations in rad/s^2,
 * currents in A (motor current), times in s.
 *
 * Usage: axis_params_default() fills a valid set; change fields; call
 * axis_params_validate() (axis_init and axis_set_params do so too) - it
 * returns the first field out of range, AXIS_PARAM_OK when all are fine.
 */
#ifndef ADE_AXIS_PARAMS_H
#define ADE_AXIS_PARAMS_H

#include <stdint.h>

#include "axis_param_table.h"

/* Actuator kinds. DEP (deployment) would be added here with its own defaults. */
typedef enum {
    AXIS_KIND_DRV = 0, /* wheel drive, rate-controlled, motor-side encoder */
    AXIS_KIND_STR = 1  /* steering, position-controlled, pot + motor rate sensor */
} axis_kind_t;

/* Hardware maximum of the motor current command (shared actuator numbers). */
#define AXIS_MOTOR_CURRENT_MAX_A 1.5f

/* Points of the temperature table (linear interpolation, clamped outside). */
#define AXIS_TEMP_POINTS 3

/* One field per row of the table, in table order. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define AXIS_PARAMS_FIELD(e, id, field, ...) float field;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define AXIS_PARAMS_FIELD_INT(e, id, field, unit, check, min, max, drv, str, apply, type) type field;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define AXIS_PARAMS_FIELD_TEMP(e, id, field, ...) float field[AXIS_TEMP_POINTS];

typedef struct {
    AXIS_PARAM_TABLE(AXIS_PARAMS_FIELD, AXIS_PARAMS_FIELD_INT, AXIS_PARAMS_FIELD_TEMP)
} axis_params_t;

/* Field identifiers: the CAN identifier of each row (of its first value for a
 * temperature table). AXIS_PARAM_OK means "no field"; AXIS_PARAM_KIND, after
 * the table, is no CAN identifier. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define AXIS_PARAMS_ID(e, id, ...) e = (id),

typedef enum {
    AXIS_PARAM_OK = 0,
    AXIS_PARAM_TABLE(AXIS_PARAMS_ID, AXIS_PARAMS_ID, AXIS_PARAMS_ID)
        AXIS_PARAM_KIND /* the kind itself is not DRV or STR */
} axis_param_id_t;

/* Fills *p with the defaults of `kind` (see axis_params.c for how each was
 * derived). An unknown kind gets the STR set (the more constrained one) and
 * AXIS_PARAM_KIND is returned; otherwise AXIS_PARAM_OK. */
axis_param_id_t axis_params_default(axis_kind_t kind, axis_params_t *p);

/* Checks every field against its range (and the relations between fields,
 * e.g. default <= max) in table order; returns the first offending field or
 * AXIS_PARAM_OK. A non-finite float fails its check; the one field a kind
 * does not check (enc_jump_radps on STR, which has no encoder) is not read. */
axis_param_id_t axis_params_validate(axis_kind_t kind, const axis_params_t *p);

/* Limits every float field to the range of its row (as axis_params_validate
 * checks it; enc_jump_radps only on DRV), in table order. A set that
 * axis_params_validate accepts is left unchanged, bit for bit: this states the
 * invariant of an accepted set in code, where a static analyser (make prove,
 * firmware/DEVIATIONS.md "Absence of runtime errors") sees it, so that it
 * knows every divisor and factor of the derived values to be in range. */
void axis_params_bound(axis_kind_t kind, axis_params_t *p);

/*
 * Temperature-dependent currents at temp_c: linear interpolation in the
 * table, clamped to the end points outside it. A non-finite temperature uses
 * the middle break point (the nominal one), so a broken temperature reading
 * neither disables nor maximises the boost.
 */
void axis_params_temp_lookup(const axis_params_t *p, float temp_c, float *keepgoing_a, float *kick_a);

#endif /* ADE_AXIS_PARAMS_H */
