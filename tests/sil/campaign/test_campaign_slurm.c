/*
 * Tests of a campaign on Slurm without a cluster (campaign_slurm.h, campaign_sbatch.h): the words an
 * #SBATCH line can hold, the --array list, the two scripts, which shards a --resume runs again, and
 * sbatch's answers (a job id, a failure, a non-answer, no sbatch at all) through a stand-in sbatch
 * script on PATH. The real cluster is tests/sil/campaign/run_slurm_tests.sh (make test-slurm).
 * Files go under build/tests/campaign_slurm/. Run from the project root.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <cmocka.h>

#include "campaign_sbatch.h"
#include "campaign_shard.h"
#include "campaign_slurm.h"
#include "out_dir.h"

#define ROOT "build/tests/campaign_slurm"

/* The whole of path, NUL-terminated (the caller frees it). */
static char *slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    static char buf[65536];
    const size_t n = fread(buf, 1, sizeof buf - 1u, fp);
    fclose(fp);
    buf[n] = '\0';
    return strdup(buf);
}

static void test_words_with_blanks_quotes_or_specials_are_refused(void **state)
{
    (void)state;
    assert_true(campaign_slurm_word_ok("/scratch/team/out-1_2.3"));
    assert_true(campaign_slurm_word_ok("2:00:00"));
    static const char *const bad[] = { "",     "a b",  "a\tb", "a\nb",  "it's",
                                       "a\"b", "a\\b", "50%",  "$HOME", "`x`" };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_false(campaign_slurm_word_ok(bad[i]));
    }
    assert_false(campaign_slurm_word_ok(NULL));
}

static void test_array_list_joins_consecutive_shards_into_ranges(void **state)
{
    (void)state;
    char buf[64];
    const uint32_t ks[] = { 1, 2, 3, 5, 7, 8 };
    assert_int_equal(campaign_slurm_array_spec(ks, 6, buf, sizeof buf), 0);
    assert_string_equal(buf, "1-3,5,7-8");
    assert_int_equal(campaign_slurm_array_spec(ks + 3, 1, buf, sizeof buf), 0);
    assert_string_equal(buf, "5");
    assert_int_equal(campaign_slurm_array_spec(ks, 0, buf, sizeof buf), 0);
    assert_string_equal(buf, "");
    assert_int_equal(campaign_slurm_array_spec(ks, 6, buf, 6), -1); /* "1-3,5" fits, ",7-8" does not */
    assert_string_equal(buf, "");
}

static campaign_slurm_plan_t plan_in(const char *out)
{
    return (campaign_slurm_plan_t){ "/opt/ade-sil/bin/ade-sil",
                                    "/scratch/run",
                                    "camp/it's.yaml",
                                    out,
                                    "cmd_loss,corrupt",
                                    "long",
                                    "2:00:00",
                                    "/opt/ade-sil",
                                    20,
                                    2,
                                    8,
                                    NULL };
}

static void test_scripts_run_shard_k_of_n_and_merge_every_shard(void **state)
{
    (void)state;
    const campaign_slurm_plan_t p = plan_in(ROOT "/plan");
    char err[256];
    assert_int_equal(campaign_slurm_write_scripts(&p, err, sizeof err), 0);
    char *a = slurp(ROOT "/plan/slurm/array.sh");
    assert_non_null(strstr(a, "#SBATCH --job-name=ade-sil-it_s\n")); /* the quote is not a job name's */
    assert_non_null(strstr(a, "#SBATCH --array=1-8\n"));
    assert_non_null(strstr(a, "#SBATCH --cpus-per-task=2\n"));
    assert_non_null(strstr(a, "#SBATCH --chdir=/scratch/run\n"));
    assert_non_null(strstr(a, "#SBATCH --output=" ROOT "/plan/slurm/shard-%a.log\n"));
    assert_non_null(strstr(a, "#SBATCH --partition=long\n#SBATCH --time=2:00:00\n"));
    assert_non_null(strstr(a, "export ADE_SIL_ROOT='/opt/ade-sil'\n"));
    assert_null(strstr(a, "ADE_SIL_DATADIR"));
    assert_non_null(
        strstr(a, "'/opt/ade-sil/bin/ade-sil' campaign 'camp/it'\\''s.yaml' --shard \"$k/8\" --jobs 2 "
                  "--out '" ROOT "/plan'/shards/\"$k\" --seeds 20 --only 'cmd_loss,corrupt' || rc=$?\n"));
    assert_non_null(strstr(a, "if [ \"$rc\" -eq 1 ]; then rc=0; fi\n"));
    char *m = slurp(ROOT "/plan/slurm/merge.sh");
    assert_non_null(strstr(m, "#SBATCH --job-name=ade-sil-it_s-merge\n"));
    assert_non_null(strstr(m, "#SBATCH --output=" ROOT "/plan/slurm/merge.log\n"));
    assert_non_null(strstr(m, "for k in $(seq 1 8); do"));
    assert_non_null(
        strstr(m, "exec '/opt/ade-sil/bin/ade-sil' campaign merge \"${dirs[@]}\" --out \"$out\"\n"));
    struct stat st;
    assert_int_equal(stat(ROOT "/plan/slurm/array.sh", &st), 0);
    assert_true((st.st_mode & 0111) != 0);
    free(a);
    free(m);
}

static void test_scripts_leave_out_what_was_not_asked_for_and_pass_the_data_folder(void **state)
{
    (void)state;
    campaign_slurm_plan_t p = plan_in(ROOT "/bare");
    p.only = NULL;
    p.partition = NULL;
    p.time = NULL;
    p.root = NULL;
    p.seeds = 0;
    p.file = "small.yaml";
    p.datadir = "/usr/share/ade-sil";
    char err[256];
    assert_int_equal(campaign_slurm_write_scripts(&p, err, sizeof err), 0);
    char *a = slurp(ROOT "/bare/slurm/array.sh");
    assert_non_null(strstr(a, "#SBATCH --job-name=ade-sil-small\n"));
    assert_null(strstr(a, "--partition"));
    assert_null(strstr(a, "--time"));
    assert_null(strstr(a, "ADE_SIL_ROOT"));
    assert_non_null(strstr(a, "export ADE_SIL_DATADIR='/usr/share/ade-sil'\n"));
    assert_null(strstr(a, "--seeds"));
    assert_null(strstr(a, "--only"));
    free(a);
}

static void test_scripts_in_an_unwritable_place_are_one_error(void **state)
{
    (void)state;
    const campaign_slurm_plan_t p = plan_in("/proc/no_such/out");
    char err[256] = "";
    assert_int_equal(campaign_slurm_write_scripts(&p, err, sizeof err), -1);
    assert_non_null(strstr(err, "/proc/no_such/out/slurm"));
    assert_null(strchr(err, '\n'));
}

/* ------------------------------------------------------ completeness, resume */

static campaign_t *names_only_campaign(void)
{
    campaign_t *c = calloc(1, sizeof *c);
    assert_non_null(c);
    snprintf(c->path, sizeof c->path, "x/small.yaml");
    snprintf(c->name, sizeof c->name, "small");
    c->seeds = 2;
    c->first_seed = 1;
    c->n_cls = 1;
    snprintf(c->cls[0].name, sizeof c->cls[0].name, "cmd_loss");
    c->n_man = 2;
    snprintf(c->man[0].name, sizeof c->man[0].name, "straight");
    snprintf(c->man[1].name, sizeof c->man[1].name, "crab");
    return c;
}

#define SHA_A "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
#define SHA_B "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb"

/* Shard k of n of c (digest sha) in dir with status (NULL: killed after its identity block). */
static void write_shard(const char *dir, const campaign_t *c, const char *sha, uint32_t k, uint32_t n,
                        const char *status)
{
    campaign_shard_id_t id;
    campaign_shard_id_make(&id, sha, NULL, k, n);
    char err[256];
    FILE *fp = campaign_shard_begin(dir, c, &id, err, sizeof err);
    assert_non_null(fp);
    if (!status) {
        fclose(fp);
        return;
    }
    campaign_result_t res[4];
    memset(res, 0, sizeof res);
    size_t idx[4];
    const size_t got = campaign_shard_indices(campaign_episode_count(c), k, n, idx);
    for (size_t j = 0; j < got; j++) {
        res[idx[j]].done = true;
        res[idx[j]].verdict.safe = true;
    }
    assert_int_equal(campaign_shard_end(fp, &id, res, idx, got, status, err, sizeof err), 0);
}

static void test_a_shard_is_complete_only_as_this_campaigns_with_status_complete(void **state)
{
    (void)state;
    campaign_t *c = names_only_campaign();
    campaign_shard_id_t id;
    campaign_shard_id_make(&id, SHA_A, NULL, 1, 2);
    write_shard(ROOT "/done", c, SHA_A, 1, 2, "complete");
    assert_true(campaign_slurm_shard_complete(ROOT "/done", c, &id));
    write_shard(ROOT "/interrupted", c, SHA_A, 1, 2, "interrupted");
    assert_false(campaign_slurm_shard_complete(ROOT "/interrupted", c, &id));
    write_shard(ROOT "/failed", c, SHA_A, 1, 2, "failed: no plant");
    assert_false(campaign_slurm_shard_complete(ROOT "/failed", c, &id));
    write_shard(ROOT "/killed", c, SHA_A, 1, 2, NULL);
    assert_false(campaign_slurm_shard_complete(ROOT "/killed", c, &id));
    write_shard(ROOT "/other_file", c, SHA_B, 1, 2, "complete");
    assert_false(campaign_slurm_shard_complete(ROOT "/other_file", c, &id));
    write_shard(ROOT "/other_count", c, SHA_A, 1, 3, "complete");
    assert_false(campaign_slurm_shard_complete(ROOT "/other_count", c, &id));
    c->seeds = 3; /* --seeds changed since: not this campaign's shard any more */
    assert_false(campaign_slurm_shard_complete(ROOT "/done", c, &id));
    c->seeds = 2;
    assert_false(campaign_slurm_shard_complete(ROOT "/no_such_shard", c, &id));
    free(c);
}

static void test_resume_runs_the_missing_killed_and_interrupted_shards(void **state)
{
    (void)state;
    campaign_t *c = names_only_campaign();
    campaign_slurm_plan_t p = plan_in(ROOT "/resume");
    p.tasks = 4;
    p.only = NULL;
    write_shard(ROOT "/resume/shards/1", c, SHA_A, 1, 4, "complete");
    write_shard(ROOT "/resume/shards/3", c, SHA_A, 3, 4, "complete");
    write_shard(ROOT "/resume/shards/4", c, SHA_A, 4, 4, "interrupted");
    uint32_t ks[4];
    assert_int_equal(campaign_slurm_pending(&p, c, SHA_A, ks), 2);
    assert_int_equal(ks[0], 2);
    assert_int_equal(ks[1], 4);
    assert_int_equal(campaign_slurm_pending(&p, c, SHA_B, ks), 4); /* the file changed: every shard */
    free(c);
}

/* ------------------------------------------------------------------ sbatch */

/* A stand-in sbatch on PATH that prints out (stdout), err (stderr) and exits with rc. */
static void fake_sbatch(const char *out, const char *err, int rc)
{
    assert_int_equal(out_dir_create(ROOT "/bin"), 0);
    FILE *fp = fopen(ROOT "/bin/sbatch", "w");
    assert_non_null(fp);
    fprintf(fp, "#!/bin/sh\nprintf '%s'\nprintf '%s' >&2\nexit %d\n", out, err, rc);
    fclose(fp);
    assert_int_equal(chmod(ROOT "/bin/sbatch", 0755), 0);
    assert_int_equal(setenv("PATH", ROOT "/bin:/usr/bin:/bin", 1), 0);
}

static void test_sbatch_job_id_is_read_with_or_without_a_cluster_name(void **state)
{
    (void)state;
    const char *const args[] = { "--array=1-4", "array.sh", NULL };
    uint64_t id = 0;
    char err[512];
    fake_sbatch("4242\\n", "", 0);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), 0);
    assert_int_equal(id, 4242);
    fake_sbatch("77;cluster\\n", "sbatch: warning: something\\n", 0);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), 0);
    assert_int_equal(id, 77);
}

static void test_sbatch_failing_gives_its_exit_and_last_line(void **state)
{
    (void)state;
    const char *const args[] = { "array.sh", NULL };
    uint64_t id = 0;
    char err[512];
    fake_sbatch("", "sbatch: error: step one\\nsbatch: error: Invalid partition name specified\\n\\n", 1);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), -1);
    assert_string_equal(err, "sbatch failed (exit 1): sbatch: error: Invalid partition name specified");
    fake_sbatch("", "", 3);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), -1);
    assert_string_equal(err, "sbatch failed (exit 3): no message");
}

static void test_sbatch_answer_that_is_no_job_id_is_an_error(void **state)
{
    (void)state;
    const char *const args[] = { "array.sh", NULL };
    uint64_t id = 0;
    char err[512];
    fake_sbatch("Submitted batch job 12\\n", "", 0);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), -1);
    assert_string_equal(err, "sbatch printed 'Submitted batch job 12', not a job id");
}

static void test_sbatch_not_on_path_is_named(void **state)
{
    (void)state;
    const char *const args[] = { "array.sh", NULL };
    uint64_t id = 0;
    char err[512];
    assert_int_equal(setenv("PATH", ROOT "/no_such_bin", 1), 0);
    assert_int_equal(campaign_sbatch(args, &id, err, sizeof err), -1);
    assert_non_null(strstr(err, "sbatch not found on PATH"));
}

int main(void)
{
    assert_int_equal(out_dir_create(ROOT), 0);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_words_with_blanks_quotes_or_specials_are_refused),
        cmocka_unit_test(test_array_list_joins_consecutive_shards_into_ranges),
        cmocka_unit_test(test_scripts_run_shard_k_of_n_and_merge_every_shard),
        cmocka_unit_test(test_scripts_leave_out_what_was_not_asked_for_and_pass_the_data_folder),
        cmocka_unit_test(test_scripts_in_an_unwritable_place_are_one_error),
        cmocka_unit_test(test_a_shard_is_complete_only_as_this_campaigns_with_status_complete),
        cmocka_unit_test(test_resume_runs_the_missing_killed_and_interrupted_shards),
        cmocka_unit_test(test_sbatch_job_id_is_read_with_or_without_a_cluster_name),
        cmocka_unit_test(test_sbatch_failing_gives_its_exit_and_last_line),
        cmocka_unit_test(test_sbatch_answer_that_is_no_job_id_is_an_error),
        cmocka_unit_test(test_sbatch_not_on_path_is_named),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
