/*
 * harness_session.h — a SIL run stepped from outside, one 1 ms tick at a
 * time, for a master that decides the OBC's commands while the run goes on
 * (rover.fmu, fmu/rover_fmu.c, issue 17). The ticks are harness_run's
 * (harness.h: plant frames, the ADEs' exchange, the OBC, 1 ms of plant, the
 * record); what harness_run adds around them (expectations, summary.json,
 * report) is not done here. Logs go to opt->out_dir as in harness_run
 * (flight.log, io.log, signals.csv, obc_events.csv at close).
 */
#ifndef HARNESS_SESSION_H
#define HARNESS_SESSION_H

#include <stddef.h>
#include <stdint.h>

#include "harness.h"

typedef struct harness_session harness_session_t;

/* Sets the run of sc up (sc and opt must outlive the session) and records
 * the row at t = 0. 0, or -1 with one line in err (nothing to close). */
int harness_session_open(const scenario_t *sc, const harness_options_t *opt, harness_session_t **out,
                         char *err, size_t errlen);

/* The next tick. 0, or -1 with one line in err (the session must then be closed). */
int harness_session_tick(harness_session_t *s, char *err, size_t errlen);

/* Ticks done so far (the simulated time in ms). */
uint64_t harness_session_ticks(const harness_session_t *s);

/* The OBC emulator, to give it commands (obc_emu_append) and read it. */
obc_emu_t *harness_session_obc(harness_session_t *s);

/* The plant, to read its truth. */
const plant_t *harness_session_plant(const harness_session_t *s);

/* Closes every output and frees everything. NULL is accepted. */
void harness_session_close(harness_session_t *s);

#endif /* HARNESS_SESSION_H */
