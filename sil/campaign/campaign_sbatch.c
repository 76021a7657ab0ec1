/* campaign_sbatch.c — running sbatch and reading its job id; see campaign_sbatch.h. */
#include "campaign_sbatch.h"

#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_num.h"

extern char **environ;

#define SBATCH_ARGS_MAX 32u

/* Everything fd gives until its end, at most len - 1 bytes kept (NUL-terminated); closes fd. */
static void drain(int fd, char *buf, size_t len)
{
    size_t n = 0;
    char scrap[512];
    for (;;) {
        char *to = n + 1u < len ? buf + n : scrap;
        const size_t room = n + 1u < len ? len - 1u - n : sizeof scrap;
        const ssize_t got = read(fd, to, room);
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            break;
        }
        n += to == scrap ? 0u : (size_t)got;
    }
    buf[n] = '\0';
    close(fd);
}

/* The last non-empty line of text (sbatch's conclusion, after the steps that led to it), in place. */
static const char *last_line(char *text)
{
    size_t n = strlen(text);
    while (n > 0 && text[n - 1u] == '\n') {
        text[--n] = '\0';
    }
    const char *nl = strrchr(text, '\n');
    return nl ? nl + 1 : text;
}

/* The first non-empty line of text, cut at its end (in place). */
static const char *first_line(char *text)
{
    text += strspn(text, "\n");
    text[strcspn(text, "\n")] = '\0';
    return text;
}

/* Starts sbatch --parsable args with its stdout and stderr on pipes; the pid, or -1 with the message. */
static pid_t start(const char *const *args, int *out_fd, int *err_fd, char *err, size_t errlen)
{
    const char *argv[SBATCH_ARGS_MAX + 3u] = { "sbatch", "--parsable" };
    size_t n = 2;
    for (size_t i = 0; args[i] && n < SBATCH_ARGS_MAX + 2u; i++) {
        argv[n++] = args[i];
    }
    int po[2], pe[2];
    if (pipe(po) != 0) {
        snprintf(err, errlen, "sbatch: pipe: %s", strerror(errno));
        return -1;
    }
    if (pipe(pe) != 0) {
        snprintf(err, errlen, "sbatch: pipe: %s", strerror(errno));
        close(po[0]);
        close(po[1]);
        return -1;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, po[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&fa, pe[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&fa, po[0]);
    posix_spawn_file_actions_addclose(&fa, pe[0]);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, "sbatch", &fa, NULL, (char *const *)argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(po[1]);
    close(pe[1]);
    if (rc != 0) {
        close(po[0]);
        close(pe[0]);
        snprintf(err, errlen,
                 rc == ENOENT ? "sbatch not found on PATH (is this a Slurm login node? --dry-run only "
                                "writes the scripts)"
                              : "sbatch: %s",
                 strerror(rc));
        return -1;
    }
    *out_fd = po[0];
    *err_fd = pe[0];
    return pid;
}

int campaign_sbatch(const char *const *args, uint64_t *job_id, char *err, size_t errlen)
{
    int out_fd = -1, err_fd = -1;
    const pid_t pid = start(args, &out_fd, &err_fd, err, errlen);
    if (pid < 0) {
        return -1;
    }
    char out[512], msg[1024];
    drain(out_fd, out, sizeof out); /* sbatch writes little: stderr's pipe cannot fill meanwhile */
    drain(err_fd, msg, sizeof msg);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const char *why = last_line(msg);
        snprintf(err, errlen, "sbatch failed (%s %d): %s", WIFEXITED(status) ? "exit" : "signal",
                 WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status), *why ? why : "no message");
        return -1;
    }
    char *id = (char *)first_line(out);
    id[strcspn(id, ";")] = '\0'; /* --parsable: "ID" or "ID;CLUSTER" */
    char why[160];
    if (cli_num_parse_u64("sbatch job id", id, 1, UINT64_MAX, job_id, why, sizeof why) != CLI_NUM_OK) {
        snprintf(err, errlen, "sbatch printed '%s', not a job id", id);
        return -1;
    }
    return 0;
}
