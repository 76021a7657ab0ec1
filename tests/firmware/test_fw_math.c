/* Unit tests of firmware/core/fw_math: the shared float helpers. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <float.h>
#include <math.h>
#include <cmocka.h>

#include "fw_math.h"

static void test_is_finite_rejects_nan_and_both_infinities(void **state)
{
    (void)state;
    assert_true(fw_is_finite(0.0f));
    assert_true(fw_is_finite(-FLT_MAX));
    assert_true(fw_is_finite(FLT_MAX));
    assert_true(fw_is_finite(FLT_MIN));
    assert_false(fw_is_finite(NAN));
    assert_false(fw_is_finite(INFINITY));
    assert_false(fw_is_finite(-INFINITY));
}

static void test_sign_gives_no_direction_to_zero(void **state)
{
    (void)state;
    assert_int_equal(fw_sign_i8(3.5f), 1);
    assert_int_equal(fw_sign_i8(-1e-30f), -1);
    assert_int_equal(fw_sign_i8(0.0f), 0);
    assert_int_equal(fw_sign_i8(-0.0f), 0);
    assert_int_equal(fw_sign_i8(NAN), 0);
}

static void test_clamp_abs_limits_both_sides_and_passes_values_inside(void **state)
{
    (void)state;
    assert_float_equal(fw_clamp_abs(2.0f, 1.5f), 1.5, 0.0);
    assert_float_equal(fw_clamp_abs(-2.0f, 1.5f), -1.5, 0.0);
    assert_float_equal(fw_clamp_abs(0.25f, 1.5f), 0.25, 0.0);
    assert_float_equal(fw_clamp_abs(-0.25f, 0.0f), 0.0, 0.0);
}

static float from_bits_or(uint32_t bits, float fallback, bool *finite)
{
    float v = fallback;
    *finite = fw_float_from_bits(bits, &v);
    return v;
}

static void test_float_from_bits_takes_every_finite_pattern_and_refuses_nan_and_infinities(void **state)
{
    (void)state;
    bool ok;
    /* Both signs' largest finite, zeros, the smallest subnormal: taken as they are. */
    assert_true(from_bits_or(0x7F7FFFFFU, 0.0f, &ok) == FLT_MAX && ok);
    assert_true(from_bits_or(0xFF7FFFFFU, 0.0f, &ok) == -FLT_MAX && ok);
    assert_true(from_bits_or(0x00000000U, 1.0f, &ok) == 0.0f && ok);
    assert_true(signbit(from_bits_or(0x80000000U, 1.0f, &ok)) && ok);
    assert_true(from_bits_or(0x00000001U, 0.0f, &ok) > 0.0f && ok);
    assert_true(from_bits_or(0x40200000U, 0.0f, &ok) == 2.5f && ok);
    /* Infinities and NaNs of either sign (quiet, signalling, payloads): refused, *out untouched. */
    const uint32_t bad[] = { 0x7F800000U, 0xFF800000U, 0x7FC00000U, 0xFFC00000U, 0x7F800001U, 0xFFFFFFFFU };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_true(from_bits_or(bad[i], 7.0f, &ok) == 7.0f);
        assert_false(ok);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_is_finite_rejects_nan_and_both_infinities),
        cmocka_unit_test(test_sign_gives_no_direction_to_zero),
        cmocka_unit_test(test_clamp_abs_limits_both_sides_and_passes_values_inside),
        cmocka_unit_test(test_float_from_bits_takes_every_finite_pattern_and_refuses_nan_and_infinities),
    };
    return cmocka_run_group_tests_name("fw_math", tests, NULL, NULL);
}
