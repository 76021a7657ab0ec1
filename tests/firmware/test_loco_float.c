/*
 * test_loco_float.c — the locomotion library's float intake (loco_float.h):
 * finiteness tested on the bit pattern, the copy identical bit for bit, the
 * range check and the order in which two errors are reported.
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "loco_float.h"

static float from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static uint32_t bits_of(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static void test_non_finite_values_are_refused_and_leave_zero(void **state)
{
    (void)state;
    /* quiet and signalling NaNs of both signs, both infinities */
    const uint32_t bad[] = { 0x7FC00000U, 0xFFC00000U, 0x7F800001U, 0xFFBFFFFFU, 0x7F800000U, 0xFF800000U };
    for (unsigned k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        const float in = from_bits(bad[k]);
        float out = 42.0f;
        assert_false(loco_finite_copy(&in, &out));
        assert_true(bits_of(out) == 0U);
    }
}

static void test_finite_values_are_copied_bit_for_bit(void **state)
{
    (void)state;
    const float good[] = { 0.0f,       -0.0f,   1.0f,         -1.5f,         FLT_MAX,
                           -FLT_MAX,   FLT_MIN, FLT_TRUE_MIN, -FLT_TRUE_MIN, from_bits(0x7F7FFFFFU),
                           3.14159274f };
    for (unsigned k = 0; k < sizeof good / sizeof good[0]; k++) {
        float out = 42.0f;
        assert_true(loco_finite_copy(&good[k], &out));
        assert_true(bits_of(out) == bits_of(good[k]));
    }
}

static void test_take_float_checks_the_range_and_leaves_lo_on_error(void **state)
{
    (void)state;
    float out = 0.0f;
    const float in = 5.0f;
    assert_int_equal(loco_take_float(&in, 0.0f, 10.0f, LOCO_ERR_BAD_PARAM, &out), LOCO_OK);
    assert_true(out == 5.0f);
    assert_int_equal(loco_take_float(&in, 5.0f, 5.0f, LOCO_ERR_BAD_PARAM, &out),
                     LOCO_OK); /* bounds included */
    assert_int_equal(loco_take_float(&in, 6.0f, 10.0f, LOCO_ERR_BAD_LIMITS, &out), LOCO_ERR_BAD_LIMITS);
    assert_true(out == 6.0f);
    assert_int_equal(loco_take_float(&in, 0.0f, 4.0f, LOCO_ERR_BAD_DT, &out), LOCO_ERR_BAD_DT);
    assert_true(out == 0.0f);
    const float nan_in = NAN;
    out = 9.0f;
    assert_int_equal(loco_take_float(&nan_in, 1.0f, 10.0f, LOCO_ERR_BAD_PARAM, &out), LOCO_ERR_NOT_FINITE);
    assert_true(out == 1.0f);
    const float inf_in = -INFINITY;
    assert_int_equal(loco_take_float(&inf_in, -FLT_MAX, FLT_MAX, LOCO_ERR_BAD_PARAM, &out),
                     LOCO_ERR_NOT_FINITE);
}

static void test_first_error_reports_not_finite_first_then_the_first_error(void **state)
{
    (void)state;
    assert_int_equal(loco_first_error(LOCO_OK, LOCO_OK), LOCO_OK);
    assert_int_equal(loco_first_error(LOCO_OK, LOCO_ERR_BAD_PARAM), LOCO_ERR_BAD_PARAM);
    assert_int_equal(loco_first_error(LOCO_ERR_BAD_GEOMETRY, LOCO_ERR_BAD_PARAM), LOCO_ERR_BAD_GEOMETRY);
    assert_int_equal(loco_first_error(LOCO_ERR_BAD_GEOMETRY, LOCO_ERR_NOT_FINITE), LOCO_ERR_NOT_FINITE);
    assert_int_equal(loco_first_error(LOCO_ERR_NOT_FINITE, LOCO_OK), LOCO_ERR_NOT_FINITE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_non_finite_values_are_refused_and_leave_zero),
        cmocka_unit_test(test_finite_values_are_copied_bit_for_bit),
        cmocka_unit_test(test_take_float_checks_the_range_and_leaves_lo_on_error),
        cmocka_unit_test(test_first_error_reports_not_finite_first_then_the_first_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
