/*
 * ade_fmu_io.h — the SIL I/O-bus frames of one ADE inside ade.fmu: its
 * SENSORS_* frame packed from the FMU's sensor inputs, its MOTOR_* frame
 * unpacked into the motor outputs (can_db/sil_io.dbc, the generated codec),
 * so that the port (ade_port_sil.h) is fed exactly as on the bus.
 */
#ifndef ADE_FMU_IO_H
#define ADE_FMU_IO_H

#include <stdint.h>

#include "ade.h"

/* One side's readings, front/middle/rear (wheel position 0..2). */
typedef struct {
    uint16_t drv_encoder[3];
    uint16_t str_pot[3];
    int16_t str_rate[3];
    int16_t drv_current_ma[3];
    int16_t str_current_ma[3];
    int16_t temp_dc[3];
    int16_t drv_voltage_mv[3];
} ade_fmu_sensors_t;

/* SENSORS_L (side 0) or SENSORS_R of tick into buf (64 bytes); returns the length, *id the frame ID. */
uint8_t ade_fmu_pack_sensors(int side, const ade_fmu_sensors_t *s, uint32_t tick, uint8_t buf[64],
                             uint32_t *id);

/* SIL_TICK of tick into buf; returns the length, *id the frame ID. */
uint8_t ade_fmu_pack_tick(uint32_t tick, uint8_t buf[64], uint32_t *id);

/* MOTOR_L / MOTOR_R into the six axes' commands (axis order: DRV f/m/r, STR f/m/r). */
void ade_fmu_unpack_motor(int side, const uint8_t *data, uint8_t len, ade_motor_t motor[ADE_AXES]);

#endif /* ADE_FMU_IO_H */
