/* soil_load.c — the soil-file loader (soil_load.h): every entry of the file
 * is checked against the ranges of soil_model.h, then the one asked for is
 * copied out. */
#include "soil_load.h"

#include <stdio.h>
#include <string.h>

#include "data_dir.h"
#include "yaml_doc.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static const char *const SOIL_KEYS[] = { "source",  "n",  "kc_n_per_m_n1", "kphi_n_per_m_n2", "c_pa",
                                         "phi_deg", "k_m" };

/* One soil mapping into *s (its name is the mapping's key). */
static int read_soil(const ydoc_t *doc, const ydoc_node_t *map, soil_model_t *s, char *err, size_t errlen)
{
    return soil_read_map(doc, map, true, s, err, errlen);
}

int soil_read_map(const ydoc_t *doc, const ydoc_node_t *map, bool source_required, soil_model_t *s, char *err,
                  size_t errlen)
{
    int rc = ydoc_check_keys(doc, map, SOIL_KEYS, COUNT(SOIL_KEYS), err, errlen);
    if (rc == YDOC_OK && (source_required || ydoc_find(map, "source") != NULL)) {
        char source[256]; /* checked to be text, kept only in the file */
        rc = ydoc_get_string(doc, map, "source", source, sizeof source, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "n", SOIL_N_MIN, SOIL_N_MAX, &s->n, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "kc_n_per_m_n1", 0.0, SOIL_KC_MAX, &s->kc, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "kphi_n_per_m_n2", 0.0, SOIL_KPHI_MAX, &s->kphi, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "c_pa", 0.0, SOIL_C_MAX_PA, &s->c_pa, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "phi_deg", 0.0, SOIL_PHI_MAX, &s->phi_deg, err, errlen);
    }
    if (rc == YDOC_OK && s->phi_deg >= SOIL_PHI_MAX) {
        /* tan(phi) is unbounded at 90 degrees: the closed range above cannot say so. */
        rc = ydoc_error(doc, ydoc_find(map, "phi_deg"), false, YDOC_ERANGE, err, errlen,
                        "'phi_deg' must be in [0, 90) degrees, got %g", s->phi_deg);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, map, "k_m", SOIL_K_MIN_M, SOIL_K_MAX_M, &s->k_m, err, errlen);
    }
    if (rc == YDOC_OK && s->kc <= 0.0 && s->kphi <= 0.0) {
        rc = ydoc_error(doc, map, true, YDOC_ERANGE, err, errlen,
                        "kc_n_per_m_n1 and kphi_n_per_m_n2 are both 0: the soil would carry no load");
    }
    return rc;
}

/* The names of the file's soils, "a, b, c", for the unknown-name message. */
static void list_names(const ydoc_node_t *soils, char *buf, size_t len)
{
    size_t used = 0U;
    buf[0] = '\0';
    for (size_t i = 0U; i < ydoc_count(soils) && used < len; i++) {
        int n = snprintf(buf + used, len - used, "%s%s", i > 0U ? ", " : "", ydoc_key(ydoc_at(soils, i)));
        used += n > 0 ? (size_t)n : 0U;
    }
}

static int load_doc(const ydoc_t *doc, const char *name, soil_model_t *out, char *err, size_t errlen)
{
    static const char *const top[] = { "soils" };
    const ydoc_node_t *root = ydoc_root(doc);
    const ydoc_node_t *soils = NULL;
    int rc = ydoc_check_keys(doc, root, top, COUNT(top), err, errlen);
    if (rc == YDOC_OK) {
        rc = ydoc_get_map(doc, root, "soils", &soils, err, errlen);
    }
    const ydoc_node_t *found = NULL;
    for (size_t i = 0U; rc == YDOC_OK && i < ydoc_count(soils); i++) {
        const ydoc_node_t *map = ydoc_at(soils, i);
        soil_model_t s;
        memset(&s, 0, sizeof s);
        rc = read_soil(doc, map, &s, err, errlen);
        if (rc == YDOC_OK && strcmp(ydoc_key(map), name) == 0) {
            found = map;
            *out = s;
        }
    }
    if (rc == YDOC_OK && found == NULL) {
        char names[512];
        list_names(soils, names, sizeof names);
        rc = ydoc_error(doc, soils, true, YDOC_EKEY, err, errlen, "unknown soil '%s' (the file holds: %s)",
                        name, names);
    }
    return rc;
}

int soil_load(const char *path, const char *name, soil_model_t *out, char *err, size_t errlen)
{
    if (path == NULL || name == NULL || out == NULL) {
        if (err != NULL && errlen > 0U) {
            (void)snprintf(err, errlen, "<soil>:0:0: NULL argument");
        }
        return SOIL_EARG;
    }
    memset(out, 0, sizeof *out);
    if (name[0] == '\0' || strlen(name) >= SOIL_NAME_MAX) {
        if (err != NULL && errlen > 0U) {
            (void)snprintf(err, errlen, "%s:0:0: soil name must be 1..%d characters", path,
                           SOIL_NAME_MAX - 1);
        }
        return SOIL_EARG;
    }
    ydoc_t *doc = NULL;
    int rc = ydoc_parse_file(path, &doc, err, errlen);
    if (rc != YDOC_OK) {
        return rc == YDOC_EIO ? SOIL_EFILE : SOIL_ESCHEMA;
    }
    rc = load_doc(doc, name, out, err, errlen);
    ydoc_free(doc);
    if (rc != YDOC_OK) {
        memset(out, 0, sizeof *out);
        return SOIL_ESCHEMA;
    }
    (void)snprintf(out->name, sizeof out->name, "%s", name);
    return SOIL_OK;
}

const char *soil_default_path(char *buf, size_t len)
{
    data_dir_t dir;
    data_dir_find(&dir);
    (void)data_dir_path(&dir, DATA_ROVERS, "soils.yaml", buf, len);
    return buf;
}
