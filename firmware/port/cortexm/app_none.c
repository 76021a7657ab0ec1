/*
 * Stand-in application for the cross build while firmware/include/ade.h does
 * not yet declare ade_init() and ade_step(): it only parks the core.
 * scripts/cross.sh then keeps every external function of the core in the
 * image (-Wl,--undefined=...), so the link still proves that the whole core
 * resolves against libm/libc alone and the size covers all of it.
 */
#include "cortexm_app.h"

void cortexm_app_run(void)
{
    for (;;) {
    }
}
