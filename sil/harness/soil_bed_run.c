/*
 * soil_bed_run.c — the single-wheel test bed with the ADE in the loop
 * (soil_bed_run.h): the per-slip link of OBC emulator, flight bus, ADE-L and
 * bed; the lockstep tick; the steady averages against the quasi-static model;
 * signals.csv and soil_bed.json.
 */
#include "soil_bed_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ade_filters.h"
#include "ade_port_sil.h"
#include "can_port_bus_sim.h"
#include "harness_prof.h"
#include "json_out.h"
#include "obc_emu.h"
#include "obc_script.h"
#include "out_dir.h"
#include "plant_io.h"
#include "plant_soil_bed.h"
#include "rover_fw_params.h"
#include "sil_io.h"

#define BED_TICK_NS    1000000ull
#define BED_FLIGHT_BPS 1000000u
#define BED_POT_MID    2048U /* steering pots mid-scale: the steering axes stay disabled */
/* The command is sent from this time on, after NODE_CMD ENABLE has been applied. */
#define BED_CMD_START_S 0.1
#define BED_SCRIPT_MAX  ((size_t)64U * 1024U)

/* One slip's run: the nodes on the flight bus and the bed. */
typedef struct {
    sil_bus_t *bus;
    can_port_t obc_port, ade_port;
    can_port_bus_sim_t obc_sim, ade_sim;
    obc_script_t script;
    obc_emu_t *obc;
    ade_port_sil_t ade;
    plant_soil_bed_t *bed;
    plant_command_t cmd;
} bed_link_t;

/* The OBC's script: enable DRV front of ADE-L, then its rate command every OBC period (a repeat of the
 * same content only refreshes the ADE's command timeout, as the sequencer's cyclic commands do). */
static int script_text(const soil_bed_scenario_t *sc, double duration_s, char *buf, size_t len)
{
    const uint32_t period_ms = 50U;
    size_t n = (size_t)snprintf(buf, len,
                                "rover: \"%s\"\nduration_s: %.6f\nobc_period_ms: %u\nlocomotion: false\n"
                                "commands:\n  - {at: 0.0, enable: {side: L, axis: 0}}\n",
                                sc->rover_name, duration_s, period_ms);
    for (uint32_t k = 0U;; k++) {
        const double at = BED_CMD_START_S + 1e-3 * (double)(k * period_ms);
        if (at > duration_s || n >= len) {
            break;
        }
        n += (size_t)snprintf(buf + n, len - n,
                              "  - {at: %.3f, message: CMD_DRV_FL, signals: {Mode: RATE, Target: %.4f, "
                              "AccelLimit: %.4f}}\n",
                              at, sc->wheel_rate_radps, sc->rover.locomotion.max_wheel_accel_radps2);
    }
    return n < len ? 0 : -1;
}

static int link_obc(bed_link_t *l, const soil_bed_scenario_t *sc, double duration_s, char *err, size_t errlen)
{
    char *text = malloc(BED_SCRIPT_MAX);
    char perr[512];
    size_t n_fw = 0U;
    if (text == NULL || script_text(sc, duration_s, text, BED_SCRIPT_MAX) != 0) {
        free(text);
        snprintf(err, errlen, "%s: soil bed: the OBC script does not fit", sc->path);
        return -1;
    }
    int rc = obc_script_load_string("soil-bed-script", text, &l->script, perr, sizeof perr);
    free(text);
    if (rc == 0) {
        rc = rover_fw_prepend(&sc->rover, &l->script.commands, &n_fw, perr, sizeof perr);
    }
    obc_emu_config_t oc;
    if (rc == 0) {
        obc_emu_config_from_script(&oc, &l->script);
        rc = obc_emu_create(&l->obc, &sc->rover, &oc, &l->obc_port, perr, sizeof perr);
    }
    if (rc != 0) {
        snprintf(err, errlen, "%s: soil bed OBC: %s", sc->path, perr);
        return -1;
    }
    return 0;
}

static int link_open(bed_link_t *l, const soil_bed_scenario_t *sc, double slip, double duration_s, char *err,
                     size_t errlen)
{
    memset(l, 0, sizeof *l);
    const sil_bus_config_t fc = { "flight", BED_FLIGHT_BPS, 0 };
    l->bus = sil_bus_create(&fc);
    if (l->bus == NULL || can_port_bus_sim_open(&l->obc_port, &l->obc_sim, l->bus, "obc") != 0 ||
        can_port_bus_sim_open(&l->ade_port, &l->ade_sim, l->bus, "ade_l") != 0) {
        snprintf(err, errlen, "%s: soil bed: cannot set up the flight bus", sc->path);
        return -1;
    }
    sil_filter_t flt[CMD_FILTERS];
    ade_flight_filters(ADE_SIDE_L, flt);
    sil_bus_set_filters(l->bus, l->ade_sim.node, flt, CMD_FILTERS);
    ade_port_sil_init(&l->ade, ADE_SIDE_L);
    const rover_model_t *r = &sc->rover;
    const plant_soil_bed_config_t bc = {
        sc->soil,
        { r->geometry.wheel_radius_m, r->geometry.wheel_width_m, PLANT_SOIL_C1, PLANT_SOIL_C2 },
        r->drive,
        r->sensors.encoder_counts_per_rev,
        r->mass.wheel_kg,
        r->mass.wheel_inertia_kgm2[0],
        sc->load_n,
        slip,
        1e-3,
    };
    char perr[512];
    if (plant_soil_bed_create(&l->bed, &bc, perr, sizeof perr) != PLANT_OK) {
        snprintf(err, errlen, "%s: %s", sc->path, perr);
        return -1;
    }
    return link_obc(l, sc, duration_s, err, errlen);
}

static void link_close(bed_link_t *l)
{
    obc_emu_destroy(l->obc);
    obc_script_free(&l->script);
    plant_soil_bed_destroy(l->bed);
    sil_bus_destroy(l->bus);
}

/* The bed's readings as the SENSORS_L of tick k: the wheel is FL (DRV axis 0). */
static void sensors_in(bed_link_t *l, uint32_t k)
{
    plant_soil_bed_sensors_t s;
    plant_soil_bed_sensors(l->bed, &s);
    struct sil_io_sensors_l_t m;
    (void)sil_io_sensors_l_init(&m);
    m.tick = k;
    m.drv_encoder_fl = s.encoder_counts;
    m.drv_current_fl = s.current_ma;
    m.drv_voltage_fl = s.voltage_mv;
    m.temp_fl = s.temperature_dc;
    m.temp_ml = s.temperature_dc;
    m.temp_rl = s.temperature_dc;
    m.str_pot_fl = BED_POT_MID;
    m.str_pot_ml = BED_POT_MID;
    m.str_pot_rl = BED_POT_MID;
    uint8_t buf[ADE_PORT_SIL_IO_MAX];
    const uint8_t len = (uint8_t)sil_io_sensors_l_pack(buf, &m, sizeof buf);
    ade_port_sil_out_t unused;
    (void)ade_port_sil_io_rx(&l->ade, SIL_IO_SENSORS_L_FRAME_ID, buf, len, &unused);
}

/* One ade_step on the flight frames that reached the ADE by t; its frames out, its MOTOR_L into cmd. */
static void ade_tick(bed_link_t *l, uint32_t k, uint64_t t)
{
    sil_frame_t g;
    while (can_port_recv(&l->ade_port, &g, t, NULL)) {
        ade_can_frame_t cf = { g.id, g.len > 8U ? 8U : g.len, { 0 } };
        memcpy(cf.data, g.data, cf.len);
        ade_port_sil_flight_rx(&l->ade, &cf);
    }
    uint8_t buf[ADE_PORT_SIL_IO_MAX];
    struct sil_io_sil_tick_t tk;
    (void)sil_io_sil_tick_init(&tk);
    tk.tick = k;
    tk.step_us = 1000U;
    const uint8_t len = (uint8_t)sil_io_sil_tick_pack(buf, &tk, sizeof buf);
    ade_port_sil_out_t out;
    harness_prof_switch(PROF_FW);
    (void)ade_port_sil_io_rx(&l->ade, SIL_IO_SIL_TICK_FRAME_ID, buf, len, &out);
    harness_prof_switch(PROF_BUS);
    for (uint32_t i = 0U; i < out.n_flight; i++) {
        sil_frame_t s;
        memset(&s, 0, sizeof s);
        s.id = out.flight[i].id;
        s.len = out.flight[i].len;
        memcpy(s.data, out.flight[i].data, s.len);
        (void)can_port_send(&l->ade_port, &s, t);
    }
    const sil_frame_t m = plant_io_frame(out.motor_id, out.motor_data, out.motor_len);
    (void)plant_io_take_motor(&l->cmd, &m, k);
}

/* Running sums of the steady window. */
typedef struct {
    double n, slip, dp, torque, sinkage, current, rate;
} bed_sums_t;

static void record(FILE *csv, double slip_set, const plant_soil_bed_state_t *s)
{
    fprintf(csv, "%.3f,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", slip_set, s->time_s,
            s->wheel_rate_radps, s->carriage_mps, s->slip, s->drawbar_pull_n, s->motor_torque_nm,
            s->sinkage_m, s->current_a, s->soil_normal_n);
}

static void accumulate(bed_sums_t *a, const plant_soil_bed_state_t *s)
{
    a->n += 1.0;
    a->slip += s->slip;
    a->dp += s->drawbar_pull_n;
    a->torque += s->motor_torque_nm;
    a->sinkage += s->sinkage_m;
    a->current += s->current_a;
    a->rate += s->wheel_rate_radps;
}

static int run_ticks(bed_link_t *l, const soil_bed_scenario_t *sc, double slip_set, FILE *csv, bed_sums_t *a)
{
    const uint32_t settle = (uint32_t)llround(sc->settle_s * 1e3);
    const uint32_t n = settle + (uint32_t)llround(sc->average_s * 1e3);
    for (uint32_t k = 0U; k < n; k++) {
        const uint64_t t = (uint64_t)k * BED_TICK_NS;
        sensors_in(l, k);
        ade_tick(l, k, t);
        harness_prof_switch(PROF_OBC);
        (void)obc_emu_step(l->obc, t);
        sil_bus_run_until(l->bus, t + BED_TICK_NS);
        harness_prof_switch(PROF_PLANT);
        if (plant_soil_bed_step(l->bed, &l->cmd.drive[0]) != PLANT_OK) {
            return -1;
        }
        plant_soil_bed_state_t s;
        plant_soil_bed_state(l->bed, &s);
        if (!isfinite(s.drawbar_pull_n) || !isfinite(s.wheel_rate_radps)) {
            return -1;
        }
        if ((k + 1U) % sc->record_period_ms == 0U) {
            record(csv, slip_set, &s);
        }
        if (k >= settle) {
            accumulate(a, &s);
        }
    }
    return 0;
}

static void steady_point(const soil_bed_scenario_t *sc, double slip_set, const bed_sums_t *a,
                         soil_bed_point_t *p)
{
    memset(p, 0, sizeof *p);
    p->slip_set = slip_set;
    p->slip = a->slip / a->n;
    p->dp_n = a->dp / a->n;
    p->torque_nm = a->torque / a->n;
    p->sinkage_m = a->sinkage / a->n;
    p->current_a = a->current / a->n;
    p->wheel_rate_radps = a->rate / a->n;
    const plant_soil_wheel_t w = { sc->rover.geometry.wheel_radius_m, sc->rover.geometry.wheel_width_m,
                                   PLANT_SOIL_C1, PLANT_SOIL_C2 };
    plant_soil_result_t qs;
    if (plant_soil_solve(&sc->soil, &w, slip_set, sc->load_n, &qs) != PLANT_SOIL_OK) {
        qs.drawbar_pull_n = qs.torque_nm = qs.sinkage_m = NAN; /* no model value: the point fails */
    }
    p->qs_dp_n = qs.drawbar_pull_n;
    p->qs_torque_nm = qs.torque_nm;
    p->qs_sinkage_m = qs.sinkage_m;
    p->dp_err_pct_load = 100.0 * (p->dp_n - qs.drawbar_pull_n) / sc->load_n;
    p->torque_err_pct = 100.0 * (p->torque_nm - qs.torque_nm) / fabs(qs.torque_nm);
    p->sinkage_err_pct = 100.0 * (p->sinkage_m - qs.sinkage_m) / qs.sinkage_m;
}

static int run_slip(const soil_bed_scenario_t *sc, double slip_set, FILE *csv, soil_bed_result_t *res,
                    soil_bed_point_t *p, char *err, size_t errlen)
{
    bed_link_t l;
    const double duration_s = sc->settle_s + sc->average_s;
    int rc = link_open(&l, sc, slip_set, duration_s, err, errlen);
    bed_sums_t a;
    memset(&a, 0, sizeof a);
    if (rc == 0 && run_ticks(&l, sc, slip_set, csv, &a) != 0) {
        snprintf(err, errlen, "%s: soil bed at slip %.3f: the bed failed (a non-finite state)", sc->path,
                 slip_set);
        rc = -1;
    }
    if (rc == 0) {
        res->flight_load_percent =
            sil_bus_load_percent(l.bus, (uint64_t)llround(duration_s * 1e3) * BED_TICK_NS);
    }
    link_close(&l);
    if (rc == 0) {
        steady_point(sc, slip_set, &a, p);
    }
    return rc;
}

static void json_point(json_out_t *j, const soil_bed_point_t *p)
{
    json_obj_open(j);
    json_field_num(j, "slip_set", p->slip_set);
    json_field_num(j, "slip", p->slip);
    json_field_num(j, "drawbar_pull_n", p->dp_n);
    json_field_num(j, "qs_drawbar_pull_n", p->qs_dp_n);
    json_field_num(j, "drawbar_pull_err_pct_of_load", p->dp_err_pct_load);
    json_field_num(j, "torque_nm", p->torque_nm);
    json_field_num(j, "qs_torque_nm", p->qs_torque_nm);
    json_field_num(j, "torque_err_pct", p->torque_err_pct);
    json_field_num(j, "sinkage_m", p->sinkage_m);
    json_field_num(j, "qs_sinkage_m", p->qs_sinkage_m);
    json_field_num(j, "sinkage_err_pct", p->sinkage_err_pct);
    json_field_num(j, "current_a", p->current_a);
    json_field_num(j, "wheel_rate_radps", p->wheel_rate_radps);
    json_obj_close(j);
}

static int write_json(const soil_bed_scenario_t *sc, const soil_bed_result_t *res, const char *path)
{
    FILE *fp = fopen(path, "w");
    if (fp == NULL) {
        return -1;
    }
    json_out_t j;
    json_begin(&j, fp);
    json_field_str(&j, "name", sc->name);
    json_field_str(&j, "kind", "soil_bed");
    json_field_str(&j, "rover", sc->rover_name);
    json_field_str(&j, "soil", sc->soil.name);
    json_field_num(&j, "load_n", sc->load_n);
    json_field_num(&j, "wheel_radius_m", sc->rover.geometry.wheel_radius_m);
    json_field_num(&j, "wheel_width_m", sc->rover.geometry.wheel_width_m);
    json_field_num(&j, "wheel_rate_radps", sc->wheel_rate_radps);
    json_field_num(&j, "settle_s", sc->settle_s);
    json_field_num(&j, "average_s", sc->average_s);
    if (sc->check) {
        json_field_num(&j, "tolerance_percent", sc->tolerance_percent);
    }
    json_field_num(&j, "worst_error_pct", res->worst_pct);
    json_field_bool(&j, "pass", res->pass);
    json_key(&j, "points");
    json_arr_open(&j);
    for (size_t i = 0U; i < res->n; i++) {
        json_point(&j, &res->pt[i]);
    }
    json_arr_close(&j);
    json_end(&j);
    return fclose(fp) == 0 ? 0 : -1;
}

/* The largest |error| of a point; NaN (no model value) counts as failing. */
static double point_worst(const soil_bed_point_t *p)
{
    const double e = fmax(fabs(p->dp_err_pct_load), fmax(fabs(p->torque_err_pct), fabs(p->sinkage_err_pct)));
    return isnan(p->dp_err_pct_load + p->torque_err_pct + p->sinkage_err_pct) ? INFINITY : e;
}

static int open_csv(const char *out_dir, FILE **csv, char *err, size_t errlen)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/signals.csv", out_dir);
    if (out_dir_create(out_dir) != 0 || (*csv = fopen(path, "w")) == NULL) {
        snprintf(err, errlen, "cannot write %s", path);
        return -1;
    }
    fprintf(*csv, "slip_set,time_s,wheel_rate_radps,carriage_mps,slip,drawbar_pull_n,torque_nm,sinkage_m,"
                  "current_a,normal_n\n");
    return 0;
}

int soil_bed_run(const soil_bed_scenario_t *sc, const char *out_dir, soil_bed_result_t *res, char *err,
                 size_t errlen)
{
    memset(res, 0, sizeof *res);
    const double wall0 = harness_now_s();
    FILE *csv = NULL;
    int rc = open_csv(out_dir, &csv, err, errlen);
    res->pass = true;
    for (size_t i = 0U; rc == 0 && i < sc->n_slips; i++) {
        rc = run_slip(sc, sc->slips[i], csv, res, &res->pt[i], err, errlen);
        if (rc == 0) {
            res->n++;
            res->worst_pct = fmax(res->worst_pct, point_worst(&res->pt[i]));
            res->sim_s += sc->settle_s + sc->average_s;
        }
    }
    if (csv != NULL && fclose(csv) != 0 && rc == 0) {
        snprintf(err, errlen, "cannot write %s/signals.csv", out_dir);
        rc = -1;
    }
    res->pass = !sc->check || res->worst_pct <= sc->tolerance_percent;
    char path[1200];
    snprintf(path, sizeof path, "%s/soil_bed.json", out_dir);
    if (rc == 0 && write_json(sc, res, path) != 0) {
        snprintf(err, errlen, "cannot write %s", path);
        rc = -1;
    }
    res->wall_s = harness_now_s() - wall0;
    return rc;
}

static void print_points(const soil_bed_scenario_t *sc, const soil_bed_result_t *r)
{
    for (size_t i = 0U; i < r->n; i++) {
        const soil_bed_point_t *p = &r->pt[i];
        printf("  soil bed %s s %.2f: slip %.4f  DP %8.3f N (model %8.3f, %+.2f %% of W)  T %7.4f N m (model "
               "%7.4f, %+.2f %%)  z %.5f m (model %.5f, %+.2f %%)  i %.3f A\n",
               sc->soil.name, p->slip_set, p->slip, p->dp_n, p->qs_dp_n, p->dp_err_pct_load, p->torque_nm,
               p->qs_torque_nm, p->torque_err_pct, p->sinkage_m, p->qs_sinkage_m, p->sinkage_err_pct,
               p->current_a);
    }
}

harness_status_t soil_bed_harness_run(const char *path, const harness_options_t *opt, harness_result_t *res,
                                      char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    soil_bed_scenario_t *sc = calloc(1U, sizeof *sc);
    soil_bed_result_t *r = calloc(1U, sizeof *r);
    int rc = (sc == NULL || r == NULL) ? -1 : 0;
    if (rc != 0) {
        snprintf(err, errlen, "out of memory");
    } else {
        rc = soil_bed_scenario_load(path, sc, err, errlen);
    }
    if (rc == 0) {
        rc = soil_bed_run(sc, opt->out_dir != NULL ? opt->out_dir : ".", r, err, errlen);
    }
    if (rc == 0) {
        if (!opt->quiet) {
            print_points(sc, r);
        }
        res->expectations = sc->check ? r->n : 0U;
        for (size_t i = 0U; sc->check && i < r->n; i++) {
            res->failed += point_worst(&r->pt[i]) <= sc->tolerance_percent ? 0U : 1U;
        }
        res->sim_s = r->sim_s;
        res->wall_s = r->wall_s;
        res->rtf = r->wall_s > 0.0 ? r->sim_s / r->wall_s : 0.0;
        res->flight_load_percent = r->flight_load_percent;
        res->status = r->pass ? HARNESS_PASS : HARNESS_FAIL;
    } else {
        res->status = HARNESS_ERROR;
    }
    free(r);
    free(sc);
    return res->status;
}
