/**
 * @file cortexm_app.h
 * @brief The application the Cortex-M4F reset handler starts.
 *
 * cortexm_app_run() never returns: it initialises one static ADE instance
 * and then steps it forever. The cross build links exactly this, so the
 * image contains what one ADE needs and nothing else (--gc-sections).
 */
#ifndef CORTEXM_APP_H
#define CORTEXM_APP_H

/** Initialises the ADE and runs its fixed-rate loop; does not return. */
void cortexm_app_run(void);

#endif /* CORTEXM_APP_H */
