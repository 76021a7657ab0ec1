/**
 * @file good.h
 * @brief Clean fixture of the lint self-test: firmware-style code that every
 *        gate must accept (scripts/lint.sh fails if any gate flags it).
 */
#ifndef LINT_GOOD_H
#define LINT_GOOD_H

#include <stdint.h>

/** Number of samples good_rms_a() averages over. */
#define GOOD_SAMPLES 4U

/** Which way a current flows. */
typedef enum {
    GOOD_DIR_FORWARD = 0,
    GOOD_DIR_REVERSE = 1
} good_dir_t;

/**
 * Root mean square of GOOD_SAMPLES currents.
 * @param samples_a  the currents, A; must not be NULL.
 * @return the RMS current in A, 0 when samples_a is NULL.
 */
float good_rms_a(const float samples_a[GOOD_SAMPLES]);

/**
 * Packs a current into the first two bytes of an 8-byte CAN payload (1 mA
 * per bit, signed, little endian, saturated) and clears the other six.
 * @param current_a  the value to store, A.
 * @param payload    8 bytes, written; must not be NULL.
 * @return 0 on success, -1 when payload is NULL.
 */
int32_t good_pack_current(float current_a, uint8_t payload[8]);

/**
 * Sign of a current as a direction.
 * @param dir  the direction.
 * @return +1 for forward, -1 for reverse, 0 for anything else.
 */
int32_t good_dir_sign(good_dir_t dir);

#endif /* LINT_GOOD_H */
