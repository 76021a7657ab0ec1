/*
 * campaign_sweep_shard.h — a sweep episode's step response in a shard file
 * (campaign_shard.h), so that `ade-sil campaign merge` rebuilds a sweep
 * campaign's outputs (metrics columns, sweep.csv, the traces and the plot)
 * byte for byte. A sweep episode's "episode" line is followed by
 *   sweep  INDEX  valid t_step y0 y_final rise overshoot settling sse sse_pct peak ripple dt n  y,y,...  i,i,...
 * tab-separated, every number a C99 hexadecimal float (exact), the two traces
 * comma-separated. Fault campaigns record no response and have no such line.
 */
#ifndef CAMPAIGN_SWEEP_SHARD_H
#define CAMPAIGN_SWEEP_SHARD_H

#include <stdbool.h>
#include <stdio.h>

#include "campaign.h"
#include "campaign_sweep_observe.h"

/* The columns after "sweep\tINDEX\t" (no newline). */
void campaign_sweep_shard_put(FILE *fp, const csweep_result_t *s);

/* Parses those columns (modified in place) into *s; false when one is missing or malformed. */
bool campaign_sweep_shard_get(char *cols, csweep_result_t *s);

/*
 * A merge's campaign is rebuilt from the shard headers, which do not hold the
 * sweep: this loads it from the campaign file c->path (which must still have
 * the shards' SHA-256) into c->sweep and gives each class of c its point (by
 * name). 0, or -1 with one line in err.
 */
int campaign_sweep_shard_spec(campaign_t *c, const char *sha256, char *err, size_t errlen);

#endif /* CAMPAIGN_SWEEP_SHARD_H */
