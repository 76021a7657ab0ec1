/*
 * run_record.c — what a run shows of itself while it runs: a row of signals
 * every record period (signals.h; the heading unwrapped across +-pi so that
 * turns add up), and the per-tick observer's view (harness.h
 * harness_tick_view_t), which reads the state and changes nothing.
 */
#include <math.h>
#include <string.h>

#include "run_state.h"

void run_record(run_t *r, double t_s)
{
    plant_truth_t tr;
    plant_truth(r->plant, &tr);
    double d = tr.yaw_rad - r->last_yaw;
    while (d > M_PI) {
        d -= 2 * M_PI;
    }
    while (d < -M_PI) {
        d += 2 * M_PI;
    }
    r->heading_unwrapped += d;
    r->last_yaw = tr.yaw_rad;
    sig_row_t row;
    memset(&row, 0, sizeof row);
    row.t_s = t_s;
    row.x_m = tr.body_pos_m[0];
    row.y_m = tr.body_pos_m[1];
    row.z_m = tr.body_pos_m[2];
    row.heading_rad = r->heading_unwrapped;
    row.roll_rad = tr.roll_rad;
    row.pitch_rad = tr.pitch_rad;
    row.cm_x_m = tr.cm_pos_m[0];
    row.cm_y_m = tr.cm_pos_m[1];
    for (int k = 0; k < 3; k++) {
        row.bogie_rad[k] = tr.bogie_angle_rad[k];
    }
    const loco_wheels_t *ref = obc_emu_targets(r->w.obc);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        row.steer_rad[w] = tr.steer_angle_rad[w];
        row.rate_radps[w] = tr.wheel_rate_radps[w];
        row.steer_ref_rad[w] = ref ? ref->steer_rad[w] : 0.0;
        row.rate_ref_radps[w] = ref ? ref->rate_radps[w] : 0.0;
        row.drv_current_a[w] = tr.drive_current_a[w];
        row.str_current_a[w] = tr.steer_current_a[w];
        row.sinkage_m[w] = tr.contact[w].sinkage_m;
        row.slip[w] = tr.contact[w].slip_ratio;
    }
    row.seq_state = (int)obc_emu_seq_state(r->w.obc);
    row.seq_reason = (int)obc_emu_seq_reason(r->w.obc);
    sig_append(&r->sig, &row);
}

void run_observe(run_t *r, uint64_t k)
{
    plant_truth_t tr;
    plant_truth(r->plant, &tr);
    harness_tick_view_t v;
    memset(&v, 0, sizeof v);
    v.tick = k;
    v.t_s = (double)(k + 1) * 1e-3;
    v.truth = &tr;
    v.motor = &r->cmd;
    v.targets = obc_emu_targets(r->w.obc);
    v.obc = r->w.obc;
    for (int s = 0; s < 2; s++) {
        const ade_port_sil_t *p = node_transport_ade_port(r->tp, s);
        v.ade[s] = p ? &p->ade : NULL;
        v.stale_sensor_ticks[s] = p ? p->stale_sensor_ticks : 0;
        v.fi[s] = &r->fi[s];
    }
    v.deadline_misses = r->deadline_misses;
    r->opt->observe(r->opt->observe_ctx, &v);
}
