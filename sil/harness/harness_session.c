/* harness_session.c — a run stepped one tick at a time; see harness_session.h. */
#include "harness_session.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "run_state.h"

struct harness_session {
    run_t run;
};

int harness_session_open(const scenario_t *sc, const harness_options_t *opt, harness_session_t **out,
                         char *err, size_t errlen)
{
    *out = NULL;
    harness_session_t *s = calloc(1, sizeof *s);
    if (s == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    run_t *r = &s->run;
    r->sc = sc;
    r->opt = opt;
    r->tp_ops = node_transport_select(opt->vcan, opt->pil);
    if (run_setup(r, err, errlen) != 0) {
        run_teardown(r);
        free(s);
        return -1;
    }
    run_record(r, 0.0);
    *out = s;
    return 0;
}

int harness_session_tick(harness_session_t *s, char *err, size_t errlen)
{
    bool plant_failed = false;
    return run_one_tick(&s->run, s->run.ticks, &plant_failed, err, errlen);
}

uint64_t harness_session_ticks(const harness_session_t *s)
{
    return s->run.ticks;
}

obc_emu_t *harness_session_obc(harness_session_t *s)
{
    return s->run.w.obc;
}

const plant_t *harness_session_plant(const harness_session_t *s)
{
    return s->run.plant;
}

void harness_session_close(harness_session_t *s)
{
    if (s != NULL) {
        run_teardown(&s->run);
        free(s);
    }
}
