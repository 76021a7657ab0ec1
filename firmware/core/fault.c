/* fault.c - fault latch and persistence helpers (see fault.h). */
#include "fault.h"

void fault_latch(fault_mask_t *mask, fault_mask_t bits)
{
    *mask = (fault_mask_t)(*mask | bits);
}

bool fault_any(fault_mask_t mask, fault_mask_t bits)
{
    return (mask & bits) != 0u;
}

void fault_clear_all(fault_mask_t *mask)
{
    *mask = AXIS_FAULT_NONE;
}

bool fault_persist(fault_persist_t *p, bool condition, uint32_t limit_steps)
{
    uint32_t limit = (limit_steps == 0u) ? 1u : limit_steps;
    if (!condition) {
        p->count = 0u;
        return false;
    }
    if (p->count < UINT32_MAX) {
        p->count++;
    }
    return p->count >= limit;
}

void fault_persist_reset(fault_persist_t *p)
{
    p->count = 0u;
}
