/* Valid deviation tags: the lint tag checker must accept every one. Not compiled. */
/* cppcheck-suppress misra-c2012-15.5 ; D-101 guard clause */
/* cppcheck-suppress misra-c2012-10.8 ; D-102 */
int8_t s = (int8_t)x; /* NOLINT(bugprone-narrowing-conversions) D-102 */
/* NOLINTNEXTLINE(bugprone-narrowing-conversions) D-102 */
