/**
 * @file axis_param_table.h
 * @brief The axis parameter table: one line per tunable of an actuator axis.
 *
 * Everything about an axis parameter is written here once; axis_params.h
 * makes the axis_params_t fields and the axis_param_id_t constants of it,
 * axis_params.c the defaults and the range checks, params.c the CAN access
 * (PARAM_READ / PARAM_WRITE) and the names, axis.c the apply step. Adding a
 * parameter is one line here (with the next free CAN identifier, at the end)
 * plus its test.
 *
 * Rows (a table of function-like macros, DEVIATIONS.md D-005):
 *   F(enum, id, field, unit, check, min, max, drv, str, apply)        float
 *   I(enum, id, field, unit, check, min, max, drv, str, apply, type)  integer
 *   T(enum, id, field, unit, check, min, max, drv0..2, str0..2)       float
 *     temperature table of AXIS_TEMP_POINTS values at the break points temp_c
 *     (identifiers id .. id + 2, names field_0 .. field_2)
 * Columns:
 *   enum   the axis_param_id_t constant (validation reports, tm.config_error)
 *   id     the CAN parameter identifier (ParamId of PARAM_READ / PARAM_WRITE):
 *          on the bus, so it never changes once given
 *   field  the axis_params_t field; params_name() returns it as a string,
 *          which the rover files' firmware: overrides and ground tools use
 *   unit   documentation ("-" for a ratio, "0/1" for a flag)
 *   check  the range rule (axis_params.c), on the value x:
 *            CHK_IN           min <= x <= max
 *            CHK_ABOVE        min <  x <= max
 *            CHK_UPTO         x <= max (unsigned fields; min is 0)
 *            CHK_EITHER_SIGN  min <= x <= max or -max <= x <= -min
 *            CHK_DRV_ABOVE    min <  x <= max on a DRV axis; STR: not used
 *            CHK_WEIGHTED     CHK_IN, and w_rate + x > 0
 *            CHK_RISING       (T) each value CHK_IN, increasing by at least
 *                             0.1 (the interpolation divides by the step)
 *            CHK_EACH_IN      (T) each value CHK_IN
 *          Any comparison with NaN fails, so a non-finite value is refused.
 *   min, max  the bounds; an expression may use the kind and the fields of
 *          rows above it (p->...): such a relation ("default <= max") keeps
 *          the dependent field after the one it depends on
 *   drv, str  the defaults of the DRV and the STR actuator (axis_params.c
 *          explains how they were found); an expression may use the rows
 *          above it (p->...)
 *   apply  what axis_set_params / axis_init do with it (axis.c apply_params):
 *            APPLY_CTRL       copied to the controller (ctrl_config_t field of
 *                             the same name); APPLY_CTRL_FLAG as a bool
 *            APPLY_CAL        copied to the sensor calibration (sensors_cal_t)
 *            APPLY_NONE       read where it is used, or derived in apply_params
 *   type   the C type of an integer field (the write takes whole numbers up to
 *          max, which is a constant for these rows)
 *
 * Order: the rows are validated in table order and axis_params_validate
 * reports the first one out of range. A field whose bounds are another
 * field comes after it, which is why a few identifiers are out of sequence
 * (rate_max before rate_default, out_limit before integ_limit, enc_jump
 * after the encoder and gear it is checked against).
 */
#ifndef ADE_AXIS_PARAM_TABLE_H
#define ADE_AXIS_PARAM_TABLE_H

/* Physical lower ends of ranges that are divisors (issue 19, make prove):
 * above 0 a subnormal value was accepted, and its reciprocal overflowed.
 * An acceleration's step change a*dt (1 ms) stays a normal float well above
 * 0; the back-EMF constant of the motor is 0.030 V.s/rad, 300 times this. */
#define AXIS_ACCEL_MIN_RADPS2 1.0e-3f
#define AXIS_BACK_EMF_MIN_VS  1.0e-4f
/* Upper ends of the encoder resolution and the gear ratio, which the encoder
 * alias limit divides by (axis_params.c). */
#define AXIS_ENC_COUNTS_MAX 1.0e6f
#define AXIS_GEAR_RATIO_MAX 1.0e5f

/* One row per parameter, its columns aligned: */
/* clang-format off */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define AXIS_PARAM_TABLE(F, I, T) \
    /* --- command limits (a command's 0 means "use the default") */ \
    F(AXIS_PARAM_RATE_MAX,           2U, rate_max_radps,       "rad/s",     CHK_ABOVE,   0.0f, 10.0f, 1.0f, 0.6f, APPLY_NONE) \
    F(AXIS_PARAM_RATE_DEFAULT,       1U, rate_default_radps,   "rad/s",     CHK_ABOVE,   0.0f, p->rate_max_radps, 1.0f, 0.4f, APPLY_NONE) \
    F(AXIS_PARAM_ACCEL_MAX,          4U, accel_max_radps2,     "rad/s^2",   CHK_ABOVE,   AXIS_ACCEL_MIN_RADPS2, 100.0f, 2.0f, 1.0f, APPLY_NONE) \
    F(AXIS_PARAM_ACCEL_DEFAULT,      3U, accel_default_radps2, "rad/s^2",   CHK_ABOVE,   AXIS_ACCEL_MIN_RADPS2, p->accel_max_radps2, 0.5f, 0.3f, APPLY_NONE) \
    F(AXIS_PARAM_STOP_DECEL,         5U, stop_decel_radps2,    "rad/s^2",   CHK_ABOVE,   AXIS_ACCEL_MIN_RADPS2, p->accel_max_radps2, 0.5f, 0.3f, APPLY_NONE) \
    /* STR: 50 mrad inside the +-1.75 rad hard stop; DRV: unused, kept valid */ \
    F(AXIS_PARAM_POS_MIN,            6U, pos_min_rad,          "rad",       CHK_IN,      -pos_limit_rad(kind), pos_limit_rad(kind), -3.0f, -1.70f, APPLY_NONE) \
    F(AXIS_PARAM_POS_MAX,            7U, pos_max_rad,          "rad",       CHK_ABOVE,   p->pos_min_rad, pos_limit_rad(kind), 3.0f, 1.70f, APPLY_NONE) \
    /* --- controller (ctrl.h) */ \
    F(AXIS_PARAM_KP,                 8U, kp_a_per_radps,       "A/(rad/s)", CHK_IN,      0.0f, 1000.0f, 3.0f, 1.5f, APPLY_CTRL) \
    F(AXIS_PARAM_KI,                 9U, ki_a_per_rad,         "A/rad",     CHK_IN,      0.0f, 1000.0f, 15.0f, 7.5f, APPLY_CTRL) \
    F(AXIS_PARAM_KD,                10U, kd_a_per_radps2,      "A/(rad/s^2)", CHK_IN,    0.0f, 1000.0f, 0.0f, 0.0f, APPLY_CTRL) \
    F(AXIS_PARAM_W_RATE,            11U, w_rate,               "-",         CHK_IN,      0.0f, 1000.0f, 1.0f, 1.0f, APPLY_CTRL) \
    F(AXIS_PARAM_W_POS,             12U, w_pos_per_s,          "1/s",       CHK_WEIGHTED, 0.0f, 1000.0f, 5.0f, 5.0f, APPLY_CTRL) \
    F(AXIS_PARAM_RATE_LPF,          13U, rate_lpf_hz,          "Hz",        CHK_IN,      0.0f, AXIS_LPF_MAX_HZ, 0.0f, 0.0f, APPLY_CTRL) /* 0 = off */ \
    F(AXIS_PARAM_POS_LPF,           14U, pos_lpf_hz,           "Hz",        CHK_IN,      0.0f, AXIS_LPF_MAX_HZ, 0.0f, 0.0f, APPLY_CTRL) /* 0 = off */ \
    F(AXIS_PARAM_OUT_LIMIT,         16U, out_limit_a,          "A",         CHK_ABOVE,   0.0f, AXIS_MOTOR_CURRENT_MAX_A, AXIS_MOTOR_CURRENT_MAX_A, AXIS_MOTOR_CURRENT_MAX_A, APPLY_CTRL) \
    F(AXIS_PARAM_INTEG_LIMIT,       15U, integ_limit_a,        "A",         CHK_IN,      0.0f, p->out_limit_a, AXIS_MOTOR_CURRENT_MAX_A, AXIS_MOTOR_CURRENT_MAX_A, APPLY_CTRL) \
    F(AXIS_PARAM_FB_W_RATE,         17U, fb_w_rate,            "-",         CHK_IN,      0.0f, 1000.0f, 1.0f, 1.0f, APPLY_CTRL) \
    F(AXIS_PARAM_FB_W_POS,          18U, fb_w_pos_per_s,       "1/s",       CHK_IN,      0.0f, 1000.0f, 5.0f, 5.0f, APPLY_CTRL) \
    F(AXIS_PARAM_FB_DEADBAND,       19U, fb_deadband_radps,    "rad/s",     CHK_IN,      0.0f, 10.0f, 0.01f, 0.02f, APPLY_CTRL) \
    F(AXIS_PARAM_KICK_MAX,          20U, kick_max_s,           "s",         CHK_IN,      0.0f, 1.0f, 0.05f, 0.05f, APPLY_CTRL) \
    F(AXIS_PARAM_KICK_END,          21U, kick_end_radps,       "rad/s",     CHK_ABOVE,   0.0f, 10.0f, 0.02f, 0.01f, APPLY_CTRL) \
    /* motor wired with reversed polarity */ \
    I(AXIS_PARAM_INVERT_OUTPUT,     22U, invert_output,        "0/1",       CHK_UPTO,    0U, 1U, 0U, 0U, APPLY_CTRL_FLAG, uint8_t) \
    /* at rest, switch the bridge off (the detent holds) */ \
    I(AXIS_PARAM_IDLE_BRIDGE_OFF,   23U, idle_bridge_off,      "0/1",       CHK_UPTO,    0U, 1U, 1U, 0U, APPLY_NONE, uint8_t) \
    /* --- arrival and rest detection */ \
    F(AXIS_PARAM_IN_POS_WINDOW,     24U, in_pos_window_rad,    "rad",       CHK_ABOVE,   0.0f, 0.5f, 0.01f, 0.003f, APPLY_NONE) /* STR arrived */ \
    F(AXIS_PARAM_REST_RATE,         25U, rest_rate_radps,      "rad/s",     CHK_ABOVE,   0.0f, 1.0f, 0.005f, 0.005f, APPLY_NONE) /* at rest */ \
    F(AXIS_PARAM_SETTLE,            26U, settle_s,             "s",         CHK_IN,      0.0f, 10.0f, 0.1f, 0.1f, APPLY_NONE) /* -> IDLE */ \
    /* --- monitors: the condition must persist for the time before it latches */ \
    F(AXIS_PARAM_FE_LIMIT,          27U, fe_limit_rad,         "rad",       CHK_ABOVE,   0.0f, 100.0f, 0.3f, 0.05f, APPLY_NONE) \
    F(AXIS_PARAM_FE_TIME,           28U, fe_time_s,            "s",         CHK_IN,      0.0f, 60.0f, 1.0f, 0.5f, APPLY_NONE) \
    F(AXIS_PARAM_STALL_CURRENT,     29U, stall_current_a,      "A",         CHK_ABOVE,   0.0f, p->out_limit_a, 0.95f * AXIS_MOTOR_CURRENT_MAX_A, 0.95f * AXIS_MOTOR_CURRENT_MAX_A, APPLY_NONE) \
    F(AXIS_PARAM_STALL_RATE,        30U, stall_rate_radps,     "rad/s",     CHK_ABOVE,   0.0f, 10.0f, 0.005f, 0.005f, APPLY_NONE) \
    F(AXIS_PARAM_STALL_TIME,        31U, stall_time_s,         "s",         CHK_IN,      0.0f, 60.0f, 0.5f, 0.5f, APPLY_NONE) \
    F(AXIS_PARAM_OC_LIMIT,          32U, oc_limit_a,           "A",         CHK_ABOVE,   0.0f, 10.0f, 1.8f, 1.8f, APPLY_NONE) \
    F(AXIS_PARAM_OC_TIME,           33U, oc_time_s,            "s",         CHK_IN,      0.0f, 10.0f, 0.01f, 0.01f, APPLY_NONE) \
    F(AXIS_PARAM_SENSOR_TIME,       34U, sensor_time_s,        "s",         CHK_IN,      0.0f, 1.0f, 0.005f, 0.005f, APPLY_NONE) /* pot range, encoder jump, overspeed */ \
    F(AXIS_PARAM_OVERSPEED,         35U, overspeed_radps,      "rad/s",     CHK_ABOVE,   p->rate_max_radps, 100.0f, 3.0f, 1.5f, APPLY_CAL) \
    /* --- sensor calibration (sensors.h) */ \
    F(AXIS_PARAM_ENC_COUNTS_PER_REV, 37U, enc_counts_per_rev,  "counts",    CHK_IN,      1.0f, AXIS_ENC_COUNTS_MAX, 2048.0f, 2048.0f, APPLY_CAL) /* DRV, motor side */ \
    F(AXIS_PARAM_GEAR_RATIO,        38U, gear_ratio,           "-",         CHK_IN,      1.0f, AXIS_GEAR_RATIO_MAX, 1000.0f, 1000.0f, APPLY_CAL) /* motor turns per joint turn */ \
    /* DRV: a step's count change implying more is a glitch; above the overspeed, below aliasing */ \
    F(AXIS_PARAM_ENC_JUMP,          36U, enc_jump_radps,       "rad/s",     CHK_DRV_ABOVE, p->overspeed_radps, enc_alias_limit_radps(p), enc_jump_drv_default(p), 10.0f, APPLY_CAL) \
    F(AXIS_PARAM_POT_ZERO,          39U, pot_zero_counts,      "counts",    CHK_IN,      0.0f, 4095.0f, 2048.0f, 2048.0f, APPLY_CAL) /* STR: ADC counts at 0 rad */ \
    F(AXIS_PARAM_POT_RAD_PER_COUNT, 40U, pot_rad_per_count,    "rad/count", CHK_EITHER_SIGN, 1.0e-5f, 1.0f, 1.0f / 1024.0f, 1.0f / 1024.0f, APPLY_CAL) /* negative if reversed */ \
    I(AXIS_PARAM_POT_MIN,           41U, pot_min_counts,       "counts",    CHK_UPTO,    0U, 4095U, 16U, 16U, APPLY_CAL, uint16_t) /* STR: lowest valid reading */ \
    I(AXIS_PARAM_POT_MAX,           42U, pot_max_counts,       "counts",    CHK_ABOVE,   p->pot_min_counts, 4095U, 4079U, 4079U, APPLY_CAL, uint16_t) \
    F(AXIS_PARAM_RATE_SENSOR_SCALE, 43U, rate_sensor_radps_per_count, "(rad/s)/count", CHK_ABOVE, 0.0f, 100.0f, 0.1f, 0.1f, APPLY_CAL) /* STR, motor side */ \
    /* --- temperature-dependent currents (initialization logic): Martian night, nominal, warm day */ \
    T(AXIS_PARAM_TEMP_C,            44U, temp_c,               "degC",      CHK_RISING,  -200.0f, 200.0f, -60.0f, 0.0f, 40.0f, -60.0f, 0.0f, 40.0f) \
    T(AXIS_PARAM_KEEPGOING,         47U, keepgoing_a,          "A",         CHK_EACH_IN, 0.0f, p->out_limit_a, 0.16f, 0.12f, 0.10f, 0.16f, 0.12f, 0.10f) /* friction boost */ \
    T(AXIS_PARAM_KICK_CURRENT,      50U, kick_a,               "A",         CHK_EACH_IN, 0.0f, p->out_limit_a, 0.55f, 0.45f, 0.40f, 0.55f, 0.45f, 0.40f) /* kick-start */ \
    /* --- encoder plausibility against the back-EMF (DRV, axis.h Monitoring); the motor of the rover files */ \
    F(AXIS_PARAM_WINDING_R,         53U, winding_resistance_ohm, "ohm",     CHK_ABOVE,   0.0f, 100.0f, 5.0f, 5.0f, APPLY_CAL) /* winding + bridge */ \
    F(AXIS_PARAM_BACK_EMF,          54U, back_emf_vs_per_rad,  "V.s/rad",   CHK_ABOVE,   AXIS_BACK_EMF_MIN_VS, 1.0f, 0.030f, 0.030f, APPLY_NONE) /* motor side k_e (= k_t in SI) */ \
    /* joint-side |emf rate - encoder rate| allowed; 0 = off; STR has no voltage reading: always 0 */ \
    F(AXIS_PARAM_EMF_TOL,           55U, emf_tol_radps,        "rad/s",     CHK_IN,      0.0f, emf_tol_limit_radps(kind), 0.1f, 0.0f, APPLY_NONE) \
    F(AXIS_PARAM_EMF_TIME,          56U, emf_time_s,           "s",         CHK_IN,      0.0f, 1.0f, 0.02f, 0.02f, APPLY_NONE) \
    I(AXIS_PARAM_STOP_HOLD,         57U, stop_hold_settles,    "settle_s",  CHK_IN,      1U, 100U, 2U, 2U, APPLY_NONE, uint8_t) /* a controlled stop ends at the latest this many settle_s after its ramp */

/* clang-format on */
#endif /* ADE_AXIS_PARAM_TABLE_H */
