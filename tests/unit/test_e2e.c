/* Unit tests of firmware/core/e2e: CRC-8 SAE J1850 and the alive-counter rule. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "e2e.h"

static uint8_t crc_of(const uint8_t *d, uint32_t n)
{
    return (uint8_t)(e2e_crc8_update(0xFFU, d, n) ^ 0xFFU);
}

static void test_crc8_matches_published_sae_j1850_check_values(void **state)
{
    (void)state;
    const uint8_t check[] = "123456789";
    assert_int_equal(crc_of(check, 9U), 0x4B);
    /* AUTOSAR CRC library specification examples for CRC8 (SAE J1850). */
    const uint8_t v1[] = { 0x00, 0x00, 0x00, 0x00 };
    const uint8_t v2[] = { 0xF2, 0x01, 0x83 };
    const uint8_t v3[] = { 0x0F, 0xAA, 0x00, 0x55 };
    const uint8_t v4[] = { 0x00, 0xFF, 0x55, 0x11 };
    const uint8_t v5[] = { 0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF };
    const uint8_t v6[] = { 0x92, 0x6B, 0x55 };
    const uint8_t v7[] = { 0xFF, 0xFF, 0xFF, 0xFF };
    assert_int_equal(crc_of(v1, 4U), 0x59);
    assert_int_equal(crc_of(v2, 3U), 0x37);
    assert_int_equal(crc_of(v3, 4U), 0x79);
    assert_int_equal(crc_of(v4, 4U), 0xB8);
    assert_int_equal(crc_of(v5, 9U), 0xCB);
    assert_int_equal(crc_of(v6, 3U), 0x8C);
    assert_int_equal(crc_of(v7, 4U), 0x74);
}

static void test_crc8_table_equals_the_bitwise_polynomial_division(void **state)
{
    (void)state;
    for (unsigned v = 0; v < 256; v++) {
        uint8_t c = (uint8_t)v;
        for (int bit = 0; bit < 8; bit++) {
            c = (c & 0x80U) ? (uint8_t)((uint8_t)(c << 1) ^ 0x1DU) : (uint8_t)(c << 1);
        }
        const uint8_t zero = 0;
        assert_int_equal(e2e_crc8_update((uint8_t)v, &zero, 1U), c);
    }
}

static void make_frame(e2e_tx_t *tx, uint16_t id, uint8_t f[8], uint8_t seed)
{
    for (uint8_t i = 1U; i < 8U; i++) {
        f[i] = (uint8_t)(seed * 37U + i * 11U);
    }
    e2e_protect(tx, id, f);
}

static void test_protected_frame_passes_and_counts_up(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_rx_t rx;
    e2e_tx_init(&tx);
    e2e_rx_init(&rx, 2U);
    for (uint8_t k = 0U; k < 40U; k++) {
        uint8_t f[8];
        make_frame(&tx, 0x101U, f, k);
        assert_int_equal(f[1] & 0x0F, k % 15U);
        assert_int_equal(e2e_check(&rx, 0x101U, f, 8U), E2E_OK);
    }
}

static void test_every_single_and_double_bit_error_is_detected(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_tx_init(&tx);
    uint8_t good[8];
    make_frame(&tx, 0x113U, good, 5U);
    uint32_t missed = 0U;
    for (uint32_t a = 0U; a < 64U; a++) {
        for (uint32_t b = a; b < 64U; b++) {
            uint8_t f[8];
            memcpy(f, good, 8U);
            f[a / 8U] ^= (uint8_t)(1U << (a % 8U));
            if (b != a) {
                f[b / 8U] ^= (uint8_t)(1U << (b % 8U));
            }
            if (e2e_frame_crc(0x113U, f) == f[0]) {
                missed++;
            }
        }
    }
    assert_int_equal(missed, 0U);
}

static void test_frame_built_for_another_id_fails_the_crc(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_rx_t rx;
    e2e_tx_init(&tx);
    e2e_rx_init(&rx, 2U);
    uint8_t f[8];
    make_frame(&tx, 0x110U, f, 1U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_BAD_CRC);
    assert_false(rx.synced);
}

static void test_repeated_counter_is_rejected(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_rx_t rx;
    e2e_tx_init(&tx);
    e2e_rx_init(&rx, 2U);
    uint8_t f[8];
    make_frame(&tx, 0x100U, f, 1U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_OK);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_REPEATED);
}

static void test_small_loss_is_accepted_and_reported_large_jump_rejected_then_resynced(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_rx_t rx;
    e2e_tx_init(&tx);
    e2e_rx_init(&rx, 2U);
    uint8_t f[8];
    make_frame(&tx, 0x100U, f, 1U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_OK);
    make_frame(&tx, 0x100U, f, 2U); /* lost */
    make_frame(&tx, 0x100U, f, 3U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_OK_LOST);
    assert_int_equal(rx.lost_frames, 1U);
    for (uint8_t k = 0U; k < 4U; k++) {
        make_frame(&tx, 0x100U, f, k); /* four lost: delta 5 */
    }
    make_frame(&tx, 0x100U, f, 9U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_WRONG_SEQUENCE);
    make_frame(&tx, 0x100U, f, 10U);
    assert_int_equal(e2e_check(&rx, 0x100U, f, 8U), E2E_OK);
}

static void test_counter_wraps_from_14_to_0(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_rx_t rx;
    e2e_tx_init(&tx);
    tx.counter = 14U;
    e2e_rx_init(&rx, 1U);
    uint8_t f[8];
    make_frame(&tx, 0x80U, f, 1U);
    assert_int_equal(f[1] & 0x0F, 14);
    assert_int_equal(e2e_check(&rx, 0x80U, f, 8U), E2E_OK);
    make_frame(&tx, 0x80U, f, 2U);
    assert_int_equal(f[1] & 0x0F, 0);
    assert_int_equal(e2e_check(&rx, 0x80U, f, 8U), E2E_OK);
}

static void test_counter_15_and_wrong_length_are_rejected(void **state)
{
    (void)state;
    e2e_rx_t rx;
    e2e_rx_init(&rx, 0U);
    assert_int_equal(rx.max_delta, 1U);
    uint8_t f[8] = { 0, 0x0F, 1, 2, 3, 4, 5, 6 };
    f[0] = e2e_frame_crc(0x80U, f);
    assert_int_equal(e2e_check(&rx, 0x80U, f, 8U), E2E_BAD_COUNTER);
    assert_int_equal(e2e_check(&rx, 0x80U, f, 7U), E2E_WRONG_LENGTH);
    assert_int_equal(e2e_check(&rx, 0x80U, f, 0U), E2E_WRONG_LENGTH);
    assert_false(rx.synced);
}

static void test_protect_keeps_the_high_nibble_of_the_counter_byte(void **state)
{
    (void)state;
    e2e_tx_t tx;
    e2e_tx_init(&tx);
    uint8_t f[8] = { 0, 0x20, 0, 0, 0, 0, 0, 0 };
    e2e_protect(&tx, 0x100U, f);
    assert_int_equal(f[1], 0x20);
    assert_int_equal(tx.counter, 1U);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc8_matches_published_sae_j1850_check_values),
        cmocka_unit_test(test_crc8_table_equals_the_bitwise_polynomial_division),
        cmocka_unit_test(test_protected_frame_passes_and_counts_up),
        cmocka_unit_test(test_every_single_and_double_bit_error_is_detected),
        cmocka_unit_test(test_frame_built_for_another_id_fails_the_crc),
        cmocka_unit_test(test_repeated_counter_is_rejected),
        cmocka_unit_test(test_small_loss_is_accepted_and_reported_large_jump_rejected_then_resynced),
        cmocka_unit_test(test_counter_wraps_from_14_to_0),
        cmocka_unit_test(test_counter_15_and_wrong_length_are_rejected),
        cmocka_unit_test(test_protect_keeps_the_high_nibble_of_the_counter_byte),
    };
    return cmocka_run_group_tests_name("e2e", tests, NULL, NULL);
}
