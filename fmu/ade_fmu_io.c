/* ade_fmu_io.c — SENSORS_* / SIL_TICK packed and MOTOR_* unpacked for ade.fmu; see ade_fmu_io.h. */
#include "ade_fmu_io.h"

#include "sil_io.h"

/* The L and R frames differ only in their field suffixes (fl ml rl / fr mr rr). */
#define PACK_SENSORS(S, F, M, R)                                                                     \
    static uint8_t pack_sensors_##S(const ade_fmu_sensors_t *s, uint32_t tick, uint8_t buf[64])      \
    {                                                                                                \
        struct sil_io_sensors_##S##_t m;                                                             \
        sil_io_sensors_##S##_init(&m);                                                               \
        m.tick = tick;                                                                               \
        m.drv_encoder_##F = s->drv_encoder[0], m.drv_encoder_##M = s->drv_encoder[1];                \
        m.drv_encoder_##R = s->drv_encoder[2];                                                       \
        m.str_pot_##F = s->str_pot[0], m.str_pot_##M = s->str_pot[1], m.str_pot_##R = s->str_pot[2]; \
        m.str_motor_rate_##F = s->str_rate[0], m.str_motor_rate_##M = s->str_rate[1];                \
        m.str_motor_rate_##R = s->str_rate[2];                                                       \
        m.drv_current_##F = s->drv_current_ma[0], m.drv_current_##M = s->drv_current_ma[1];          \
        m.drv_current_##R = s->drv_current_ma[2];                                                    \
        m.str_current_##F = s->str_current_ma[0], m.str_current_##M = s->str_current_ma[1];          \
        m.str_current_##R = s->str_current_ma[2];                                                    \
        m.temp_##F = s->temp_dc[0], m.temp_##M = s->temp_dc[1], m.temp_##R = s->temp_dc[2];          \
        m.drv_voltage_##F = s->drv_voltage_mv[0], m.drv_voltage_##M = s->drv_voltage_mv[1];          \
        m.drv_voltage_##R = s->drv_voltage_mv[2];                                                    \
        return (uint8_t)sil_io_sensors_##S##_pack(buf, &m, 64);                                      \
    }

#define UNPACK_MOTOR(S, F, M, R)                                                                    \
    static void unpack_motor_##S(const uint8_t *data, uint8_t len, ade_motor_t mo[ADE_AXES])        \
    {                                                                                               \
        struct sil_io_motor_##S##_t m;                                                              \
        (void)sil_io_motor_##S##_unpack(&m, data, len);                                             \
        const uint16_t cur[ADE_AXES] = { m.current_drv_##F, m.current_drv_##M, m.current_drv_##R,   \
                                         m.current_str_##F, m.current_str_##M, m.current_str_##R }; \
        const uint8_t dir[ADE_AXES] = { m.dir_drv_##F, m.dir_drv_##M, m.dir_drv_##R,                \
                                        m.dir_str_##F, m.dir_str_##M, m.dir_str_##R };              \
        const uint8_t en[ADE_AXES] = { m.enable_drv_##F, m.enable_drv_##M, m.enable_drv_##R,        \
                                       m.enable_str_##F, m.enable_str_##M, m.enable_str_##R };      \
        for (unsigned a = 0; a < ADE_AXES; a++) {                                                   \
            mo[a].current_ma = cur[a];                                                              \
            mo[a].dir_positive = dir[a] != 0U;                                                      \
            mo[a].enable = en[a] != 0U;                                                             \
        }                                                                                           \
    }

PACK_SENSORS(l, fl, ml, rl)
PACK_SENSORS(r, fr, mr, rr)
UNPACK_MOTOR(l, fl, ml, rl)
UNPACK_MOTOR(r, fr, mr, rr)

uint8_t ade_fmu_pack_sensors(int side, const ade_fmu_sensors_t *s, uint32_t tick, uint8_t buf[64],
                             uint32_t *id)
{
    *id = side == 0 ? SIL_IO_SENSORS_L_FRAME_ID : SIL_IO_SENSORS_R_FRAME_ID;
    return side == 0 ? pack_sensors_l(s, tick, buf) : pack_sensors_r(s, tick, buf);
}

uint8_t ade_fmu_pack_tick(uint32_t tick, uint8_t buf[64], uint32_t *id)
{
    struct sil_io_sil_tick_t tk;
    sil_io_sil_tick_init(&tk);
    tk.tick = tick;
    tk.step_us = 1000;
    *id = SIL_IO_SIL_TICK_FRAME_ID;
    return (uint8_t)sil_io_sil_tick_pack(buf, &tk, 64);
}

void ade_fmu_unpack_motor(int side, const uint8_t *data, uint8_t len, ade_motor_t motor[ADE_AXES])
{
    if (side == 0) {
        unpack_motor_l(data, len, motor);
    } else {
        unpack_motor_r(data, len, motor);
    }
}
