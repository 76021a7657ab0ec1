/* campaign_slurm.c — the batch scripts of a campaign on Slurm and the completeness of its shards; see
 * campaign_slurm.h. */
#include "campaign_slurm.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "out_dir.h"

/* What an #SBATCH line or an unquoted shell word would take for something else. */
static const char UNSAFE[] = " \t\n\r\v\f'\"\\%$`";

bool campaign_slurm_word_ok(const char *s)
{
    return s && *s && strpbrk(s, UNSAFE) == NULL;
}

/* s as one single-quoted shell word ('\'' for a quote inside). */
static void put_quoted(FILE *fp, const char *s)
{
    fputc('\'', fp);
    for (; *s; s++) {
        if (*s == '\'') {
            fputs("'\\''", fp);
        } else {
            fputc(*s, fp);
        }
    }
    fputc('\'', fp);
}

/* The #SBATCH lines both scripts share, after the job name. */
static void put_common(FILE *fp, const campaign_slurm_plan_t *p, const char *log)
{
    fprintf(fp, "#SBATCH --chdir=%s\n#SBATCH --output=%s/slurm/%s\n", p->cwd, p->out, log);
    if (p->partition) {
        fprintf(fp, "#SBATCH --partition=%s\n", p->partition);
    }
    if (p->time) {
        fprintf(fp, "#SBATCH --time=%s\n", p->time);
    }
    fputs("set -u\n", fp);
    /* Where the program finds its data (hostlib/config/data_dir.h), also where sbatch is told not
     * to pass the environment on (--export=NONE). */
    if (p->root) {
        fputs("export ADE_SIL_ROOT=", fp);
        put_quoted(fp, p->root);
        fputc('\n', fp);
    }
    if (p->datadir) {
        fputs("export ADE_SIL_DATADIR=", fp);
        put_quoted(fp, p->datadir);
        fputc('\n', fp);
    }
}

/* The options every shard of the campaign must share (the merge refuses shards that differ). */
static void put_selection(FILE *fp, const campaign_slurm_plan_t *p)
{
    if (p->seeds) {
        fprintf(fp, " --seeds %" PRIu64, p->seeds);
    }
    if (p->only) {
        fputs(" --only ", fp);
        put_quoted(fp, p->only);
    }
}

static void put_array(FILE *fp, const campaign_slurm_plan_t *p, const char *name)
{
    fputs("#!/bin/bash\n"
          "# One shard of an ade-sil campaign per array task (written by ade-sil campaign --slurm;\n"
          "# see OUT/slurm/merge.sh for the merge that follows). Task K writes OUT/shards/K/shard.txt.\n",
          fp);
    fprintf(fp, "#SBATCH --job-name=ade-sil-%s\n#SBATCH --array=1-%" PRIu32 "\n", name, p->tasks);
    fprintf(fp, "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=%u\n", p->jobs);
    put_common(fp, p, "shard-%a.log");
    fputs("k=${SLURM_ARRAY_TASK_ID:?run this script with sbatch}\nrc=0\n", fp);
    put_quoted(fp, p->exe);
    fputs(" campaign ", fp);
    put_quoted(fp, p->file);
    fprintf(fp, " --shard \"$k/%" PRIu32 "\" --jobs %u --out ", p->tasks, p->jobs);
    put_quoted(fp, p->out);
    fputs("/shards/\"$k\"", fp);
    put_selection(fp, p);
    fputs(" || rc=$?\n"
          "# Exit 1 is an unsafe episode: a result, which the merge reports, not a failed task.\n"
          "if [ \"$rc\" -eq 1 ]; then rc=0; fi\n"
          "exit \"$rc\"\n",
          fp);
}

static void put_merge(FILE *fp, const campaign_slurm_plan_t *p, const char *name)
{
    fputs("#!/bin/bash\n"
          "# The merge of an ade-sil campaign's shards (written by ade-sil campaign --slurm), submitted\n"
          "# with --dependency=afterok on the job array of OUT/slurm/array.sh.\n",
          fp);
    fprintf(fp, "#SBATCH --job-name=ade-sil-%s-merge\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n", name);
    put_common(fp, p, "merge.log");
    fputs("out=", fp);
    put_quoted(fp, p->out);
    fprintf(fp,
            "\ndirs=()\nfor k in $(seq 1 %" PRIu32 "); do dirs+=(\"$out/shards/$k\"); done\n"
            "exec ",
            p->tasks);
    put_quoted(fp, p->exe);
    fputs(" campaign merge \"${dirs[@]}\" --out \"$out\"\n", fp);
}

/* Writes OUT/slurm/NAME with put (executable); -1 with the message. */
static int write_script(const campaign_slurm_plan_t *p, const char *name,
                        void (*put)(FILE *, const campaign_slurm_plan_t *, const char *), const char *job,
                        char *err, size_t errlen)
{
    char path[1400];
    snprintf(path, sizeof path, "%s/slurm/%s", p->out, name);
    FILE *fp = fopen(path, "w");
    if (!fp) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    put(fp, p, job);
    if (fclose(fp) != 0 || chmod(path, 0755) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int campaign_slurm_write_scripts(const campaign_slurm_plan_t *p, char *err, size_t errlen)
{
    char dir[1400];
    snprintf(dir, sizeof dir, "%s/slurm", p->out);
    if (out_dir_create(dir) != 0) {
        snprintf(err, errlen, "%s: %s", dir, strerror(errno));
        return -1;
    }
    /* The job name is the campaign file's base name: what squeue shows. */
    const char *base = strrchr(p->file, '/');
    char name[128];
    snprintf(name, sizeof name, "%s", base ? base + 1 : p->file);
    char *dot = strrchr(name, '.');
    if (dot && dot != name) {
        *dot = '\0';
    }
    for (char *q = name; *q; q++) {
        if (strchr(UNSAFE, *q)) {
            *q = '_';
        }
    }
    if (write_script(p, "array.sh", put_array, name, err, errlen) != 0) {
        return -1;
    }
    return write_script(p, "merge.sh", put_merge, name, err, errlen);
}

/* The whole of path into a NUL-terminated buffer (*len bytes); NULL when it cannot be read. */
static char *read_all(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    char *buf = NULL;
    size_t n = 0, cap = 0;
    if (!fp) {
        return NULL;
    }
    for (;;) {
        if (cap - n < 4096u) {
            char *more = realloc(buf, cap + 65536u);
            if (!more) {
                free(buf);
                fclose(fp);
                return NULL;
            }
            buf = more;
            cap += 65536u;
        }
        const size_t got = fread(buf + n, 1, cap - n - 1u, fp);
        n += got;
        if (got == 0) {
            break;
        }
    }
    fclose(fp);
    buf[n] = '\0';
    *len = n;
    return buf;
}

bool campaign_slurm_shard_complete(const char *dir, const campaign_t *c, const campaign_shard_id_t *id)
{
    static const char STATUS[] = "\nstatus\tcomplete\n";
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", dir, CAMPAIGN_SHARD_FILE);
    char *want = NULL;
    size_t want_len = 0, have_len = 0;
    FILE *mem = open_memstream(&want, &want_len);
    if (!mem) {
        return false;
    }
    campaign_shard_put_identity(mem, c, id);
    fclose(mem);
    char *have = read_all(path, &have_len);
    const size_t st = sizeof STATUS - 1u;
    const bool ok = have && want && have_len >= want_len + st && memcmp(have, want, want_len) == 0 &&
                    memcmp(have + have_len - st, STATUS, st) == 0;
    free(have);
    free(want);
    return ok;
}

size_t campaign_slurm_pending(const campaign_slurm_plan_t *p, const campaign_t *c, const char *sha256,
                              uint32_t *ks)
{
    size_t n = 0;
    for (uint32_t k = 1; k <= p->tasks; k++) {
        campaign_shard_id_t id;
        campaign_shard_id_make(&id, sha256, p->only, k, p->tasks);
        char dir[1400];
        snprintf(dir, sizeof dir, "%s/shards/%" PRIu32, p->out, k);
        if (!campaign_slurm_shard_complete(dir, c, &id)) {
            ks[n++] = k;
        }
    }
    return n;
}

int campaign_slurm_array_spec(const uint32_t *ks, size_t n, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j + 1u < n && ks[j + 1u] == ks[j] + 1u) {
            j++;
        }
        const int w =
            j == i ? snprintf(buf + used, len - used, "%s%" PRIu32, i ? "," : "", ks[i])
                   : snprintf(buf + used, len - used, "%s%" PRIu32 "-%" PRIu32, i ? "," : "", ks[i], ks[j]);
        if (w < 0 || (size_t)w >= len - used) {
            buf[0] = '\0';
            return -1;
        }
        used += (size_t)w;
        i = j + 1u;
    }
    return 0;
}
