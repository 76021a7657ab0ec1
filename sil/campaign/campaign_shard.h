/*
 * campaign_shard.h — one campaign split over machines (`ade-sil campaign FILE
 * --shard K/N`, merged again by `ade-sil campaign merge`, campaign_merge.h).
 *
 * Partition: shard K of N runs the episodes whose index i (campaign.h:
 * class-major, seeds innermost) has i % N == K - 1. Round robin rather than
 * contiguous blocks because an episode's cost is its manoeuvre's duration and
 * its class's faults: a block would hand one shard a whole class or all of one
 * manoeuvre, round robin deals the seeds of each class x manoeuvre out in turn
 * (with at least N seeds every shard runs every class x manoeuvre), so the
 * shards' episode counts differ by at most one and their loads nearly so. Every
 * episode is in exactly one shard, and the split depends only on i, K and N.
 *
 * The shard file DIR/shard.txt, one record a line, fields separated by tabs,
 * text escaped (\\ \t \n \r), numbers exact (integers in decimal, doubles as
 * C99 hexadecimal floats, so a merge rebuilds every output byte for byte):
 *   format    ade-sil-campaign-shard 1
 *   version   the program, as `ade-sil --version` prints it
 *   sha256    the campaign file's SHA-256
 *   file      the campaign file as given
 *   name      the campaign's name
 *   seeds     seeds first_seed (after --seeds)
 *   only      the --only text ("" for every class)
 *   shard     K N
 *   episodes  the campaign's episode count (every shard)
 *   class     name description   (one line per class kept by --only, in order)
 *   manoeuvre name               (one line per manoeuvre, in order)
 *   fields    the names of the episode columns below
 * written when the shard starts, then when its run is over:
 *   jobs      the shard's workers
 *   wall_s    the shard's wall time
 *   episode   index and the fields (one line per episode of the shard)
 *   done      the indices of the episodes written, comma-separated
 *   status    complete | interrupted | failed: reason   (the last line)
 * A shard killed before its end has no status line and counts as incomplete.
 *
 * Error contract: functions returning int give 0, or -1 with one line in err.
 */
#ifndef CAMPAIGN_SHARD_H
#define CAMPAIGN_SHARD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "campaign.h"
#include "campaign_run.h"

#define CAMPAIGN_SHARD_FILE    "shard.txt"
#define CAMPAIGN_SHARD_FORMAT  "ade-sil-campaign-shard 1"
#define CAMPAIGN_SHARD_MAX     100000u /* N at most */
#define CAMPAIGN_SHARD_VERSION 160

/* What a shard file says about itself apart from its episodes. */
typedef struct {
    char version[CAMPAIGN_SHARD_VERSION];
    char sha256[65];
    char only[1024];
    uint32_t k, n;
    size_t episodes;
    unsigned jobs;
    double wall_s;
} campaign_shard_id_t;

/* "K/N" with 1 <= K <= N <= CAMPAIGN_SHARD_MAX, decimal and nothing else; -1 with the reason in err. */
int campaign_shard_parse(const char *text, uint32_t *k, uint32_t *n, char *err, size_t errlen);

/* True when episode index belongs to shard k of n. */
bool campaign_shard_owns(size_t index, uint32_t k, uint32_t n);

/* The indices of shard k of n among total episodes, ascending, into out (room for total / n + 1). */
size_t campaign_shard_indices(size_t total, uint32_t k, uint32_t n, size_t *out);

/* The program's identity in shard files: "ade-sil VERSION", the text of ade-sil --version. */
const char *campaign_shard_version(void);

/* The identity of shard k of n of the campaign file whose digest is sha256 (--only text, or NULL), for
 * this program's version; jobs, wall time and episodes are left 0. */
void campaign_shard_id_make(campaign_shard_id_t *id, const char *sha256, const char *only, uint32_t k,
                            uint32_t n);

/* The identity block (format .. fields lines) of the shard file: what campaign_shard_begin writes first,
 * and what a resubmission compares an existing shard file with (campaign_slurm.h). */
void campaign_shard_put_identity(FILE *fp, const campaign_t *c, const campaign_shard_id_t *id);

/* Creates dir and dir/shard.txt, writes the identity block and flushes it; NULL after the message. */
FILE *campaign_shard_begin(const char *dir, const campaign_t *c, const campaign_shard_id_t *id, char *err,
                           size_t errlen);

/* Writes jobs, wall time, the episodes idx[0..n_idx) of res that are done, the done list and the status
 * line, then closes fp; status is "complete", "interrupted" or "failed: ...". */
int campaign_shard_end(FILE *fp, const campaign_shard_id_t *id, const campaign_result_t *res,
                       const size_t *idx, size_t n_idx, const char *status, char *err, size_t errlen);

/* Text fields: writes s escaped; unescapes s in place (false on a bad escape). */
void campaign_shard_put_text(FILE *fp, const char *s);
bool campaign_shard_unescape(char *s);

/* One episode's columns (after the index), tab-separated, and their names for the fields line. */
void campaign_shard_put_episode(FILE *fp, const campaign_result_t *r);
void campaign_shard_put_field_names(FILE *fp);
/* Parses the columns of an episode line (text after "episode\tINDEX\t") into r's record and verdict;
 * the text is modified. false when a column is missing, malformed or too long. */
bool campaign_shard_get_episode(char *cols, campaign_result_t *r);

#endif /* CAMPAIGN_SHARD_H */
