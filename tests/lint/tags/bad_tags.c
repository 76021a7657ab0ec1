/* Broken deviation tags: the lint tag checker must report each line marked
 * with the expectation marker below, and nothing else. Not compiled. */
/* cppcheck-suppress misra-c2012-15.5 */ /* EXPECT-PROBLEM: no D-id */
/* cppcheck-suppress misra-c2012-15.5 ; D-999 */ /* EXPECT-PROBLEM: unknown D-id */
/* cppcheck-suppress misra-c2012-17.2 ; D-101 */ /* EXPECT-PROBLEM: D-101 does not cover 17.2 */
int8_t s = (int8_t)x; // NOLINT D-102 EXPECT-PROBLEM: bare NOLINT
/* NOLINTNEXTLINE(bugprone-branch-clone) D-102 */ /* EXPECT-PROBLEM: wrong check */
