/*
 * test_bit_errors.c — issue #7 "Corruption": every 1- and 2-bit error in an
 * OBC->ADE axis command is rejected by the ADE receive path (exhaustive, on
 * the frames of bit_errors.h), and the measurement itself can see an
 * accepted frame (a corruption with the CRC made valid again is accepted), so
 * "0 accepted" is a property of the receive path, not of the harness.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "bit_errors.h"
#include "e2e.h"

#define PERIODS 40U

static be_set_t g_set;

static int setup(void **state)
{
    (void)state;
    char err[160] = "";
    const int rc = be_init(&g_set, PERIODS, 7U, err, sizeof err);
    if (rc != 0) {
        print_error("%s\n", err);
    }
    return rc;
}

/* The data mask that turns frame f's bytes into data[] (CRC byte made valid). */
static uint64_t mask_to(const be_frame_t *f, uint8_t data[8])
{
    data[E2E_CRC_BYTE] = e2e_frame_crc((uint16_t)f->frame.id, data);
    uint64_t m = 0;
    for (unsigned i = 0; i < 8U; i++) {
        m |= (uint64_t)(uint8_t)(data[i] ^ f->frame.data[i]) << (8U * i);
    }
    return m;
}

static void frame_set_is_realistic(void **state)
{
    (void)state;
    assert_int_equal(g_set.n, (PERIODS - 1U) * 12U);
    unsigned ids[2][ADE_AXES] = { { 0 } };
    unsigned stops = 0, moves = 0;
    for (size_t i = 0; i < g_set.n; i++) {
        const be_frame_t *f = &g_set.frame[i];
        assert_int_equal(f->frame.len, 8);
        ids[f->side][f->clean.axis]++;
        if (f->clean.mode == CMD_MODE_STOP) {
            stops++;
        } else {
            assert_int_equal(f->clean.mode, f->clean.axis < ADE_DRV_AXES ? CMD_MODE_RATE : CMD_MODE_POSITION);
            moves++;
        }
    }
    for (unsigned s = 0; s < 2U; s++) {
        for (unsigned a = 0; a < ADE_AXES; a++) {
            assert_int_equal(ids[s][a], PERIODS - 1U);
        }
    }
    assert_true(stops > 0U && moves > 10U * stops);
    /* Unchanged, every frame is accepted with no effect beyond itself. */
    for (size_t i = 0; i < g_set.n; i++) {
        assert_int_equal(be_classify(&g_set, &g_set.frame[i], 0U, 0U, 8U), BE_ACC_SAME);
    }
}

static void every_1_bit_data_error_rejected(void **state)
{
    (void)state;
    be_count_t c;
    be_exhaustive(&g_set, 1U, &c);
    assert_int_equal(c.trials, g_set.n * 64U);
    assert_int_equal(be_accepted(&c), 0);
    assert_int_equal(c.by_class[BE_REJ_CRC], c.trials); /* the CRC alone catches them */
}

static void every_2_bit_data_error_rejected(void **state)
{
    (void)state;
    be_count_t c;
    be_exhaustive(&g_set, 2U, &c);
    assert_int_equal(c.trials, g_set.n * 2016U);
    assert_int_equal(be_accepted(&c), 0);
    assert_int_equal(c.by_class[BE_REJ_CRC], c.trials);
}

static void every_1_and_2_bit_id_error_rejected(void **state)
{
    (void)state;
    be_count_t c1, c2;
    be_id_errors(&g_set, 1U, &c1);
    be_id_errors(&g_set, 2U, &c2);
    assert_int_equal(c1.trials, g_set.n * 11U);
    assert_int_equal(c2.trials, g_set.n * 55U);
    assert_int_equal(be_accepted(&c1), 0);
    assert_int_equal(be_accepted(&c2), 0);
    /* An ID of another axis of the side fails the CRC (the data ID is in it). */
    assert_true(c1.by_class[BE_REJ_CRC] > 0U && c1.by_class[BE_REJ_ID] > 0U);
}

static void wrong_dlc(void **state)
{
    (void)state;
    be_count_t c;
    be_dlc_errors(&g_set, &c);
    assert_int_equal(c.trials, g_set.n * 15U);
    /* DLC 0..7 is a short frame: rejected; 9..15 means 8 bytes on classic CAN,
     * the port hands over the same 8 bytes: accepted, and nothing changed. */
    assert_int_equal(c.by_class[BE_REJ_LENGTH], g_set.n * 8U);
    assert_int_equal(c.by_class[BE_ACC_SAME], g_set.n * 7U);
    assert_int_equal(c.by_class[BE_ACC_CHANGED], 0);
}

static void measurement_sees_an_accepted_corruption(void **state)
{
    (void)state;
    const be_frame_t *f = &g_set.frame[g_set.n / 2U];
    uint8_t d[8];
    memcpy(d, f->frame.data, 8);
    d[3] ^= 0x01U; /* Target's high byte: a different command */
    assert_int_equal(be_classify(&g_set, f, mask_to(f, d), 0U, 8U), BE_ACC_CHANGED);
    /* The same with the alive counter one back (a repeat): the counter check. */
    memcpy(d, f->frame.data, 8);
    const uint8_t ctr = d[1] & 0x0FU;
    d[1] = (uint8_t)((d[1] & 0xF0U) | ((ctr + 14U) % 15U));
    assert_int_equal(be_classify(&g_set, f, mask_to(f, d), 0U, 8U), BE_REJ_COUNTER);
    /* A mode of 3 is refused by cmd.c; a target outside the axis by the axis. */
    memcpy(d, f->frame.data, 8);
    d[1] = (uint8_t)((d[1] & 0x0FU) | 0x30U);
    assert_int_equal(be_classify(&g_set, f, mask_to(f, d), 0U, 8U), BE_REJ_MODE);
    const be_frame_t *s = NULL;
    for (size_t i = 0; i < g_set.n && s == NULL; i++) {
        if (g_set.frame[i].clean.axis >= ADE_DRV_AXES && g_set.frame[i].clean.mode == CMD_MODE_POSITION) {
            s = &g_set.frame[i];
        }
    }
    assert_non_null(s);
    memcpy(d, s->frame.data, 8);
    d[2] = 0xFFU; /* 3.2767 rad: beyond the STR joint range */
    d[3] = 0x7FU;
    assert_int_equal(be_classify(&g_set, s, mask_to(s, d), 0U, 8U), BE_REJ_AXIS);
}

/* The CRC-8 alone over the 64 frame bits: Hamming distance 3 (every 1- and
 * 2-bit error detected, some 3-bit ones not). The counts are properties of
 * the polynomial 0x1D at this length (checked by an independent bitwise
 * implementation when they were recorded): 198 of the 41 664 3-bit patterns
 * (0.475 %) and 2 453 of the 635 376 4-bit ones (0.386 %). */
static void crc_alone_has_distance_3(void **state)
{
    (void)state;
    uint64_t total = 0;
    assert_int_equal(be_crc_undetected(1U, &total), 0);
    assert_int_equal(total, 64U);
    assert_int_equal(be_crc_undetected(2U, &total), 0);
    assert_int_equal(total, 2016U);
    assert_int_equal(be_crc_undetected(3U, &total), 198U);
    assert_int_equal(total, 41664U);
    assert_int_equal(be_crc_undetected(4U, &total), 2453U);
    assert_int_equal(total, 635376U);
}

static void random_3_to_8_bits_mostly_rejected(void **state)
{
    (void)state;
    for (unsigned n = 3U; n <= 8U; n++) {
        be_count_t c;
        be_random(&g_set, n, 20000U, 11U, &c);
        assert_int_equal(c.trials, 20000U);
        /* 2^-8 of the patterns pass the CRC; the counter and the decoders
         * take part of the rest: the residual must stay below 1 %. */
        assert_true(be_accepted(&c) * 100U < c.trials);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(frame_set_is_realistic),
        cmocka_unit_test(every_1_bit_data_error_rejected),
        cmocka_unit_test(every_2_bit_data_error_rejected),
        cmocka_unit_test(every_1_and_2_bit_id_error_rejected),
        cmocka_unit_test(wrong_dlc),
        cmocka_unit_test(measurement_sees_an_accepted_corruption),
        cmocka_unit_test(crc_alone_has_distance_3),
        cmocka_unit_test(random_3_to_8_bits_mostly_rejected),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
