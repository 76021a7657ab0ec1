/* Tests of fmu/fmi2_cs.c and fmu/fmi2_values.c (the FMI 2.0 Co-Simulation API
 * over a model table) and fmu/fmu_xml.c, with a small model of their own: a
 * counter whose output is the sum of its input over the steps' milliseconds.
 * The life cycle, the refusals (type, GUID, resources, wrong-type or
 * read-only values, parameters after initialisation, steps that are not
 * whole ms or not at the current time, a failing start or step), the
 * logger's '%' escaping and the description's units and starts. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include <fmi2Functions.h>

#include "fmu_model.h"
#include "fmu_xml.h"

enum { V_GAIN = 0, V_NAME, V_IN, V_OUT, V_FLAG, V_N };

static void describe(fmu_var_t *v)
{
    fmu_var(&v[V_GAIN], FMU_INTEGER, FMU_PARAMETER, NULL, 2, "gain; 0 makes start fail", "gain");
    fmu_var(&v[V_NAME], FMU_STRING, FMU_PARAMETER, NULL, 0, "a name", "name");
    v[V_NAME].start_str = "abc";
    fmu_var(&v[V_IN], FMU_REAL, FMU_INPUT, "A", 1.5, "input; negative makes the step fail", "in");
    fmu_var(&v[V_OUT], FMU_REAL, FMU_OUTPUT, "m", 0, "sum", "out");
    fmu_var(&v[V_FLAG], FMU_BOOLEAN, FMU_OUTPUT, NULL, 0, "stepped once", "flag");
}

static int start(fmu_inst_t *fi, char *err, size_t errlen)
{
    if (fi->val[V_GAIN] == 0.0) {
        snprintf(err, errlen, "gain 0 %% refused");
        return -1;
    }
    fi->state = malloc(1);
    return 0;
}

static int step(fmu_inst_t *fi, unsigned ms, char *err, size_t errlen)
{
    if (fi->val[V_IN] < 0.0) {
        snprintf(err, errlen, "negative input");
        return -1;
    }
    fi->val[V_OUT] += fi->val[V_GAIN] * fi->val[V_IN] * ms;
    fi->val[V_FLAG] = 1.0;
    return 0;
}

static void stop(fmu_inst_t *fi)
{
    free(fi->state);
    fi->state = NULL;
}

const fmu_model_t fmu_model = { "counter", "{guid-of-the-test}", "test model", V_N, describe, start, step,
                                stop };

static char last_msg[1024];
static int n_msgs;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status st, fmi2String cat,
                   fmi2String msg, ...)
{
    (void)env, (void)name, (void)st, (void)cat;
    snprintf(last_msg, sizeof last_msg, "%s", msg);
    n_msgs++;
}

static const fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };

static fmi2Component make(const char *guid, const char *res)
{
    return fmi2Instantiate("t", fmi2CoSimulation, guid, res, &cb, fmi2False, fmi2False);
}

static fmi2Component ready(void)
{
    fmi2Component c = make("{guid-of-the-test}", "file:///tmp");
    assert_non_null(c);
    assert_int_equal(fmi2SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(fmi2EnterInitializationMode(c), fmi2OK);
    assert_int_equal(fmi2ExitInitializationMode(c), fmi2OK);
    return c;
}

static void instantiate_refuses_model_exchange_a_foreign_guid_and_bad_resources(void **state)
{
    (void)state;
    n_msgs = 0;
    assert_null(fmi2Instantiate("t", fmi2ModelExchange, "{guid-of-the-test}", "file:///tmp", &cb, 0, 0));
    assert_null(make("{other}", "file:///tmp"));
    assert_null(make("{guid-of-the-test}", "http://example/x"));
    assert_null(make("{guid-of-the-test}", "file:///no/such/folder"));
    assert_null(make("{guid-of-the-test}", NULL));
    assert_int_equal(n_msgs, 5);
    assert_non_null(strstr(last_msg, "not a readable folder"));
}

static void resource_uris_are_percent_decoded_with_or_without_authority(void **state)
{
    (void)state;
    const char *uris[] = { "file:///tmp/", "file:/tmp", "file://localhost/tmp", "file:///%74mp" };
    for (size_t i = 0; i < sizeof uris / sizeof uris[0]; i++) {
        fmi2Component c = make("{guid-of-the-test}", uris[i]);
        assert_non_null(c);
        fmi2FreeInstance(c);
    }
}

static void start_values_then_steps_of_whole_ms_add_up(void **state)
{
    (void)state;
    fmi2Component c = ready();
    const fmi2ValueReference out = V_OUT, flag = V_FLAG, name = V_NAME;
    fmi2Real v = -1;
    fmi2Boolean b = fmi2True;
    fmi2String s = NULL;
    assert_int_equal(fmi2GetReal(c, &out, 1, &v), fmi2OK);
    assert_true(v == 0.0);
    assert_int_equal(fmi2GetBoolean(c, &flag, 1, &b), fmi2OK);
    assert_int_equal(b, fmi2False);
    assert_int_equal(fmi2GetString(c, &name, 1, &s), fmi2OK);
    assert_string_equal(s, "abc");
    assert_int_equal(fmi2DoStep(c, 0.0, 0.003, fmi2True), fmi2OK);
    assert_int_equal(fmi2DoStep(c, 0.003, 0.010, fmi2True), fmi2OK);
    assert_int_equal(fmi2GetReal(c, &out, 1, &v), fmi2OK);
    assert_true(v == 2 * 1.5 * 13);
    fmi2Real t = 0;
    assert_int_equal(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t), fmi2OK);
    assert_true(t > 0.0129 && t < 0.0131);
    assert_int_equal(fmi2Terminate(c), fmi2OK);
    fmi2FreeInstance(c);
}

static void steps_that_are_not_whole_ms_or_not_now_are_refused(void **state)
{
    (void)state;
    fmi2Component c = ready();
    assert_int_equal(fmi2DoStep(c, 0.0, 0.0015, fmi2True), fmi2Error);
    assert_int_equal(fmi2DoStep(c, 0.0, 0.0, fmi2True), fmi2Error);
    assert_int_equal(fmi2DoStep(c, 0.0, -0.001, fmi2True), fmi2Error);
    assert_int_equal(fmi2DoStep(c, 0.5, 0.001, fmi2True), fmi2Error);
    assert_non_null(strstr(last_msg, "whole number of ms"));
    assert_int_equal(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2OK);
    fmi2FreeInstance(c);
}

static void outputs_wrong_types_unknown_refs_and_late_parameters_are_refused(void **state)
{
    (void)state;
    fmi2Component c = ready();
    const fmi2ValueReference out = V_OUT, gain = V_GAIN, in = V_IN, bad = 99;
    const fmi2Real one = 1.0;
    const fmi2Integer three = 3;
    fmi2Integer i = 0;
    assert_int_equal(fmi2SetReal(c, &out, 1, &one), fmi2Error);
    assert_int_equal(fmi2SetInteger(c, &gain, 1, &three), fmi2Error);
    assert_non_null(strstr(last_msg, "cannot be set now"));
    assert_int_equal(fmi2SetInteger(c, &in, 1, &three), fmi2Error);
    assert_int_equal(fmi2GetInteger(c, &bad, 1, &i), fmi2Error);
    assert_int_equal(fmi2SetReal(c, &in, 1, &one), fmi2OK);
    assert_int_equal(fmi2GetInteger(c, &gain, 1, &i), fmi2OK);
    assert_int_equal(i, 2);
    assert_int_equal(fmi2SetReal(NULL, &in, 1, &one), fmi2Error);
    fmi2FreeInstance(c);
}

static void a_failing_start_is_logged_with_its_percent_escaped(void **state)
{
    (void)state;
    fmi2Component c = make("{guid-of-the-test}", "file:///tmp");
    const fmi2ValueReference gain = V_GAIN;
    const fmi2Integer zero = 0;
    assert_int_equal(fmi2EnterInitializationMode(c), fmi2OK);
    assert_int_equal(fmi2SetInteger(c, &gain, 1, &zero), fmi2OK);
    assert_int_equal(fmi2ExitInitializationMode(c), fmi2Error);
    assert_string_equal(last_msg, "gain 0 %% refused");
    assert_int_equal(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2Error);
    assert_int_equal(fmi2Reset(c), fmi2OK);
    assert_int_equal(fmi2EnterInitializationMode(c), fmi2OK);
    assert_int_equal(fmi2ExitInitializationMode(c), fmi2OK);
    fmi2FreeInstance(c);
}

static void a_failing_step_leaves_the_instance_in_error(void **state)
{
    (void)state;
    fmi2Component c = ready();
    const fmi2ValueReference in = V_IN;
    const fmi2Real neg = -1.0;
    assert_int_equal(fmi2SetReal(c, &in, 1, &neg), fmi2OK);
    assert_int_equal(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2Error);
    assert_string_equal(last_msg, "negative input");
    assert_int_equal(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2Error);
    assert_int_equal(fmi2Terminate(c), fmi2Error);
    fmi2FreeInstance(c);
}

static void two_instances_keep_their_own_values(void **state)
{
    (void)state;
    fmi2Component a = ready(), b = ready();
    const fmi2ValueReference in = V_IN, out = V_OUT;
    const fmi2Real two = 2.0;
    assert_int_equal(fmi2SetReal(b, &in, 1, &two), fmi2OK);
    assert_int_equal(fmi2DoStep(a, 0.0, 0.001, fmi2True), fmi2OK);
    assert_int_equal(fmi2DoStep(b, 0.0, 0.001, fmi2True), fmi2OK);
    fmi2Real va = 0, vb = 0;
    fmi2GetReal(a, &out, 1, &va);
    fmi2GetReal(b, &out, 1, &vb);
    assert_true(va == 3.0);
    assert_true(vb == 4.0);
    fmi2FreeInstance(a);
    fmi2FreeInstance(b);
}

static void optional_parts_are_not_offered(void **state)
{
    (void)state;
    fmi2Component c = ready();
    fmi2FMUstate st = NULL;
    fmi2Status s = fmi2OK;
    assert_int_equal(fmi2GetFMUstate(c, &st), fmi2Error);
    assert_int_equal(fmi2CancelStep(c), fmi2Error);
    assert_int_equal(fmi2GetStatus(c, fmi2DoStepStatus, &s), fmi2Discard);
    assert_string_equal(fmi2GetVersion(), "2.0");
    assert_string_equal(fmi2GetTypesPlatform(), "default");
    fmi2FreeInstance(c);
    fmi2FreeInstance(NULL);
}

static void the_description_declares_used_units_and_starts_of_non_outputs(void **state)
{
    (void)state;
    fmu_var_t vars[V_N];
    describe(vars);
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_int_equal(fmu_write_xml(&fmu_model, vars, 5.0, fp), 0);
    fclose(fp);
    assert_non_null(strstr(buf, "<Unit name=\"A\">"));
    assert_non_null(strstr(buf, "<Unit name=\"m\">"));
    assert_null(strstr(buf, "<Unit name=\"rad\">"));
    assert_non_null(strstr(buf, "<String start=\"abc\"/>"));
    assert_non_null(strstr(buf, "<Real unit=\"m\"/>"));
    assert_non_null(strstr(buf, "causality=\"parameter\" variability=\"fixed\" initial=\"exact\""));
    assert_non_null(strstr(buf, "<Unknown index=\"4\" dependencies=\"\"/>"));
    assert_non_null(strstr(buf, "stopTime=\"5\""));
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(instantiate_refuses_model_exchange_a_foreign_guid_and_bad_resources),
        cmocka_unit_test(resource_uris_are_percent_decoded_with_or_without_authority),
        cmocka_unit_test(start_values_then_steps_of_whole_ms_add_up),
        cmocka_unit_test(steps_that_are_not_whole_ms_or_not_now_are_refused),
        cmocka_unit_test(outputs_wrong_types_unknown_refs_and_late_parameters_are_refused),
        cmocka_unit_test(a_failing_start_is_logged_with_its_percent_escaped),
        cmocka_unit_test(a_failing_step_leaves_the_instance_in_error),
        cmocka_unit_test(two_instances_keep_their_own_values),
        cmocka_unit_test(optional_parts_are_not_offered),
        cmocka_unit_test(the_description_declares_used_units_and_starts_of_non_outputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
