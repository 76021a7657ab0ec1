/* Tests of sil/harness/transport/pil_host (the harness's end of the PIL link,
 * issue 15) that need no board: the link's CRC is CRC-16/CCITT-FALSE (its
 * check value), and a board that cannot be started (QEMU missing, image
 * missing, QEMU exiting at once) is refused with -1, one line naming the
 * cause, and no link. The error paths with a running board are
 * tests/pil/run_pil_tests.sh. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "pil_host.h"

static void test_the_link_crc_is_ccitt_false(void **state)
{
    (void)state;
    const uint8_t check[] = "123456789";
    assert_int_equal(pil_crc16(0xFFFFu, check, 9u), 0x29B1u);
    assert_int_equal(pil_crc16(0xFFFFu, check, 0u), 0xFFFFu); /* nothing: the initial value */
}

/* opens side L with opt; expects -1, no link, and err holding want (one line) */
static void expect_refused(const pil_options_t *opt, const char *want)
{
    pil_host_t *h = (pil_host_t *)&h; /* not NULL before: open must clear it */
    char err[256] = "";
    assert_int_equal(pil_host_open(&h, opt, 0, NULL, err, sizeof err), -1);
    assert_null(h);
    assert_non_null(strstr(err, want));
    assert_null(strchr(err, '\n'));
}

static void test_a_missing_qemu_is_refused(void **state)
{
    (void)state;
    const pil_options_t o = { "/nonexistent/qemu-system-arm", "/dev/null", 100u, 0u, false };
    expect_refused(&o, "/nonexistent/qemu-system-arm not found");
    const pil_options_t on_path = { "no-such-qemu-on-path", "/dev/null", 100u, 0u, false };
    expect_refused(&on_path, "no-such-qemu-on-path not found");
}

static void test_a_missing_image_is_refused(void **state)
{
    (void)state;
    const pil_options_t o = { "/bin/true", "/nonexistent/ade_pil.elf", 100u, 0u, false };
    expect_refused(&o, "PIL image /nonexistent/ade_pil.elf missing");
}

static void test_a_board_that_exits_at_once_is_refused(void **state)
{
    (void)state;
    const pil_options_t o = { "/bin/false", "/dev/null", 100u, 0u, false };
    expect_refused(&o, "QEMU exited (status 1)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_link_crc_is_ccitt_false),
        cmocka_unit_test(test_a_missing_qemu_is_refused),
        cmocka_unit_test(test_a_missing_image_is_refused),
        cmocka_unit_test(test_a_board_that_exits_at_once_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
