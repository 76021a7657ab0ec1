/*
 * campaign.h — a fault campaign (`ade-sil campaign FILE.yaml`): seeded
 * episodes over fault classes x manoeuvres x seeds, each one in-process
 * harness_run judged by the safety rule of campaign_rule.h.
 *
 * Campaign file (sil/campaigns/NAME.yaml; unknown keys are rejected at every
 * level; sil/campaigns/README.md has an annotated example):
 *
 *   name: fault tolerance            required, free text
 *   description: ...                 optional
 *   seeds: 20                        required, 1..10000: episodes per class x manoeuvre
 *   first_seed: 1                    optional (default 1): seeds first_seed .. first_seed+seeds-1
 *   manoeuvres:                      required, 1..16 entries
 *     - name: crab                   required, unique, [A-Za-z0-9_-]
 *       scenario: manoeuvres/crab.yaml   required: a scenario file (scenario.h), relative
 *                                    to the campaign file; its expectations are ignored
 *       fault_window_s: [5, 7]       required: each episode's fault start is drawn
 *                                    (seeded, uniform) in [a, b], 0 <= a <= b < duration_s
 *   sweep: {...}                     optional: parameter sweep (campaign_sweep.h); its points
 *                                    become classes
 *   classes:                         required without a sweep, 1..64 entries
 *     - name: drop_obc_50            required, unique, [A-Za-z0-9_-]
 *       description: ...             optional
 *       faults: [...]                required: the scenario `faults:` schema verbatim
 *                                    (fault_inject.h, parsed by fi_parse), except that
 *                                    start_s is an offset from the drawn fault start
 *                                    (default 0)
 *
 * Episode (class c, manoeuvre m, seed s): the scenario of m with the faults of
 * c appended (after its own, if any), every fault window shifted by the drawn
 * start T = a + (b - a) * u(m, s), where u is a hash of the manoeuvre's name
 * and s in [0, 1) (the same T for every class: classes compare paired), and
 * harness seed s (sensor noise and, mixed with each fault's own seed, the
 * fault's random draws). Episodes are numbered class-major:
 * index = (c * manoeuvres + m) * seeds + (s - first_seed).
 *
 * Error contract: campaign_load returns 0 or a negative YDOC_E... code with
 * one line "file:line:column: message" in err (a manoeuvre scenario's own
 * errors keep that scenario's file:line:column).
 */
#ifndef CAMPAIGN_H
#define CAMPAIGN_H

#include <stddef.h>
#include <stdint.h>

#include "campaign_sweep.h"
#include "fault_inject.h"
#include "scenario.h"

#define CAMPAIGN_NAME_MAX       64
#define CAMPAIGN_MANOEUVRES_MAX 16
#define CAMPAIGN_CLASSES_MAX    64

typedef struct {
    char name[CAMPAIGN_NAME_MAX];
    char scenario_path[SCENARIO_TEXT_MAX];
    double window_s[2];
    scenario_t *sc; /* loaded once; episodes copy it */
} campaign_manoeuvre_t;

typedef struct {
    char name[CAMPAIGN_NAME_MAX];
    char description[256];
    fi_list_t faults; /* start_ns / end_ns relative to the drawn start */
    unsigned line;
    int point; /* sweep point of this class (campaign_sweep.h), -1: none */
} campaign_class_t;

typedef struct {
    char path[SCENARIO_TEXT_MAX];
    char name[128];
    char description[SCENARIO_TEXT_MAX];
    uint32_t seeds, first_seed;
    campaign_manoeuvre_t man[CAMPAIGN_MANOEUVRES_MAX];
    size_t n_man;
    campaign_class_t cls[CAMPAIGN_CLASSES_MAX];
    size_t n_cls;
    campaign_sweep_t sweep; /* .on false: a fault campaign */
} campaign_t;

/* Indices of one episode. */
typedef struct {
    size_t cls, man;
    uint32_t seed;
} campaign_episode_t;

int campaign_load(const char *path, campaign_t *c, char *err, size_t errlen);
void campaign_free(campaign_t *c);

size_t campaign_episode_count(const campaign_t *c);
campaign_episode_t campaign_episode(const campaign_t *c, size_t index);

/* The drawn fault start of manoeuvre m at seed s (see above), in ns. */
uint64_t campaign_fault_start_ns(const campaign_t *c, size_t m, uint32_t seed);

/*
 * Builds the scenario of one episode into *out: a shallow copy of the
 * manoeuvre's scenario whose faults list is newly allocated (free it with
 * fi_list_free(&out->faults); never scenario_free a copy). Also gives the
 * fault window [*t0_ns, *t1_ns) of the class's faults in the episode (t1 is
 * capped at the scenario's end). 0, or -1 with one line in err (out of memory,
 * more than 16 faults in the episode).
 */
int campaign_episode_scenario(const campaign_t *c, const campaign_episode_t *e, scenario_t *out,
                              uint64_t *t0_ns, uint64_t *t1_ns, char *err, size_t errlen);

/* Frees what campaign_episode_scenario allocated in *sc. */
void campaign_episode_release(const campaign_t *c, const campaign_episode_t *e, scenario_t *sc);

#endif /* CAMPAIGN_H */
