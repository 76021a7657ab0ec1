/*
 * axis_params.h - every tunable of one actuator axis, their defaults for the
 * DRV and STR actuators of the ADE, and their validation.
 *
 * The struct is deliberately flat (plain float / uint8_t / uint16_t fields and
 * three fixed-size arrays) so the node can expose it as a CAN parameter table
 * by offset; axis_param_id_t numbers the fields in declaration order for that
 * table and for validation reports.
 *
 * Units are in the names. "Joint" side unless the name says motor: positions
 * in rad, rates in rad/s, accelerations in rad/s^2, currents in A (motor
 * current), times in s.
 *
 * Usage: axis_params_default() fills a valid set; change fields; call
 * axis_params_validate() (axis_init and axis_set_params do so too) - it
 * returns the first field out of range, AXIS_PARAM_OK when all are fine.
 */
#ifndef ADE_AXIS_PARAMS_H
#define ADE_AXIS_PARAMS_H

#include <stdint.h>

/* Actuator kinds. DEP (deployment) would be added here with its own defaults. */
typedef enum {
    AXIS_KIND_DRV = 0, /* wheel drive, rate-controlled, motor-side encoder */
    AXIS_KIND_STR = 1  /* steering, position-controlled, pot + motor rate sensor */
} axis_kind_t;

/* Hardware maximum of the motor current command (shared actuator numbers). */
#define AXIS_MOTOR_CURRENT_MAX_A 1.5f

/* Points of the temperature table (linear interpolation, clamped outside). */
#define AXIS_TEMP_POINTS 3

typedef struct {
    /* --- command limits (a command's 0 means "use the default") */
    float rate_default_radps;   /* rate limit when a command gives 0 */
    float rate_max_radps;       /* largest rate a command may ask for */
    float accel_default_radps2; /* acceleration limit when a command gives 0 */
    float accel_max_radps2;     /* largest acceleration a command may ask for */
    float stop_decel_radps2;    /* deceleration of a controlled stop */
    float pos_min_rad;          /* STR: lowest position target (inside the hard stop) */
    float pos_max_rad;          /* STR: highest position target */
    /* --- controller (ctrl.h) */
    float kp_a_per_radps;
    float ki_a_per_rad;
    float kd_a_per_radps2;
    float w_rate;               /* lambda_rate (-) */
    float w_pos_per_s;          /* lambda_pos (1/s) */
    float rate_lpf_hz;          /* 0 = off */
    float pos_lpf_hz;           /* 0 = off */
    float integ_limit_a;
    float out_limit_a;
    float fb_w_rate;
    float fb_w_pos_per_s;
    float fb_deadband_radps;
    float kick_max_s;
    float kick_end_radps;
    uint8_t invert_output;      /* 0/1: motor wired with reversed polarity */
    uint8_t idle_bridge_off;    /* 0/1: at rest, switch the bridge off (detent holds) */
    /* --- arrival / rest detection */
    float in_pos_window_rad;    /* STR: |position error| counted as arrived */
    float rest_rate_radps;      /* |measured rate| counted as at rest */
    float settle_s;             /* arrived and at rest this long -> IDLE */
    /* --- monitors: condition must persist for the time before it latches */
    float fe_limit_rad;         /* following error |planned - measured position| */
    float fe_time_s;
    float stall_current_a;      /* |current command| counted as "at the limit" */
    float stall_rate_radps;     /* |measured rate| counted as "not moving" */
    float stall_time_s;
    float oc_limit_a;           /* |measured current| counted as over-current */
    float oc_time_s;
    float sensor_time_s;        /* pot range / encoder jump / overspeed flags */
    float overspeed_radps;      /* plausible |measured joint rate| */
    float enc_jump_radps;       /* DRV: one step's count change implying more is a glitch */
    /* --- sensor calibration (sensors.h) */
    float enc_counts_per_rev;   /* DRV: encoder counts per motor revolution */
    float gear_ratio;           /* motor turns per joint turn */
    float pot_zero_counts;      /* STR: ADC counts at 0 rad */
    float pot_rad_per_count;    /* STR: rad per ADC count (negative if reversed) */
    uint16_t pot_min_counts;    /* STR: lowest valid ADC reading */
    uint16_t pot_max_counts;    /* STR: highest valid ADC reading */
    float rate_sensor_radps_per_count; /* STR: motor-side rad/s per count */
    /* --- temperature-dependent currents (initialization logic) */
    float temp_c[AXIS_TEMP_POINTS];      /* strictly increasing break points, degC */
    float keepgoing_a[AXIS_TEMP_POINTS]; /* friction-boost current i_keepgoing */
    float kick_a[AXIS_TEMP_POINTS];      /* kick-start current */
    /* --- encoder plausibility against the back-EMF (DRV, axis.h Monitoring) */
    float winding_resistance_ohm; /* motor winding + bridge resistance R */
    float back_emf_vs_per_rad;    /* motor-side back-EMF constant k_e (= k_t in SI) */
    float emf_tol_radps;          /* joint side |emf rate - encoder rate| allowed; 0 = off */
    float emf_time_s;
} axis_params_t;

/* Field identifiers, in declaration order; AXIS_PARAM_OK means "no field". */
typedef enum {
    AXIS_PARAM_OK = 0,
    AXIS_PARAM_RATE_DEFAULT,
    AXIS_PARAM_RATE_MAX,
    AXIS_PARAM_ACCEL_DEFAULT,
    AXIS_PARAM_ACCEL_MAX,
    AXIS_PARAM_STOP_DECEL,
    AXIS_PARAM_POS_MIN,
    AXIS_PARAM_POS_MAX,
    AXIS_PARAM_KP,
    AXIS_PARAM_KI,
    AXIS_PARAM_KD,
    AXIS_PARAM_W_RATE,
    AXIS_PARAM_W_POS,
    AXIS_PARAM_RATE_LPF,
    AXIS_PARAM_POS_LPF,
    AXIS_PARAM_INTEG_LIMIT,
    AXIS_PARAM_OUT_LIMIT,
    AXIS_PARAM_FB_W_RATE,
    AXIS_PARAM_FB_W_POS,
    AXIS_PARAM_FB_DEADBAND,
    AXIS_PARAM_KICK_MAX,
    AXIS_PARAM_KICK_END,
    AXIS_PARAM_INVERT_OUTPUT,
    AXIS_PARAM_IDLE_BRIDGE_OFF,
    AXIS_PARAM_IN_POS_WINDOW,
    AXIS_PARAM_REST_RATE,
    AXIS_PARAM_SETTLE,
    AXIS_PARAM_FE_LIMIT,
    AXIS_PARAM_FE_TIME,
    AXIS_PARAM_STALL_CURRENT,
    AXIS_PARAM_STALL_RATE,
    AXIS_PARAM_STALL_TIME,
    AXIS_PARAM_OC_LIMIT,
    AXIS_PARAM_OC_TIME,
    AXIS_PARAM_SENSOR_TIME,
    AXIS_PARAM_OVERSPEED,
    AXIS_PARAM_ENC_JUMP,
    AXIS_PARAM_ENC_COUNTS_PER_REV,
    AXIS_PARAM_GEAR_RATIO,
    AXIS_PARAM_POT_ZERO,
    AXIS_PARAM_POT_RAD_PER_COUNT,
    AXIS_PARAM_POT_MIN,
    AXIS_PARAM_POT_MAX,
    AXIS_PARAM_RATE_SENSOR_SCALE,
    AXIS_PARAM_TEMP_C,
    AXIS_PARAM_KEEPGOING,
    AXIS_PARAM_KICK_CURRENT,
    AXIS_PARAM_WINDING_R,
    AXIS_PARAM_BACK_EMF,
    AXIS_PARAM_EMF_TOL,
    AXIS_PARAM_EMF_TIME,
    AXIS_PARAM_KIND,      /* the kind itself is not DRV or STR */
    AXIS_PARAM_COUNT
} axis_param_id_t;

/* Fills *p with the defaults of `kind` (see axis_params.c for how each was
 * derived). An unknown kind gets the STR set (the more constrained one) and
 * AXIS_PARAM_KIND is returned; otherwise AXIS_PARAM_OK. */
axis_param_id_t axis_params_default(axis_kind_t kind, axis_params_t *p);

/* Checks every field against its range (and the relations between fields,
 * e.g. default <= max); returns the first offending field or AXIS_PARAM_OK.
 * Non-finite floats always fail. */
axis_param_id_t axis_params_validate(axis_kind_t kind, const axis_params_t *p);

/*
 * Temperature-dependent currents at temp_c: linear interpolation in the
 * table, clamped to the end points outside it. A non-finite temperature uses
 * the middle break point (the nominal one), so a broken temperature reading
 * neither disables nor maximises the boost.
 */
void axis_params_temp_lookup(const axis_params_t *p, float temp_c, float *keepgoing_a,
                             float *kick_a);

#endif /* ADE_AXIS_PARAMS_H */
