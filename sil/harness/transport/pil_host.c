/*
 * pil_host.c — QEMU per ADE and the framed link to the PIL image; see pil_host.h.
 */
#define _GNU_SOURCE
#include "pil_host.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "data_dir.h"

#define PIL_BUF           (2u * (PIL_PAYLOAD_MAX + 6u))
#define PIL_TIMEOUT_MS    2000u
#define PIL_BOOT_EXTRA_MS 5000u

/* The mailbox in the board's PSRAM (firmware/port/mps2/mps2_mbox.c): QEMU's
 * RAM backend is a file both map; the link's bytes go through its two rings
 * and one UART byte each way is the doorbell. */
#define MBOX_SIZE  (16u << 20) /* the board's PSRAM, the machine's RAM */
#define MBOX_MAGIC 0x4D4C4950u
#define MBOX_RING  8192u
enum { MB_MAGIC = 0, MB_IN_HEAD = 1, MB_IN_TAIL = 2, MB_OUT_HEAD = 3, MB_OUT_TAIL = 4 };
#define MBOX_IN_OFF  0x100u
#define MBOX_OUT_OFF (0x100u + MBOX_RING)

struct pil_host {
    pid_t pid;
    int to_fd, from_fd; /* the board's UART0: our writes are its input */
    int side;
    uint32_t timeout_ms;
    uint8_t buf[PIL_BUF];
    size_t n;
    uint8_t *mbox; /* MBOX_SIZE bytes shared with QEMU */
    uint32_t in_head, out_tail;
    uint32_t frames_in, corrupt_at; /* test hook: ADE_SIL_PIL_CORRUPT_RX=N spoils answer N (1-based) */
    uint32_t overhead;              /* HELLO_ACK: counts of the board's timing wrapper around an empty step */
    bool ade_state;                 /* HELLO asks for the ADE state with each step */
    char mem_path[PATH_MAX];
};

static uint32_t mb_load(const pil_host_t *h, int w)
{
    return __atomic_load_n((const uint32_t *)(const void *)h->mbox + w, __ATOMIC_ACQUIRE);
}

static void mb_store(pil_host_t *h, int w, uint32_t v)
{
    __atomic_store_n((uint32_t *)(void *)h->mbox + w, v, __ATOMIC_RELEASE);
}

/* The shared file QEMU takes as the board's RAM, mapped here, with the magic that selects the mailbox. */
static int mbox_create(pil_host_t *h, char *err, size_t errlen)
{
    const char *dir =
        access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    snprintf(h->mem_path, sizeof h->mem_path, "%s/ade-sil-pil-XXXXXX", dir);
    const int fd = mkstemp(h->mem_path);
    if (fd < 0 || ftruncate(fd, MBOX_SIZE) != 0) {
        snprintf(err, errlen, "cannot create the board's memory file in %s: %s", dir, strerror(errno));
        if (fd >= 0) {
            close(fd);
        }
        return -1;
    }
    void *m = mmap(NULL, MBOX_SIZE, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    close(fd);
    if (m == MAP_FAILED) {
        snprintf(err, errlen, "mmap: %s", strerror(errno));
        return -1;
    }
    h->mbox = m;
    mb_store(h, MB_MAGIC, MBOX_MAGIC);
    return 0;
}

static uint64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

/* A program name without '/' is looked up on PATH, as execvp would. */
static int program_exists(const char *prog)
{
    if (strchr(prog, '/')) {
        return access(prog, X_OK) == 0;
    }
    const char *path = getenv("PATH");
    char dir[PATH_MAX];
    while (path && *path) {
        const char *end = strchr(path, ':');
        const size_t len = end ? (size_t)(end - path) : strlen(path);
        snprintf(dir, sizeof dir, "%.*s/%s", (int)len, path, prog);
        if (len && access(dir, X_OK) == 0) {
            return 1;
        }
        path = end ? end + 1 : NULL;
    }
    return 0;
}

/* The image of make pil beside the program (build/bin/../pil in a build tree);
 * else the installed copy's, <pkgdatadir>/pil (mk/install.mk, data_dir.h). */
static void default_image(char *out, size_t n)
{
    char self[PATH_MAX];
    const ssize_t k = readlink("/proc/self/exe", self, sizeof self - 1);
    self[k > 0 ? k : 0] = '\0';
    char *slash = strrchr(self, '/');
    if (slash) {
        *slash = '\0';
    }
    const int k2 = snprintf(out, n, "%.*s/../pil/ade_pil.elf", (int)(sizeof self - 32), self);
    (void)k2; /* a path this long is refused by access() later, with the message */
    data_dir_t d;
    data_dir_find(&d);
    if (access(out, R_OK) != 0 && d.installed) {
        (void)snprintf(out, n, "%s/pil/ade_pil.elf", d.root);
    }
}

static void child_exec(const char *qemu, const char *image, uint32_t shift, const char *log, const char *mem)
{
    const int lf = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (lf >= 0) {
        dup2(lf, STDERR_FILENO);
    }
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    char icount[32], obj[PATH_MAX + 96];
    snprintf(icount, sizeof icount, "shift=%u", shift);
    snprintf(obj, sizeof obj, "memory-backend-file,id=pilmem,mem-path=%s,size=16M,share=on", mem);
    execlp(qemu, qemu, "-M", "mps2-an386,memory-backend=pilmem", "-object", obj, "-nodefaults", "-display",
           "none", "-monitor", "none", "-nic", "none", "-serial", "stdio", "-icount", icount, "-kernel",
           image, (char *)NULL);
    fprintf(stderr, "ade-sil: cannot run %s: %s\n", qemu, strerror(errno));
    _exit(127);
}

static int spawn(pil_host_t *h, const char *qemu, const char *image, uint32_t shift, const char *log_dir,
                 char *err, size_t errlen)
{
    int in[2], out[2];
    if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0) {
        snprintf(err, errlen, "pipe: %s", strerror(errno));
        return -1;
    }
    char log[PATH_MAX];
    snprintf(log, sizeof log, "%s/pil_qemu_%c.log", log_dir ? log_dir : "/dev", h->side ? 'R' : 'L');
    if (!log_dir) {
        snprintf(log, sizeof log, "/dev/null");
    }
    h->pid = fork();
    if (h->pid < 0) {
        snprintf(err, errlen, "fork: %s", strerror(errno));
        close(in[0]), close(in[1]), close(out[0]), close(out[1]);
        return -1;
    }
    if (h->pid == 0) {
        dup2(in[0], STDIN_FILENO);
        dup2(out[1], STDOUT_FILENO);
        child_exec(qemu, image, shift, log, h->mem_path);
    }
    close(in[0]);
    close(out[1]);
    h->to_fd = in[1];
    h->from_fd = out[0];
    return 0;
}

/* QEMU's end, for the message: its exit status or signal, or that it still runs. */
static void describe_exit(pil_host_t *h, char *what, size_t n)
{
    int st = 0;
    pid_t w = 0;
    for (int k = 0; k < 50 && w == 0; k++) { /* EOF may come just before the exit */
        w = waitpid(h->pid, &st, WNOHANG);
        if (w == 0) {
            usleep(10000);
        }
    }
    if (w == h->pid) {
        h->pid = -1;
        if (WIFSIGNALED(st)) {
            snprintf(what, n, "QEMU was killed (signal %d)", WTERMSIG(st));
        } else {
            snprintf(what, n, "QEMU exited (status %d)", WEXITSTATUS(st));
        }
    } else {
        snprintf(what, n, "QEMU closed the link");
    }
}

/* The doorbell: one byte on the board's UART input (it sleeps in WFI until one comes). */
static int ring_bell(pil_host_t *h, char *err, size_t errlen)
{
    const uint8_t bell = 0;
    ssize_t k;
    do {
        k = write(h->to_fd, &bell, 1);
    } while (k < 0 && errno == EINTR);
    if (k != 1) {
        describe_exit(h, err, errlen);
        return -1;
    }
    return 0;
}

int pil_host_send(pil_host_t *h, const uint8_t *payload, uint16_t len, char *err, size_t errlen)
{
    uint8_t f[PIL_PAYLOAD_MAX + 6u];
    const uint8_t hdr[2] = { (uint8_t)(len & 0xffu), (uint8_t)(len >> 8) };
    const uint16_t crc = pil_crc16(pil_crc16(0xffffu, hdr, 2u), payload, len);
    f[0] = PIL_SYNC0;
    f[1] = PIL_SYNC1;
    memcpy(&f[2], hdr, 2u);
    memcpy(&f[4], payload, len);
    f[4u + len] = (uint8_t)(crc & 0xffu);
    f[5u + len] = (uint8_t)(crc >> 8);
    const size_t total = (size_t)len + 6u;
    if (h->in_head - mb_load(h, MB_IN_TAIL) + total > MBOX_RING) {
        snprintf(err, errlen, "the board did not take its previous request");
        return -1;
    }
    for (size_t i = 0; i < total; i++) {
        h->mbox[MBOX_IN_OFF + ((h->in_head + i) & (MBOX_RING - 1u))] = f[i];
    }
    h->in_head += (uint32_t)total;
    mb_store(h, MB_IN_HEAD, h->in_head);
    return ring_bell(h, err, errlen);
}

/* 1: a whole frame is at the front of buf (*flen bytes), 0: not yet, -1: bad CRC. */
static int frame_ready(pil_host_t *h, size_t *flen)
{
    size_t s = 0;
    while (s + 1 < h->n && !(h->buf[s] == PIL_SYNC0 && h->buf[s + 1] == PIL_SYNC1)) {
        s++;
    }
    memmove(h->buf, h->buf + s, h->n - s); /* what precedes a sync is noise */
    h->n -= s;
    if (h->n < 4) {
        return 0;
    }
    const size_t len = (size_t)h->buf[2] | ((size_t)h->buf[3] << 8);
    if (len > PIL_PAYLOAD_MAX) {
        return -1;
    }
    if (h->n < len + 6u) {
        return 0;
    }
    const uint16_t want = pil_crc16(0xffffu, &h->buf[2], (uint32_t)len + 2u);
    const uint16_t got = (uint16_t)(h->buf[4 + len] | (h->buf[5 + len] << 8));
    *flen = len + 6u;
    return want == got ? 1 : -1;
}

/* What the board put in its out ring since the last call, to buf (the test hook may spoil one answer). */
static void drain_ring(pil_host_t *h)
{
    const uint32_t head = mb_load(h, MB_OUT_HEAD);
    while (h->out_tail != head && h->n < sizeof h->buf) {
        h->buf[h->n++] = h->mbox[MBOX_OUT_OFF + (h->out_tail & (MBOX_RING - 1u))];
        h->out_tail++;
    }
    mb_store(h, MB_OUT_TAIL, h->out_tail);
}

/* Waits for the board's doorbell, at most until deadline, then takes what it sent. 0, or -1 with err. */
static int fill(pil_host_t *h, uint64_t deadline, char *err, size_t errlen)
{
    const uint64_t t = now_ms();
    struct pollfd pf = { h->from_fd, POLLIN, 0 };
    const int r = t < deadline ? poll(&pf, 1, (int)(deadline - t)) : 0;
    if (r < 0 && errno == EINTR) {
        return 0;
    }
    if (r <= 0) {
        snprintf(err, errlen, "no answer within %u ms", h->timeout_ms);
        return -1;
    }
    uint8_t bells[256];
    const ssize_t k = read(h->from_fd, bells, sizeof bells);
    if (k <= 0) {
        describe_exit(h, err, errlen);
        return -1;
    }
    drain_ring(h);
    return 0;
}

int pil_host_recv(pil_host_t *h, uint8_t want, uint8_t *buf, uint16_t *len, char *err, size_t errlen)
{
    const uint64_t deadline = now_ms() + h->timeout_ms;
    size_t flen = 0;
    int ready;
    drain_ring(h);
    while ((ready = frame_ready(h, &flen)) == 0) {
        if (fill(h, deadline, err, errlen) != 0) {
            return -1;
        }
    }
    if (ready > 0 && ++h->frames_in == h->corrupt_at) {
        h->buf[4] ^= 0x40u; /* as a bit error on the link would: the CRC no longer matches */
        ready = frame_ready(h, &flen);
    }
    if (ready < 0) {
        h->n = 0; /* the link's bytes can no longer be trusted: nothing of them is taken later */
        snprintf(err, errlen, "link frame with a bad CRC or length from the board");
        return -1;
    }
    const uint16_t n = (uint16_t)(flen - 6u);
    memcpy(buf, h->buf + 4, n);
    memmove(h->buf, h->buf + flen, h->n - flen);
    h->n -= flen;
    *len = n;
    if (n == 0 || buf[0] != want) {
        snprintf(err, errlen, "%s",
                 n && buf[0] == PIL_MSG_NAK
                     ? "the board rejected a link frame (bad CRC or request on its side)"
                     : "unexpected answer on the link");
        return -1;
    }
    return 0;
}

static int hello(pil_host_t *h, char *err, size_t errlen)
{
    const uint8_t req[3] = { PIL_MSG_HELLO, (uint8_t)h->side, h->ade_state ? PIL_HELLO_STATE : 0u };
    uint8_t ans[PIL_PAYLOAD_MAX];
    uint16_t n = 0;
    const uint32_t t = h->timeout_ms;
    h->timeout_ms = t + PIL_BOOT_EXTRA_MS; /* QEMU's own start-up */
    int rc = pil_host_send(h, req, sizeof req, err, errlen);
    rc = rc ? rc : pil_host_recv(h, PIL_MSG_HELLO_ACK, ans, &n, err, errlen);
    h->timeout_ms = t;
    if (rc == 0 && n == 7) {
        h->overhead =
            (uint32_t)ans[3] | ((uint32_t)ans[4] << 8) | ((uint32_t)ans[5] << 16) | ((uint32_t)ans[6] << 24);
    }
    if (rc == 0 && (n != 7 || ans[1] != PIL_VERSION || ans[2] != (uint8_t)h->side)) {
        snprintf(err, errlen, "the board answered HELLO with version %d side %d (want %d, %d)",
                 n > 1 ? (int)ans[1] : 0, n > 2 ? (int)ans[2] : 0, (int)PIL_VERSION, h->side);
        rc = -1;
    }
    if (rc != 0 && strstr(err, "no answer")) {
        snprintf(err, errlen, "the board did not answer HELLO within %u ms", t + PIL_BOOT_EXTRA_MS);
    }
    return rc;
}

int pil_host_open(pil_host_t **out, const pil_options_t *opt, int side, const char *log_dir, char *err,
                  size_t errlen)
{
    *out = NULL;
    const char *qemu = opt->qemu ? opt->qemu : "qemu-system-arm";
    char image[PATH_MAX];
    if (opt->image) {
        snprintf(image, sizeof image, "%s", opt->image);
    } else {
        default_image(image, sizeof image);
    }
    if (!program_exists(qemu)) {
        snprintf(err, errlen, "%s not found (install qemu-system-arm: make deps)", qemu);
        return -1;
    }
    if (access(image, R_OK) != 0) {
        snprintf(err, errlen, "PIL image %s missing (make pil builds it)", image);
        return -1;
    }
    pil_host_t *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    h->side = side;
    h->ade_state = opt->ade_state;
    h->pid = -1;
    h->to_fd = h->from_fd = -1;
    h->timeout_ms = opt->timeout_ms ? opt->timeout_ms : PIL_TIMEOUT_MS;
    const char *bad = getenv("ADE_SIL_PIL_CORRUPT_RX");
    h->corrupt_at = bad ? (uint32_t)strtoul(bad, NULL, 10) : 0u;
    signal(SIGPIPE, SIG_IGN); /* a QEMU gone shows as EPIPE on the link, not as our death */
    if (mbox_create(h, err, errlen) != 0 ||
        spawn(h, qemu, image, opt->icount_shift, log_dir, err, errlen) != 0 || hello(h, err, errlen) != 0) {
        pil_host_close(h);
        return -1;
    }
    unlink(h->mem_path); /* QEMU has it open: nothing is left behind, whatever happens next */
    h->mem_path[0] = '\0';
    *out = h;
    return 0;
}

uint32_t pil_host_overhead(const pil_host_t *h)
{
    return h->overhead;
}

void pil_host_close(pil_host_t *h)
{
    if (!h) {
        return;
    }
    if (h->to_fd >= 0) {
        close(h->to_fd);
    }
    if (h->from_fd >= 0) {
        close(h->from_fd);
    }
    if (h->pid > 0) {
        kill(h->pid, SIGTERM);
        int st;
        pid_t w = 0;
        for (int k = 0; k < 100 && w == 0; k++) {
            w = waitpid(h->pid, &st, WNOHANG);
            if (w == 0) {
                usleep(10000);
            }
        }
        if (w == 0) {
            kill(h->pid, SIGKILL);
            waitpid(h->pid, &st, 0);
        }
    }
    if (h->mbox) {
        munmap(h->mbox, MBOX_SIZE);
    }
    if (h->mem_path[0]) {
        unlink(h->mem_path);
    }
    free(h);
}
