/*
 * data_dir.c — finding the data folder (data_dir.h has the rules and the two
 * layouts). Kept apart from the loaders so that every program, and every
 * kind of file, asks one place: an installed copy must never read the
 * current folder or a source tree it was built from.
 */
#include "data_dir.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* How far above the program's folder a checkout is looked for: build/bin is
 * two levels deep, build/san/tests/sil/scenario five. */
#define SOURCE_SEARCH_LEVELS 6

/* The marker of each layout: a file every copy of the data holds. */
#define INSTALLED_MARKER "rovers/soils.yaml"
#define SOURCE_MARKER    "sil/rovers/soils.yaml"

static const char *const INSTALLED_SUBDIR[DATA_KIND_COUNT] = {
    "rovers", "scenarios", "campaigns", "scripts", "tools", "can_db",
};
static const char *const SOURCE_SUBDIR[DATA_KIND_COUNT] = {
    "sil/rovers", "sil/scenarios", "sil/campaigns", "sil/scripts", "sil/tools", "can_db",
};

static void set_dir(data_dir_t *d, const char *root, bool installed, const char *how)
{
    (void)snprintf(d->root, sizeof d->root, "%s", root);
    d->installed = installed;
    d->how = how;
}

static const char *env_nonempty(const char *name)
{
    const char *v = getenv(name);
    return (v != NULL && v[0] != '\0') ? v : NULL;
}

/* True if <dir>/<marker> can be read. */
static bool has_marker(const char *dir, const char *marker)
{
    char path[DATA_DIR_MAX + 64];
    const int n = snprintf(path, sizeof path, "%s/%s", dir, marker);
    return n > 0 && (size_t)n < sizeof path && access(path, R_OK) == 0;
}

/* Cuts the last path component off path in place; false if none is left. */
static bool parent_of(char *path)
{
    char *slash = strrchr(path, '/');
    if (slash == NULL || slash == path) {
        return false;
    }
    *slash = '\0';
    return true;
}

/* Rules 3 and 4 for the folder the program is in (bin is modified). */
static bool find_near_program(char *bin, data_dir_t *d)
{
    char share[DATA_DIR_MAX];
    char prefix[DATA_DIR_MAX];
    (void)snprintf(prefix, sizeof prefix, "%s", bin);
    if (!parent_of(prefix)) {
        prefix[0] = '\0'; /* the program is in a top folder: the prefix is / */
    }
    const int n = snprintf(share, sizeof share, "%s/share/ade-sil", prefix);
    if (n > 0 && (size_t)n < sizeof share && has_marker(share, INSTALLED_MARKER)) {
        set_dir(d, share, true, "installed, next to the program");
        return true;
    }
    for (int level = 0; level < SOURCE_SEARCH_LEVELS; level++) {
        if (!parent_of(bin)) {
            break;
        }
        if (has_marker(bin, SOURCE_MARKER)) {
            set_dir(d, bin, false, "source tree, above the program");
            return true;
        }
    }
    return false;
}

void data_dir_find_for(const char *exe, data_dir_t *d)
{
    const char *datadir = env_nonempty("ADE_SIL_DATADIR");
    const char *root = env_nonempty("ADE_SIL_ROOT");
    char bin[DATA_DIR_MAX];
    bool found = false;
    if (datadir != NULL) {
        set_dir(d, datadir, true, "ADE_SIL_DATADIR");
        found = true;
    } else if (root != NULL) {
        set_dir(d, root, false, "ADE_SIL_ROOT, a source tree");
        found = true;
    } else if (exe != NULL && exe[0] == '/' && strlen(exe) < sizeof bin) {
        (void)snprintf(bin, sizeof bin, "%s", exe);
        found = parent_of(bin) && find_near_program(bin, d);
    } else {
        /* no program path: only the fallback below is left */
    }
    if (!found) {
        set_dir(d, ".", false, "current folder, no data folder found near the program");
    }
}

void data_dir_find(data_dir_t *d)
{
    char exe[DATA_DIR_MAX];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1U);
    exe[n > 0 ? n : 0] = '\0';
    data_dir_find_for(exe, d);
}

const char *data_dir_subdir(const data_dir_t *d, data_kind_t kind)
{
    if ((int)kind < 0 || kind >= DATA_KIND_COUNT) {
        return "";
    }
    return d->installed ? INSTALLED_SUBDIR[kind] : SOURCE_SUBDIR[kind];
}

int data_dir_path(const data_dir_t *d, data_kind_t kind, const char *name, char *buf, size_t len)
{
    const bool bare = name == NULL || name[0] == '\0';
    const int n =
        snprintf(buf, len, "%s/%s%s%s", d->root, data_dir_subdir(d, kind), bare ? "" : "/", bare ? "" : name);
    if (n < 0 || (size_t)n >= len) {
        if (len > 0U) {
            buf[0] = '\0';
        }
        return -1;
    }
    return 0;
}

const char *data_dir_python(const data_dir_t *d, char *buf, size_t len)
{
    if (!d->installed) {
        (void)snprintf(buf, len, "%s/.venv/bin/python", d->root);
        return buf;
    }
    (void)snprintf(buf, len, "%s/venv/bin/python", d->root);
    if (access(buf, X_OK) != 0) {
        (void)snprintf(buf, len, "/usr/bin/python3");
    }
    return buf;
}
