/*
 * obc_emu.h — the on-board computer (OBC) node of the flight bus, as a
 * library: it plays a CAN command script, hosts the locomotion sequencer,
 * commands the twelve axes of the two ADEs, sends the OBC heartbeat and
 * records the ADE telemetry.
 *
 * Use:
 *     obc_emu_config_from_script(&cfg, &script);
 *     obc_emu_create(&emu, &rover_cfg, &cfg, &port, err, sizeof err);
 *     for (t = 0; !obc_emu_finished(emu, t); t += dt) {
 *         ... move the bus / other nodes to t ...
 *         obc_emu_step(emu, t);
 *     }
 *     obc_emu_destroy(emu);
 *
 * One obc_emu_step(t_ns) does, in this order:
 *   1. receive every frame that arrived by t_ns and decode the ADE telemetry
 *      (TM_* of both ADEs, ADE_STATUS_*, ADE_ERRORS_*, PARAM_RSP_*);
 *      other identifiers are counted as unknown, wrong lengths as malformed;
 *   2. send OBC_HEARTBEAT (ObcMode ACTIVE, UptimeMs = t) when its period is due;
 *   3. apply every script entry whose time has come, in file order: node
 *      commands and raw messages are sent at once; a manoeuvre becomes the
 *      sequencer's new request (two manoeuvres due in the same OBC period:
 *      the later one wins, the earlier is logged but never executed);
 *   4. when the OBC period is due (and locomotion is on): one loco_seq_step
 *      with the time since the previous one and the latest measured wheel
 *      steering angles (TM_STR_* Position) and rates (TM_DRV_* Rate); a wheel
 *      whose telemetry is older than the telemetry timeout is passed as NaN
 *      (the sequencer then holds its judgement, and brakes a moving rover if
 *      it persists); then the twelve axis commands: CMD_STR_* POSITION with
 *      the steering target and the rover's steering rate/acceleration limits,
 *      CMD_DRV_* RATE with the wheel rate target, the ADE's rate limit and
 *      the rover's wheel acceleration limit.
 * Periods are kept on a fixed grid (k * period from t = 0); a step that is
 * late does the work once and skips the missed slots. Every OBC -> ADE frame
 * gets E2E protection (e2e.h) from one alive counter per CAN ID, shared with
 * auto-E2E raw script messages.
 *
 * Wheel -> ADE / axis mapping: FL, ML, RL on ADE-L and FR, MR, RR on ADE-R;
 * DRV axis 0/1/2 = front/middle/rear wheel, STR axis 3/4/5.
 *
 * Deterministic: no clock reads, no randomness; time comes from the caller.
 * Host code (allocates at create, never in a step except to grow the event
 * log). Errors: create returns 0 or -1 with one line in err; step returns 0,
 * or -1 when t_ns goes backwards (nothing is done).
 */
#ifndef OBC_EMU_H
#define OBC_EMU_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "can_port.h"
#include "obc_script.h"
#include "rover_model.h"
#include "rover_loco.h"
#include "sequencer.h"

#define OBC_SIDES 2U
#define OBC_AXES  6U
/** Events beyond this are dropped (and counted). */
#define OBC_EMU_EVENTS_MAX   1000000U
#define OBC_EVENT_DETAIL_MAX 112U

typedef struct {
    uint32_t obc_period_ms;         /**< 1..1000 */
    uint32_t heartbeat_period_ms;   /**< 1..1000 */
    uint32_t telemetry_timeout_ms;  /**< >= 1 */
    bool locomotion;                /**< run the sequencer and send axis commands */
    double duration_s;              /**< obc_emu_finished() after this */
    const obc_cmd_list_t *commands; /**< copied by obc_emu_create; may be NULL (none) */
    const char *source;             /**< script file name for event details; may be NULL */
    const loco_slip_config_t *slip; /**< slip monitor tuning; NULL: the rover's defaults (rover_loco.h) */
} obc_emu_config_t;

/** Latest decoded TM_* of one axis. */
typedef struct {
    bool valid;       /**< at least one frame received */
    uint64_t t_rx_ns; /**< arrival time of the latest */
    uint32_t frames;
    float position_rad;
    float rate_radps;
    float current_a;
    uint8_t state;      /**< TM State: 0 DISABLED, 1 IDLE, 2 MOVING, 3 STOPPING, 4 FAULT */
    uint8_t reset_kind; /**< 0 none, 1 soft, 2 hard */
    uint16_t faults;
    bool timeout_stop;
} obc_axis_tm_t;

/** Latest ADE_STATUS_*. */
typedef struct {
    bool valid;
    uint64_t t_rx_ns;
    uint8_t node_state; /**< 0 BOOT, 1 STANDBY, 2 OPERATIONAL, 3 SAFE_STOP, 4 FAULT */
    bool heartbeat_ok;
    uint8_t axis_enabled;
    uint8_t axis_fault;
    uint16_t overruns;
    uint16_t worst_step_us;
    uint8_t alive;
} obc_ade_status_t;

/** Latest ADE_ERRORS_* (each counter saturates at 255 in the frame). */
typedef struct {
    bool valid;
    uint64_t t_rx_ns;
    uint8_t crc, counter_repeats, counter_jumps, length, range, mode, unknown_ids, timeouts;
} obc_ade_errors_t;

/** Latest PARAM_RSP_*. */
typedef struct {
    bool valid;
    uint64_t t_rx_ns;
    uint32_t count; /**< responses received from this ADE */
    uint8_t param_id;
    uint8_t status; /**< 0 OK, 1 UNKNOWN_ID, 2 OUT_OF_RANGE, 3 READ_ONLY, 4 BAD_AXIS, 5 NOT_ALLOWED */
    uint8_t axis;
    float value;
} obc_param_rsp_t;

typedef struct {
    obc_axis_tm_t axis[OBC_SIDES][OBC_AXES]; /**< [ADE_SIDE_L / _R][axis 0..5] */
    obc_ade_status_t status[OBC_SIDES];
    obc_ade_errors_t errors[OBC_SIDES];
    obc_param_rsp_t param_rsp[OBC_SIDES];
    loco_wheels_t measured; /**< per wheel, as given to the last sequencer step (NaN = stale) */
} obc_telemetry_t;

typedef struct {
    uint64_t frames_sent;        /**< frames the port accepted */
    uint64_t send_failures;      /**< frames the port refused */
    uint64_t frames_received;    /**< every frame received */
    uint64_t telemetry_received; /**< TM_*, ADE_STATUS_*, ADE_ERRORS_*, PARAM_RSP_* decoded */
    uint64_t unknown_frames;     /**< identifiers the OBC does not consume */
    uint64_t malformed_frames;   /**< known identifier, wrong length or FD/EFF flags */
    uint64_t stale_telemetry;    /**< OBC steps (after the first full set) with a stale wheel */
    uint64_t seq_steps;          /**< sequencer steps run */
    uint64_t seq_errors;         /**< loco_seq_step returned an error */
    uint64_t script_entries;     /**< script entries applied */
    uint64_t events_dropped;     /**< events beyond OBC_EMU_EVENTS_MAX */
} obc_counters_t;

/** One entry of the event log. source and name are static strings. */
typedef struct {
    uint64_t t_ns;
    const char *source;                /**< "seq", "script", "tm", "ade_l", "ade_r", "obc" */
    const char *name;                  /**< e.g. "state", "manoeuvre", "stale", "node_state" */
    char detail[OBC_EVENT_DETAIL_MAX]; /**< human-readable, no commas */
} obc_event_t;

typedef struct obc_emu obc_emu_t;

/** Fills cfg from a loaded script (cfg points into script: keep it alive until create). */
void obc_emu_config_from_script(obc_emu_config_t *cfg, const obc_script_t *script);

/**
 * Creates the emulator: locomotion configuration from the rover file
 * (rover_loco.h), sequencer initialised (state INIT), command list copied.
 * port must outlive the emulator.
 * @return 0; -1 with one line in err (bad configuration or rover, no memory)
 */
int obc_emu_create(obc_emu_t **out, const rover_model_t *rover, const obc_emu_config_t *cfg,
                   const can_port_t *port, char *err, size_t errlen);

void obc_emu_destroy(obc_emu_t *emu);

/** One step at time t_ns (see the file comment). 0, or -1 if t_ns < the previous step's. */
int obc_emu_step(obc_emu_t *emu, uint64_t t_ns);

/** Earliest time at which a step has work to do (heartbeat, OBC period or script entry). */
uint64_t obc_emu_next_due_ns(const obc_emu_t *emu);

/** True once t_ns has reached the configured duration. */
bool obc_emu_finished(const obc_emu_t *emu, uint64_t t_ns);

/** Output of the latest sequencer step (targets, state, reason, ...); zeroed before the first. */
const loco_seq_output_t *obc_emu_seq_output(const obc_emu_t *emu);

/** Current sequencer state, and the reason of its last state change (POWER_ON before any). */
loco_seq_state_t obc_emu_seq_state(const obc_emu_t *emu);
loco_seq_reason_t obc_emu_seq_reason(const obc_emu_t *emu);

/** Latest wheel targets commanded (steering rad, rates rad/s; wheel order). */
const loco_wheels_t *obc_emu_targets(const obc_emu_t *emu);

const obc_telemetry_t *obc_emu_telemetry(const obc_emu_t *emu);
const obc_counters_t *obc_emu_counters(const obc_emu_t *emu);
const rover_loco_t *obc_emu_rover(const obc_emu_t *emu);

/** The event log (oldest first); *n gets its length. */
const obc_event_t *obc_emu_events(const obc_emu_t *emu, size_t *n);

/** Writes the event log as CSV: header "time_s,source,event,detail". 0 or -1 (write error). */
int obc_emu_write_events_csv(const obc_emu_t *emu, FILE *fp);

/** Appends an entry to the script while the run goes on (a master that decides
 *  the commands as it goes: rover.fmu, issue 17); obc_emu_step applies it as
 *  any script entry, at the first step at or after c->at_ns. 0, or -1 when
 *  c->at_ns is before the last entry's or out of memory. */
int obc_emu_append(obc_emu_t *emu, const obc_cmd_t *c);

/** A visual-odometry pose sample for the sequencer's slip monitor (issue 16):
 *  handed to the next sequencer step (loco_seq_report_vo). 0, or -1 (NULL). */
int obc_emu_vo_sample(obc_emu_t *emu, const loco_vo_sample_t *s);

/** ADE side (0 = L, 1 = R) and position (0 front, 1 middle, 2 rear) of a wheel (0..5). */
uint8_t obc_wheel_side(uint32_t wheel);
uint8_t obc_wheel_position(uint32_t wheel);

#endif /* OBC_EMU_H */
