/* Tests of sil/harness/node_transport and its transports' contract: the
 * options select the transport, every transport fills every operation, the
 * NULL-safe calls are neutral without a transport, an in-process transport
 * gives both ADEs and no timing, and a transport that cannot open returns -1
 * with one line, no transport and nothing left behind. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "node_transport.h"

static void test_the_options_select_the_transport(void **state)
{
    (void)state;
    harness_vcan_options_t v;
    memset(&v, 0, sizeof v);
    assert_ptr_equal(node_transport_select(NULL, NULL), &node_inproc_ops);
    assert_ptr_equal(node_transport_select(&v, NULL), &node_vcan_ops);
    v.external_obc = true;
    assert_ptr_equal(node_transport_select(&v, NULL), &node_rt_ops);
    pil_options_t p;
    memset(&p, 0, sizeof p);
    assert_ptr_equal(node_transport_select(NULL, &p), &node_pil_ops);
    assert_true(node_pil_ops.obc_in_process);
    assert_false(node_rt_ops.obc_in_process);
    assert_true(node_inproc_ops.obc_in_process && node_vcan_ops.obc_in_process);
}

static void test_every_transport_fills_every_operation(void **state)
{
    (void)state;
    const node_transport_ops_t *all[4] = { &node_inproc_ops, &node_vcan_ops, &node_rt_ops, &node_pil_ops };
    for (int i = 0; i < 4; i++) {
        const node_transport_ops_t *o = all[i];
        assert_non_null(o->name);
        assert_non_null(o->open);
        assert_non_null(o->tick_begin);
        assert_non_null(o->exchange);
        assert_non_null(o->take_motors);
        assert_non_null(o->obc_step);
        assert_non_null(o->ade_port);
        assert_non_null(o->timing);
        assert_non_null(o->summary_json);
        assert_non_null(o->close);
    }
}

static void test_without_a_transport_the_calls_are_neutral(void **state)
{
    (void)state;
    assert_null(node_transport_ade_port(NULL, 0));
    assert_null(node_transport_ade_port(NULL, 1));
    node_timing_t t;
    memset(&t, 0xA5, sizeof t);
    node_transport_timing(NULL, &t);
    assert_int_equal(t.late_ticks, 0);
    assert_false(t.wire_load);
    node_transport_summary_json(NULL, NULL); /* must not touch the writer */
    node_transport_close(NULL);
}

static void test_in_process_gives_both_ades_and_no_timing(void **state)
{
    (void)state;
    node_wiring_t w;
    memset(&w, 0, sizeof w);
    node_transport_t *t = NULL;
    char err[256] = "";
    assert_int_equal(node_inproc_ops.open(&t, &w, err, sizeof err), 0);
    assert_non_null(t);
    assert_ptr_equal(t->ops, &node_inproc_ops);
    assert_ptr_equal(t->w, &w);
    const ade_port_sil_t *l = node_transport_ade_port(t, 0), *r = node_transport_ade_port(t, 1);
    assert_non_null(l);
    assert_non_null(r);
    assert_int_equal(l->ade.side, ADE_SIDE_L);
    assert_int_equal(r->ade.side, ADE_SIDE_R);
    assert_int_equal(l->steps, 0);
    node_timing_t tm;
    node_transport_timing(t, &tm);
    assert_int_equal(tm.late_ticks, 0);
    assert_false(tm.wire_load);
    node_transport_close(t);
}

static void test_plant_only_refuses_bus_faults(void **state)
{
    (void)state;
    scenario_t *sc = calloc(1, sizeof *sc);
    assert_non_null(sc);
    strcpy(sc->path, "x.yaml");
    sc->faults.count = 1;
    harness_vcan_options_t v;
    memset(&v, 0, sizeof v);
    v.external_obc = true;
    node_wiring_t w;
    memset(&w, 0, sizeof w);
    w.sc = sc;
    w.vcan = &v;
    node_transport_t *t = NULL;
    char err[256] = "";
    assert_int_equal(node_rt_ops.open(&t, &w, err, sizeof err), -1);
    assert_null(t);
    assert_non_null(strstr(err, "x.yaml: faults: need the bus model"));
    free(sc);
}

static void test_socketcan_transports_fail_cleanly_without_the_interface(void **state)
{
    (void)state;
    scenario_t *sc = calloc(1, sizeof *sc);
    assert_non_null(sc);
    harness_vcan_options_t v;
    memset(&v, 0, sizeof v);
    v.flight_if = "nosuchcan0";
    v.io_if = "nosuchcan1";
    v.external_ade = true;
    node_wiring_t w;
    memset(&w, 0, sizeof w);
    w.sc = sc;
    w.vcan = &v;
    const node_transport_ops_t *ops[2] = { &node_vcan_ops, &node_rt_ops };
    for (int i = 0; i < 2; i++) {
        v.external_obc = i == 1;
        node_transport_t *t = NULL;
        char err[256] = "";
        assert_int_equal(ops[i]->open(&t, &w, err, sizeof err), -1);
        assert_null(t);
        assert_true(err[0] != '\0');
        assert_null(strchr(err, '\n'));
    }
    free(sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_options_select_the_transport),
        cmocka_unit_test(test_every_transport_fills_every_operation),
        cmocka_unit_test(test_without_a_transport_the_calls_are_neutral),
        cmocka_unit_test(test_in_process_gives_both_ades_and_no_timing),
        cmocka_unit_test(test_plant_only_refuses_bus_faults),
        cmocka_unit_test(test_socketcan_transports_fail_cleanly_without_the_interface),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
