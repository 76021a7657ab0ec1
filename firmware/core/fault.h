/*
 * fault.h - per-axis fault flags and the latch / persistence helpers used by
 * the axis monitors (DESIGN.md §3.4).
 *
 * A fault bit, once latched, stays set until fault_clear_all() is called on an
 * explicit fault-reset command; nothing clears a single bit on its own. While
 * any bit is set the axis is in its safe state (zero current, bridge disabled,
 * detent brake holding).
 *
 * Conditions that come from outside (sensor readings, measured current) must
 * persist for a configured number of consecutive steps before they latch, so a
 * single corrupted sample is rejected and counted, not acted on; that is what
 * fault_persist_t is for.
 */
#ifndef ADE_FAULT_H
#define ADE_FAULT_H

#include <stdbool.h>
#include <stdint.h>

typedef uint16_t fault_mask_t;

#define AXIS_FAULT_NONE           ((fault_mask_t)0x0000u)
/* |planned position - measured position| above the limit for too long. */
#define AXIS_FAULT_FOLLOWING      ((fault_mask_t)0x0001u)
/* Current command at the limit while the axis does not move, for too long. */
#define AXIS_FAULT_STALL          ((fault_mask_t)0x0002u)
/* Measured motor current above the over-current threshold for too long. */
#define AXIS_FAULT_OVERCURRENT    ((fault_mask_t)0x0004u)
/* Potentiometer reading in the open / short-circuit band, persistent. */
#define AXIS_FAULT_SENSOR_RANGE   ((fault_mask_t)0x0008u)
/* Encoder count jumps larger than physically possible, persistent. */
#define AXIS_FAULT_SENSOR_JUMP    ((fault_mask_t)0x0010u)
/* Measured rate beyond the plausible limit, persistent. */
#define AXIS_FAULT_OVERSPEED      ((fault_mask_t)0x0020u)
/* Parameters failed validation at init, or the axis kind is unknown. */
#define AXIS_FAULT_CONFIG         ((fault_mask_t)0x0040u)
/* The axis state variable held an impossible value (internal invariant). */
#define AXIS_FAULT_INTERNAL       ((fault_mask_t)0x0080u)

/* Consecutive-step counter for a condition that must persist before latching. */
typedef struct {
    uint32_t count; /* consecutive steps the condition has been true */
} fault_persist_t;

/* Sets `bits` in *mask. Bits already set stay set. */
void fault_latch(fault_mask_t *mask, fault_mask_t bits);

/* True when any of `bits` is set in `mask`. */
bool fault_any(fault_mask_t mask, fault_mask_t bits);

/* Clears every bit: only the explicit fault-reset path calls this. */
void fault_clear_all(fault_mask_t *mask);

/*
 * Feeds one step's `condition` into the persistence counter. Returns true on
 * the step where the condition has been true for `limit_steps` consecutive
 * steps (and on every later step while it stays true); a false condition
 * restarts the count. limit_steps = 0 is treated as 1 (latch at once). The
 * counter saturates, so it never wraps however long the condition lasts.
 */
bool fault_persist(fault_persist_t *p, bool condition, uint32_t limit_steps);

/* Restarts the persistence counter. */
void fault_persist_reset(fault_persist_t *p);

#endif /* ADE_FAULT_H */
