/*
 * pil_options.c — the command-line options of --ade pil, taken the same way by
 * `ade-sil run`/`suite` (sil/apps/ade_sil_main.c) and `ade-sil campaign`
 * (sil/campaign/campaign_main.c).
 */
#include "pil_options.h"

#include <stdio.h>
#include <string.h>

#include "cli_num.h"

int pil_options_take(int which, const char *arg, bool *ade_pil, bool *given, pil_options_t *o)
{
    uint64_t v = 0;
    switch (which) {
    case PIL_OPT_ADE:
        if (strcmp(arg, "pil") != 0 && strcmp(arg, "host") != 0) {
            fprintf(stderr, "ade-sil: --ade is host or pil, not '%s'\n", arg);
            return -1;
        }
        *ade_pil = !strcmp(arg, "pil");
        return 0; /* --ade host with no board option is not a PIL option given */
    case PIL_OPT_QEMU:
        o->qemu = arg;
        break;
    case PIL_OPT_IMAGE:
        o->image = arg;
        break;
    case PIL_OPT_TIMEOUT:
        if (cli_num_u64("ade-sil", "--pil-timeout-ms", arg, 1, 600000, &v) != 0) {
            return -1;
        }
        o->timeout_ms = (uint32_t)v;
        break;
    default:
        fprintf(stderr, "ade-sil: internal error: PIL option %d\n", which);
        return -1;
    }
    *given = true;
    return 0;
}
