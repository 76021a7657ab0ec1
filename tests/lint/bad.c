/*
 * Deliberately bad firmware-style code: the lint self-test (scripts/lint.sh)
 * requires every gate to report the findings listed in bad.expect. A gate
 * that finds nothing here is mis-configured and fails the lint. Do not fix.
 * It must still compile warning-free with the firmware flags, so the symbol
 * check can look at its object file.
 */
#include <stdint.h>
#include <stdlib.h>

int32_t lint_bad_countdown(int32_t n);
uint8_t *lint_bad_buffer(void);
int32_t lint_bad_select(int32_t k);
float lint_bad_sum(void);

/* Recursion, an unbraced if, an octal literal, two exits. */
int32_t lint_bad_countdown(int32_t n)
{
    if (n <= 0)
        return 010;
    return lint_bad_countdown(n - 1) + 1;
}

/* Heap use: banned by MISRA and an undefined symbol outside the allow-list. */
uint8_t *lint_bad_buffer(void)
{
    return (uint8_t *)malloc(8u);
}

/* A switch without default and a condition that is always true. */
int32_t lint_bad_select(int32_t k)
{
    int32_t r = 0;
    int32_t limit = 3;
    switch (k) {
    case 1:
        r = 2;
        break;
    case 2:
        r = 5;
        break;
    }
    if (limit == 3) {
        r = r + 1;
    }
    return r;
}

/* A floating-point loop counter. */
float lint_bad_sum(void)
{
    float acc = 0.0f;
    for (float x = 0.0f; x < 1.0f; x += 0.25f) {
        acc += x;
    }
    return acc;
}
