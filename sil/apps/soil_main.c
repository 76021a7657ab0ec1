/* soil_main.c — `ade-sil soil wheel`: one wheel on deformable soil at a given
 * load and slip, solved by the plant's own contact code (plant_soil.h), the
 * result as one JSON object on stdout. The soil is a named one of
 * sil/rovers/soils.yaml (hostlib/config/soil_load.h) or six numbers. */
#include "soil_main.h"

#include <getopt.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "cli_num.h"
#include "cli_opt.h"
#include "json_out.h"
#include "plant_soil.h"
#include "soil_load.h"

void soil_usage(FILE *fp)
{
    fputs("usage: ade-sil soil wheel --radius-m R --width-m B --load-n W --slip S\n"
          "                          (--soil NAME [--soils FILE] | --n N --kc KC --kphi KPHI\n"
          "                           --c-pa C --phi-deg PHI --k-m K) [--c1 C1] [--c2 C2]\n"
          "\n"
          "The quasi-static Bekker-Wong wheel (docs/reference.md section 6): finds the entry\n"
          "angle theta1 at which the soil carries the load W at slip S, and prints one JSON\n"
          "object: theta1_rad, theta_m_rad, sinkage_m, load_n, drawbar_pull_n, torque_nm,\n"
          "dp_over_w, iterations, status.\n"
          "  --radius-m R    wheel radius, (0, 10] m\n"
          "  --width-m B     wheel width, (0, 10] m\n"
          "  --load-n W      vertical load on the wheel, (0, 1e7] N\n"
          "  --slip S        [-1, 1]: driving s = 1 - v/(r w) >= 0, skid s = r w/v - 1 < 0\n"
          "  --soil NAME     a soil of FILE (default soils.yaml of the data folder's rovers)\n"
          "  --n N           sinkage exponent, [0.1, 2]\n"
          "  --kc KC         cohesive modulus, [0, 1e9] N/m^(n+1)\n"
          "  --kphi KPHI     frictional modulus, [0, 1e10] N/m^(n+2)\n"
          "  --c-pa C        cohesion, [0, 1e7] Pa\n"
          "  --phi-deg PHI   internal friction angle, [0, 90) degrees\n"
          "  --k-m K         shear deformation modulus, [1e-6, 1] m\n"
          "  --c1, --c2      theta_m = (c1 + c2 s) theta1, each [0, 1] (default 0.4, 0.15)\n"
          "Exit status: 0 solved; 1 load too large or no convergence; 2 bad usage or soil file.\n",
          fp);
}

/* The numeric options by index into NUM_OPTS; their getopt codes are O_NUM + index. */
enum { I_RADIUS, I_WIDTH, I_LOAD, I_SLIP, I_N, I_KC, I_KPHI, I_C, I_PHI, I_K, I_C1, I_C2, I_COUNT };
enum { O_NUM = 256, O_SOIL = O_NUM + I_COUNT, O_SOILS };

static const struct option SOIL_OPTS[] = {
    { "radius-m", required_argument, NULL, O_NUM + I_RADIUS },
    { "width-m", required_argument, NULL, O_NUM + I_WIDTH },
    { "load-n", required_argument, NULL, O_NUM + I_LOAD },
    { "slip", required_argument, NULL, O_NUM + I_SLIP },
    { "n", required_argument, NULL, O_NUM + I_N },
    { "kc", required_argument, NULL, O_NUM + I_KC },
    { "kphi", required_argument, NULL, O_NUM + I_KPHI },
    { "c-pa", required_argument, NULL, O_NUM + I_C },
    { "phi-deg", required_argument, NULL, O_NUM + I_PHI },
    { "k-m", required_argument, NULL, O_NUM + I_K },
    { "c1", required_argument, NULL, O_NUM + I_C1 },
    { "c2", required_argument, NULL, O_NUM + I_C2 },
    { "soil", required_argument, NULL, O_SOIL },
    { "soils", required_argument, NULL, O_SOILS },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

/* The numeric options in I_* order: name and valid range. */
typedef struct {
    const char *name;
    double lo, hi;
} num_opt_t;

static const num_opt_t NUM_OPTS[] = {
    { "--radius-m", 1e-6, 10.0 },
    { "--width-m", 1e-6, 10.0 },
    { "--load-n", 1e-9, 1e7 },
    { "--slip", -1.0, 1.0 },
    { "--n", SOIL_N_MIN, SOIL_N_MAX },
    { "--kc", 0.0, SOIL_KC_MAX },
    { "--kphi", 0.0, SOIL_KPHI_MAX },
    { "--c-pa", 0.0, SOIL_C_MAX_PA },
    { "--phi-deg", 0.0, SOIL_PHI_MAX },
    { "--k-m", SOIL_K_MIN_M, SOIL_K_MAX_M },
    { "--c1", 0.0, 1.0 },
    { "--c2", 0.0, 1.0 },
};
#define N_NUM (sizeof NUM_OPTS / sizeof NUM_OPTS[0])

typedef struct {
    double v[N_NUM];
    bool given[N_NUM];
    const char *soil;  /* --soil */
    const char *soils; /* --soils */
    int operands;      /* besides the sub-command word */
} soil_args_t;

static int take_option(void *ctx, int c, const char *arg)
{
    soil_args_t *a = ctx;
    if (c == CLI_OPT_ARG) {
        a->operands++;
        return 0;
    }
    if (c == O_SOIL || c == O_SOILS) {
        *(c == O_SOIL ? &a->soil : &a->soils) = arg;
        return 0;
    }
    const size_t i = (size_t)(c - O_NUM);
    if (c < O_NUM || i >= N_NUM) {
        return -1; /* not an option of SOIL_OPTS: getopt_long returns none other */
    }
    a->given[i] = true;
    if (cli_num_double("ade-sil", NUM_OPTS[i].name, arg, NUM_OPTS[i].lo, NUM_OPTS[i].hi, &a->v[i]) != 0) {
        return -1;
    }
    if (i == (size_t)I_PHI && a->v[i] >= SOIL_PHI_MAX) {
        /* tan(phi) is unbounded at 90 degrees: the closed range of cli_num cannot say so. */
        fprintf(stderr, "ade-sil: --phi-deg: '%s' is out of range [0, 90)\n", arg);
        return -1;
    }
    return 0;
}

/* Exactly one way of naming the soil, and every wheel number. 0, or -1 after the message. */
static int check_args(const soil_args_t *a)
{
    bool any_soil_number = false;
    bool all_soil_numbers = true;
    for (size_t i = (size_t)I_N; i <= (size_t)I_K; i++) {
        any_soil_number = any_soil_number || a->given[i];
        all_soil_numbers = all_soil_numbers && a->given[i];
    }
    for (size_t i = 0U; i <= (size_t)I_SLIP; i++) {
        if (!a->given[i]) {
            fprintf(stderr, "ade-sil: soil wheel: %s is required (try ade-sil soil --help)\n",
                    NUM_OPTS[i].name);
            return -1;
        }
    }
    if (a->operands != 0 || (a->soil != NULL) == any_soil_number || (a->soil == NULL && !all_soil_numbers) ||
        (a->soils != NULL && a->soil == NULL)) {
        fprintf(stderr, "ade-sil: soil wheel: give either --soil NAME or all of --n --kc --kphi --c-pa "
                        "--phi-deg --k-m, and no operands (try ade-sil soil --help)\n");
        return -1;
    }
    return 0;
}

/* The soil of the arguments into *s; 0, or -1 after the file:line:column message. */
static int soil_of_args(const soil_args_t *a, soil_model_t *s)
{
    if (a->soil == NULL) {
        memset(s, 0, sizeof *s);
        (void)snprintf(s->name, sizeof s->name, "%s", "custom");
        s->n = a->v[I_N];
        s->kc = a->v[I_KC];
        s->kphi = a->v[I_KPHI];
        s->c_pa = a->v[I_C];
        s->phi_deg = a->v[I_PHI];
        s->k_m = a->v[I_K];
        return 0;
    }
    char path[1024];
    char err[1024];
    const char *file = a->soils != NULL ? a->soils : soil_default_path(path, sizeof path);
    if (soil_load(file, a->soil, s, err, sizeof err) != SOIL_OK) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}

static void print_result(const soil_model_t *s, const soil_args_t *a, plant_soil_status_t st,
                         const plant_soil_result_t *r)
{
    json_out_t j;
    json_begin(&j, stdout);
    json_field_str(&j, "soil", s->name);
    json_field_str(&j, "status", plant_soil_status_name(st));
    json_field_num(&j, "radius_m", a->v[I_RADIUS]);
    json_field_num(&j, "width_m", a->v[I_WIDTH]);
    json_field_num(&j, "slip", a->v[I_SLIP]);
    json_field_num(&j, "load_wanted_n", a->v[I_LOAD]);
    json_field_num(&j, "theta1_rad", r->theta1_rad);
    json_field_num(&j, "theta_m_rad", r->theta_m_rad);
    json_field_num(&j, "sinkage_m", r->sinkage_m);
    json_field_num(&j, "load_n", r->load_n);
    json_field_num(&j, "drawbar_pull_n", r->drawbar_pull_n);
    json_field_num(&j, "torque_nm", r->torque_nm);
    json_field_num(&j, "dp_over_w", r->load_n > 0.0 ? r->drawbar_pull_n / r->load_n : 0.0);
    json_field_int(&j, "iterations", (int64_t)r->iterations);
    json_end(&j);
}

static int cmd_wheel(soil_args_t *a)
{
    soil_model_t soil;
    if (soil_of_args(a, &soil) != 0) {
        return CLI_EXIT_USAGE;
    }
    const plant_soil_wheel_t wheel = {
        a->v[I_RADIUS],
        a->v[I_WIDTH],
        a->given[I_C1] ? a->v[I_C1] : PLANT_SOIL_C1,
        a->given[I_C2] ? a->v[I_C2] : PLANT_SOIL_C2,
    };
    const double slip = a->v[I_SLIP];
    const char *why = NULL;
    if (plant_soil_check(&soil, &wheel, slip, &why) != PLANT_SOIL_OK) {
        fprintf(stderr, "ade-sil: soil wheel: %s\n", why);
        return CLI_EXIT_USAGE;
    }
    plant_soil_result_t r;
    memset(&r, 0, sizeof r);
    const plant_soil_status_t st = plant_soil_solve(&soil, &wheel, slip, a->v[I_LOAD], &r);
    print_result(&soil, a, st, &r);
    return st == PLANT_SOIL_OK ? 0 : 1;
}

int soil_main(int argc, char **argv)
{
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        soil_usage(stdout);
        return 0;
    }
    if (argc < 2 || strcmp(argv[1], "wheel") != 0) {
        fprintf(stderr, "ade-sil: soil: the sub-command is 'wheel' (try ade-sil soil --help)\n");
        return CLI_EXIT_USAGE;
    }
    soil_args_t a;
    memset(&a, 0, sizeof a);
    const cli_scan_t sc = cli_opt_scan(argc - 1, argv + 1, "h", SOIL_OPTS, "ade-sil: soil wheel",
                                       "ade-sil soil --help", take_option, &a);
    if (sc == CLI_SCAN_HELP) {
        soil_usage(stdout);
        return 0;
    }
    if (sc != CLI_SCAN_OK || check_args(&a) != 0) {
        return CLI_EXIT_USAGE;
    }
    return cmd_wheel(&a);
}
