/* cli_options.c -- the option table, --help, and strict parsing. */
#define _POSIX_C_SOURCE 200809L

#include "cli_options.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef enum {
  OPT_LAMBDA, OPT_TORQUE, OPT_SUBSTRATE, OPT_METHOD, OPT_GRID, OPT_N, OPT_TOL, OPT_FORMAT,
  OPT_PROFILE, OPT_CONVERGENCE, OPT_BOUNDARY_LAYER, OPT_LAMBDA_RANGE,
  OPT_LEVELS, OPT_OUTPUT, OPT_SLIDING, OPT_RADIUS, OPT_LOAD,
  OPT_SHEAR_MODULUS, OPT_YOUNGS_MODULUS, OPT_POISSON, OPT_VISCOSITY, OPT_SPEED,
  OPT_TORQUE_SI, OPT_THICKNESS, OPT_SWEEP, OPT_RESUME, OPT_THREADS, OPT_TABLE,
  OPT_TORQUE_CURVES, OPT_CONSTANTS, OPT_BASE, OPT_LAYER_FAMILY,
  OPT_CAVITATION, OPT_CAVITY_PRESSURE, OPT_CAVITY_PRESSURE_SI, OPT_VERBOSE, OPT_HELP, OPT_VERSION,
  OPT_COUNT
} cli_option_id;

/* The one table.  A default, if any, is applied through the same code as
 * the command line, so --help cannot disagree with what the program does. */
typedef struct {
  const char *name;      /* long form, without "--"                       */
  char short_name;       /* 0: long form only                             */
  const char *arg;       /* argument name; NULL for a flag                */
  const char *help;
  const char *def;       /* default value as typed; NULL: none            */
} cli_option;

static const cli_option options[OPT_COUNT] = {
  [OPT_LAMBDA] = {"lambda", 'L', "L",
                  "entrainment speed Lambda > 0 (required)", NULL},
  [OPT_TORQUE] = {"torque", 'T', "T",
                  "applied torque T = torque / (L a)", "0"},
  [OPT_SUBSTRATE] = {"substrate", 's', "thick|thin|layer",
                     "thick: half-space; thin: coating; layer: an elastic "
                     "layer of --thickness D on a rigid base", "thick"},
  [OPT_METHOD] = {"method", 0, "nk|dense",
                  "nk: Newton-Krylov; dense: dense-Jacobian baseline", "nk"},
  [OPT_GRID] = {"grid", 0, "auto|graded|uniform|clustered",
                "graded: smooth map, nodes per edge layer fixed at every "
                "Lambda, N intervals, no FFT; clustered: edge layers of an "
                "FFT grid of N intervals; uniform: N points; auto: graded "
                "for one Lambda (solve, --sweep, --convergence, "
                "--boundary-layer, --constants), uniform for continuations "
                "across Lambda", "auto"},
  [OPT_N] = {"n", 'n', "N",
             "finest grid size (graded, clustered: intervals; uniform: points), 32 to 2^24; 0: automatic", "0"},
  [OPT_TOL] = {"tol", 't', "TOL",
               "relative error target, in (0, 0.1]", "1e-6"},
  [OPT_FORMAT] = {"format", 'f', "text|json", "output format", "text"},
  [OPT_PROFILE] = {"profile", 'p', "FILE",
                   "write x,p,h,delta of the finest grid (CSV)", NULL},
  [OPT_CONVERGENCE] = {"convergence", 0, NULL,
                       "grid-refinement table at --lambda", NULL},
  [OPT_BOUNDARY_LAYER] = {"boundary-layer", 0, NULL,
                          "boundary-layer study over --lambda-range", NULL},
  [OPT_LAMBDA_RANGE] = {"lambda-range", 0, "LO:HI[:N]",
                        "N log-spaced Lambda from LO to HI", NULL},
  [OPT_LEVELS] = {"levels", 0, "K",
                  "--convergence: number of grids, 3 to 12", "5"},
  [OPT_OUTPUT] = {"output", 'o', "FILE",
                  "write a study's or a sweep's table (CSV)", NULL},
  [OPT_SLIDING] = {"sliding", 0, "LAMBDA_S",
                   "find every state with Lambda - Omega = LAMBDA_S at "
                   "--torque", NULL},
  [OPT_RADIUS] = {"radius", 0, "R", "physical units: cylinder radius [m]",
                  NULL},
  [OPT_LOAD] = {"load", 0, "L", "normal load per unit length [N/m]", NULL},
  [OPT_SHEAR_MODULUS] = {"shear-modulus", 0, "G",
                         "substrate shear modulus [Pa]", NULL},
  [OPT_YOUNGS_MODULUS] = {"youngs-modulus", 0, "E",
                          "or Young's modulus [Pa] (G = E / (2 (1 + nu)))",
                          NULL},
  [OPT_POISSON] = {"poisson", 0, "NU",
                   "Poisson ratio, in (-1, 1/2] (--substrate layer: in "
                   "[0, 1/2], default 1/2)", NULL},
  [OPT_VISCOSITY] = {"viscosity", 0, "MU", "liquid viscosity [Pa s]", NULL},
  [OPT_SPEED] = {"speed", 0, "V",
                 "sliding speed v_w of the substrate [m/s]", NULL},
  [OPT_TORQUE_SI] = {"torque-si", 0, "TAU",
                     "applied torque per unit length [N m/m]", "0"},
  [OPT_THICKNESS] = {"thickness", 0, "D",
                     "--substrate layer: its thickness D = d / a, in (0, "
                     "1e4]; physical units (thin, layer): d [m]", NULL},
  [OPT_SWEEP] = {"sweep", 0, "LO:HI:N",
                 "N log-spaced Lambda, with error bars, into --output",
                 NULL},
  [OPT_RESUME] = {"resume", 0, NULL,
                  "continue the interrupted --sweep of --output", NULL},
  [OPT_THREADS] = {"threads", 0, "K",
                   "--sweep: solve K Lambda at a time, 1 to 64 (default: "
                   "the cores online); the table is the same for every K",
                   NULL},
  [OPT_TABLE] = {"table", 0, "FILE",
                 "a --sweep file: the scan of --sliding, the data of "
                 "--torque-curves", NULL},
  [OPT_TORQUE_CURVES] = {"torque-curves", 0, "T1,T2,...",
                         "Omega-lambda curves at these torques (+-T: both "
                         "signs)", NULL},
  [OPT_CONSTANTS] = {"constants", 0, NULL,
                     "the theory's constants with error bars (both "
                     "substrates unless --substrate)", NULL},
  [OPT_CAVITATION] = {"cavitation", 0, "none|reynolds",
                      "outlet condition: none: full Sommerfeld (p may be "
                      "negative); reynolds: Swift-Stieber, p >= -P with a "
                      "rupture where p' = 0 (graded grid; a solve, "
                      "--convergence, --boundary-layer, --sweep, --sliding, "
                      "physical units; --torque-curves takes a table's "
                      "outlet, --constants computes its own)", "none"},
  [OPT_CAVITY_PRESSURE] = {"cavity-pressure", 0, "P",
                           "--cavitation reynolds: the bound p >= -P, P >= 0 "
                           "in units of p_max (ambient minus cavity "
                           "pressure)", "0"},
  [OPT_CAVITY_PRESSURE_SI] = {"cavity-pressure-si", 0, "PA",
                              "physical units, --cavitation reynolds: "
                              "ambient minus cavity pressure [Pa], >= 0",
                              "0"},
  [OPT_VERBOSE] = {"verbose", 'v', NULL,
                   "progress on stderr; twice: each Newton step", NULL},
  [OPT_HELP] = {"help", 'h', NULL, "print this help and exit", NULL},
  [OPT_BASE] = {"base", 0, "bonded|slip",
                "--substrate layer: bonded to its rigid base, or slipping "
                "on it", NULL},
  [OPT_LAYER_FAMILY] = {"layer-family", 0, "D1,D2,...",
                        "the layer's torque-free Omega/lambda, h_min, h0 and "
                        "c over --lambda-range at these D, with the "
                        "half-space and the coating as its limits, into "
                        "--output", NULL},
  [OPT_VERSION] = {"version", 'V', NULL, "print the version and exit", NULL},
};

/* getopt_long value of an option: its short form, or 256 + id. */
static int option_val(int id)
{
  return options[id].short_name ? options[id].short_name : 256 + id;
}

static int option_of_val(int val)
{
  for (int id = 0; id < OPT_COUNT; id++)
    if (option_val(id) == val)
      return id;
  return -1;
}

void cli_error(const char *fmt, ...)
{
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  /* An argument may hold a newline; the contract is one line. */
  for (char *c = line; *c; c++)
    if ((unsigned char)*c < 0x20 || *c == 0x7f)
      *c = ' ';
  fprintf(stderr, CLI_PROGRAM ": %s\n", line);
}

const char *cli_parse_double(const char *text, double *value)
{
  char *end;
  double v;
  if (text[0] == '\0')
    return "is empty, expected a number";
  if (isspace((unsigned char)text[0]))
    return "is not a number (leading white space)";
  errno = 0;
  v = strtod(text, &end);
  if (end == text || *end != '\0')
    return "is not a number";
  if (errno != ERANGE && !isfinite(v))
    return "is not a finite number";
  if (errno == ERANGE)
    return fabs(v) >= 1 ? "is out of range (overflow)"
                        : "is out of range (underflow)";
  *value = v;
  return NULL;
}

const char *cli_parse_size(const char *text, size_t *value)
{
  const char *digits = text[0] == '+' ? text + 1 : text;
  char *end;
  unsigned long long v;
  if (text[0] == '\0')
    return "is empty, expected a whole number";
  if (text[0] == '-')
    return "is negative";
  /* strtoull would skip white space and accept a sign: check by hand. */
  if (!isdigit((unsigned char)digits[0]))
    return "is not a whole number";
  errno = 0;
  v = strtoull(digits, &end, 10);
  if (*end != '\0')
    return "is not a whole number";
  if (errno == ERANGE || v > SIZE_MAX)
    return "is out of range";
  *value = (size_t)v;
  return NULL;
}

static int bad_value(int id, const char *arg, const char *why)
{
  cli_error("--%s: '%s' %s", options[id].name, arg, why);
  return -1;
}

static int set_real(int id, const char *arg, double *out)
{
  const char *why = cli_parse_double(arg, out);
  return why ? bad_value(id, arg, why) : 0;
}

static int set_lambda(const char *arg, cli_args *a)
{
  if (set_real(OPT_LAMBDA, arg, &a->Lambda))
    return -1;
  if (!(a->Lambda > 0))
    return bad_value(OPT_LAMBDA, arg, "must be > 0");
  if (a->Lambda > EHL_LAMBDA_MAX)
    return bad_value(OPT_LAMBDA, arg, "must be <= 1e12");
  return 0;
}

static int set_tol(const char *arg, cli_args *a)
{
  if (set_real(OPT_TOL, arg, &a->tol))
    return -1;
  if (!(a->tol > 0 && a->tol <= 0.1))
    return bad_value(OPT_TOL, arg, "must be in (0, 0.1]");
  /* A relative error below round-off cannot be asked for (FINUFFT). */
  if (a->tol < DBL_EPSILON)
    return bad_value(OPT_TOL, arg, "is below machine epsilon 2.2e-16");
  return 0;
}

static int set_n(const char *arg, cli_args *a)
{
  const char *why = cli_parse_size(arg, &a->n);
  if (why)
    return bad_value(OPT_N, arg, why);
  if (a->n != 0 && (a->n < CLI_N_MIN || a->n > CLI_N_MAX))
    return bad_value(OPT_N, arg,
                     "must be 0 (automatic) or between 32 and 16777216");
  return 0;
}

static int set_substrate(const char *arg, cli_args *a)
{
  if (strcmp(arg, "thick") == 0)
    a->substrate = EHL_THICK;
  else if (strcmp(arg, "thin") == 0)
    a->substrate = EHL_THIN;
  else if (strcmp(arg, "layer") == 0)
    a->substrate = EHL_LAYER;
  else
    return bad_value(OPT_SUBSTRATE, arg, "is not one of thick, thin, layer");
  return 0;
}

static int set_base(const char *arg, cli_args *a)
{
  if (strcmp(arg, "bonded") == 0)
    a->base = EHL_BASE_BONDED;
  else if (strcmp(arg, "slip") == 0)
    a->base = EHL_BASE_SLIP;
  else
    return bad_value(OPT_BASE, arg, "is not one of bonded, slip");
  return 0;
}

static int set_method(const char *arg, cli_args *a)
{
  if (strcmp(arg, "nk") == 0)
    a->method = EHL_NEWTON_KRYLOV;
  else if (strcmp(arg, "dense") == 0)
    a->method = EHL_DENSE;
  else
    return bad_value(OPT_METHOD, arg, "is not one of nk, dense");
  return 0;
}

static int set_grid(const char *arg, cli_args *a)
{
  if (strcmp(arg, "auto") == 0)
    a->grid = CLI_GRID_AUTO;
  else if (strcmp(arg, "uniform") == 0)
    a->grid = EHL_GRID_UNIFORM;
  else if (strcmp(arg, "clustered") == 0)
    a->grid = EHL_GRID_CLUSTERED;
  else if (strcmp(arg, "graded") == 0)
    a->grid = EHL_GRID_GRADED;
  else
    return bad_value(OPT_GRID, arg,
                     "is not one of auto, graded, uniform, clustered");
  return 0;
}

static int set_format(const char *arg, cli_args *a)
{
  if (strcmp(arg, "text") == 0)
    a->format = CLI_FORMAT_TEXT;
  else if (strcmp(arg, "json") == 0)
    a->format = CLI_FORMAT_JSON;
  else
    return bad_value(OPT_FORMAT, arg, "is not one of text, json");
  return 0;
}

static int set_profile(const char *arg, cli_args *a)
{
  if (arg[0] == '\0')
    return bad_value(OPT_PROFILE, arg, "is empty, expected a file name");
  a->profile = arg;
  return 0;
}

/* "LO:HI" or "LO:HI:N": 0 < LO < HI finite, 3 <= N <= 200 (default 8). */
static int set_lambda_range(const char *arg, cli_args *a)
{
  char buf[256], *colon, *second;
  size_t len = strlen(arg);
  if (len == 0 || len >= sizeof buf)
    return bad_value(OPT_LAMBDA_RANGE, arg, "is not of the form LO:HI[:N]");
  memcpy(buf, arg, len + 1);
  colon = strchr(buf, ':');
  if (!colon)
    return bad_value(OPT_LAMBDA_RANGE, arg, "is not of the form LO:HI[:N]");
  *colon = '\0';
  second = strchr(colon + 1, ':');
  if (second)
    *second = '\0';
  if (cli_parse_double(buf, &a->lambda_lo) ||
      cli_parse_double(colon + 1, &a->lambda_hi))
    return bad_value(OPT_LAMBDA_RANGE, arg, "does not hold two numbers LO:HI");
  if (!(a->lambda_lo > 0) || !(a->lambda_hi > a->lambda_lo))
    return bad_value(OPT_LAMBDA_RANGE, arg, "must have 0 < LO < HI");
  a->lambda_points = 8;
  a->lambda_points_given = second != NULL;
  if (second && (cli_parse_size(second + 1, &a->lambda_points) ||
                 a->lambda_points < 3 || a->lambda_points > 200))
    return bad_value(OPT_LAMBDA_RANGE, arg, "needs N from 3 to 200");
  return 0;
}

static int set_threads(const char *arg, cli_args *a)
{
  const char *why = cli_parse_size(arg, &a->threads);
  if (why)
    return bad_value(OPT_THREADS, arg, why);
  if (a->threads < 1 || a->threads > CLI_THREADS_MAX)
    return bad_value(OPT_THREADS, arg, "must be between 1 and 64");
  return 0;
}

static int set_levels(const char *arg, cli_args *a)
{
  size_t k;
  if (cli_parse_size(arg, &k) || k < 3 || k > 12)
    return bad_value(OPT_LEVELS, arg, "must be a whole number from 3 to 12");
  a->levels = (int)k;
  return 0;
}

static int set_output(const char *arg, cli_args *a)
{
  if (arg[0] == '\0')
    return bad_value(OPT_OUTPUT, arg, "is empty, expected a file name");
  a->output = arg;
  return 0;
}

/* A real number that must be > 0 (a length, a modulus, a viscosity). */
static int set_positive(int id, const char *arg, double *out)
{
  if (set_real(id, arg, out))
    return -1;
  if (!(*out > 0))
    return bad_value(id, arg, "must be > 0");
  return 0;
}

static int set_poisson(const char *arg, cli_args *a)
{
  if (set_real(OPT_POISSON, arg, &a->poisson))
    return -1;
  if (!(a->poisson > -1 && a->poisson <= 0.5))
    return bad_value(OPT_POISSON, arg, "must be in (-1, 1/2] (in [0, 1/2] for "
                     "--substrate layer)");
  return 0;
}

/* "LO:HI:N": 0 < LO < HI finite, 2 <= N <= 100000. */
static int set_sweep(const char *arg, cli_args *a)
{
  char buf[256], *c1, *c2;
  size_t len = strlen(arg);
  if (len == 0 || len >= sizeof buf)
    return bad_value(OPT_SWEEP, arg, "is not of the form LO:HI:N");
  memcpy(buf, arg, len + 1);
  c1 = strchr(buf, ':');
  c2 = c1 ? strchr(c1 + 1, ':') : NULL;
  if (!c1 || !c2)
    return bad_value(OPT_SWEEP, arg, "is not of the form LO:HI:N");
  *c1 = *c2 = '\0';
  if (cli_parse_double(buf, &a->sweep_lo) ||
      cli_parse_double(c1 + 1, &a->sweep_hi))
    return bad_value(OPT_SWEEP, arg, "does not hold two numbers LO:HI");
  if (!(a->sweep_lo > 0) || !(a->sweep_hi > a->sweep_lo))
    return bad_value(OPT_SWEEP, arg, "must have 0 < LO < HI");
  if (cli_parse_size(c2 + 1, &a->sweep_points) || a->sweep_points < 2 ||
      a->sweep_points > 100000)
    return bad_value(OPT_SWEEP, arg, "needs N from 2 to 100000");
  return 0;
}

/* "0,+-0.05,-0.1": finite numbers; "+-T" stands for T and -T. */
static int set_torque_curves(const char *arg, cli_args *a)
{
  char buf[1024], *tok, *save = NULL;
  size_t len = strlen(arg);
  a->curves = 0;
  if (len == 0 || len >= sizeof buf)
    return bad_value(OPT_TORQUE_CURVES, arg,
                     "is not a comma-separated list of torques");
  memcpy(buf, arg, len + 1);
  if (buf[0] == ',' || buf[len - 1] == ',' || strstr(buf, ",,"))
    return bad_value(OPT_TORQUE_CURVES, arg, "has an empty item");
  for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    int both = strncmp(tok, "+-", 2) == 0;
    double T;
    if (cli_parse_double(both ? tok + 2 : tok, &T))
      return bad_value(OPT_TORQUE_CURVES, arg,
                       "holds an item that is not a number");
    for (int k = 0; k < (both && T != 0 ? 2 : 1); k++) {
      if (a->curves >= CLI_MAX_CURVES)
        return bad_value(OPT_TORQUE_CURVES, arg, "has more than 32 torques");
      a->curve_T[a->curves++] = (k ? -T : T) + 0.0;
    }
  }
  return 0;
}

/* "0.01,0.1,1": thicknesses D in (0, 1e4], at most CLI_MAX_CURVES */
static int set_layer_family(const char *arg, cli_args *a)
{
  char buf[1024], *tok, *save = NULL;
  size_t len = strlen(arg);
  a->family_count = 0;
  if (len == 0 || len >= sizeof buf || arg[0] == ',' || arg[len - 1] == ',' ||
      strstr(arg, ",,"))
    return bad_value(OPT_LAYER_FAMILY, arg,
                     "is not a comma-separated list of thicknesses");
  memcpy(buf, arg, len + 1);
  for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    double D;
    if (cli_parse_double(tok, &D) || !(D > 0) || !(D <= 1e4))
      return bad_value(OPT_LAYER_FAMILY, arg,
                       "holds a thickness outside (0, 1e4]");
    if (a->family_count >= CLI_MAX_CURVES)
      return bad_value(OPT_LAYER_FAMILY, arg, "has more than 32 thicknesses");
    a->family_D[a->family_count++] = D;
  }
  return 0;
}

static int set_file(int id, const char *arg, const char **out)
{
  if (arg[0] == '\0')
    return bad_value(id, arg, "is empty, expected a file name");
  *out = arg;
  return 0;
}

static int set_cavitation(const char *arg, cli_args *a)
{
  if (strcmp(arg, "none") == 0)
    a->cavitation = EHL_CAVITATION_NONE;
  else if (strcmp(arg, "reynolds") == 0)
    a->cavitation = EHL_CAVITATION_REYNOLDS;
  else
    return bad_value(OPT_CAVITATION, arg, "is not one of none, reynolds");
  return 0;
}

static int set_cavity_pressure(const char *arg, cli_args *a)
{
  if (set_real(OPT_CAVITY_PRESSURE, arg, &a->cavity_pressure))
    return -1;
  if (!(a->cavity_pressure >= 0))
    return bad_value(OPT_CAVITY_PRESSURE, arg, "must be >= 0");
  if (a->cavity_pressure > EHL_CAVITY_PRESSURE_MAX)
    return bad_value(OPT_CAVITY_PRESSURE, arg, "must be <= 1e12");
  a->cavity_pressure += 0.0; /* -0 prints as 0 */
  return 0;
}

static int set_cavity_pressure_si(const char *arg, cli_args *a)
{
  if (set_real(OPT_CAVITY_PRESSURE_SI, arg, &a->cavity_pressure_si))
    return -1;
  if (!(a->cavity_pressure_si >= 0))
    return bad_value(OPT_CAVITY_PRESSURE_SI, arg, "must be >= 0");
  a->cavity_pressure_si += 0.0; /* -0 prints as 0 */
  return 0;
}

/* Apply one option with its argument (NULL for flags); 0 or -1. */
static int set_option(int id, const char *arg, cli_args *a)
{
  switch ((cli_option_id)id) {
  case OPT_LAMBDA: return set_lambda(arg, a);
  case OPT_TORQUE:
    if (set_real(OPT_TORQUE, arg, &a->T))
      return -1;
    if (fabs(a->T) > EHL_TORQUE_MAX)
      return bad_value(OPT_TORQUE, arg, "must be within [-1e6, 1e6]");
    a->T += 0.0;              /* -0 prints as 0 */
    return 0;
  case OPT_SUBSTRATE: return set_substrate(arg, a);
  case OPT_METHOD: return set_method(arg, a);
  case OPT_GRID: return set_grid(arg, a);
  case OPT_N: return set_n(arg, a);
  case OPT_TOL: return set_tol(arg, a);
  case OPT_FORMAT: return set_format(arg, a);
  case OPT_PROFILE: return set_profile(arg, a);
  case OPT_CONVERGENCE: a->mode = CLI_MODE_CONVERGENCE; return 0;
  case OPT_BOUNDARY_LAYER: a->mode = CLI_MODE_BOUNDARY_LAYER; return 0;
  case OPT_LAMBDA_RANGE: return set_lambda_range(arg, a);
  case OPT_LEVELS: return set_levels(arg, a);
  case OPT_OUTPUT: return set_output(arg, a);
  case OPT_SLIDING:
    if (set_real(OPT_SLIDING, arg, &a->lambda_s))
      return -1;
    a->lambda_s += 0.0;
    return 0;
  case OPT_RADIUS: return set_positive(OPT_RADIUS, arg, &a->radius);
  case OPT_LOAD: return set_positive(OPT_LOAD, arg, &a->load);
  case OPT_SHEAR_MODULUS:
    return set_positive(OPT_SHEAR_MODULUS, arg, &a->shear_modulus);
  case OPT_YOUNGS_MODULUS:
    return set_positive(OPT_YOUNGS_MODULUS, arg, &a->youngs_modulus);
  case OPT_POISSON: return set_poisson(arg, a);
  case OPT_VISCOSITY: return set_positive(OPT_VISCOSITY, arg, &a->viscosity);
  case OPT_SPEED:
    if (set_real(OPT_SPEED, arg, &a->speed))
      return -1;
    a->speed += 0.0;
    return 0;
  case OPT_TORQUE_SI:
    if (set_real(OPT_TORQUE_SI, arg, &a->torque_si))
      return -1;
    a->torque_si += 0.0;
    return 0;
  case OPT_THICKNESS: return set_positive(OPT_THICKNESS, arg, &a->thickness);
  case OPT_BASE: return set_base(arg, a);
  case OPT_LAYER_FAMILY: return set_layer_family(arg, a);
  case OPT_SWEEP: return set_sweep(arg, a);
  case OPT_RESUME: a->resume = 1; return 0;
  case OPT_THREADS: return set_threads(arg, a);
  case OPT_TABLE: return set_file(OPT_TABLE, arg, &a->table);
  case OPT_TORQUE_CURVES: return set_torque_curves(arg, a);
  case OPT_CONSTANTS: a->mode = CLI_MODE_CONSTANTS; return 0;
  case OPT_CAVITATION: return set_cavitation(arg, a);
  case OPT_CAVITY_PRESSURE: return set_cavity_pressure(arg, a);
  case OPT_CAVITY_PRESSURE_SI: return set_cavity_pressure_si(arg, a);
  case OPT_VERBOSE: a->verbose++; return 0;
  case OPT_HELP: a->help = 1; return 0;
  case OPT_VERSION: a->version = 1; return 0;
  case OPT_COUNT: break;
  }
  return -1;
}

static void set_defaults(cli_args *a)
{
  memset(a, 0, sizeof *a);
  a->Lambda = NAN;            /* required: no default */
  for (int id = 0; id < OPT_COUNT; id++)
    if (options[id].def && set_option(id, options[id].def, a) != 0)
      abort();                /* a bad default in the table is a bug */
}

/* getopt_long's tables, generated from options[]. */
static void build_getopt(struct option *longopts, char *shortopts)
{
  char *s = shortopts;
  *s++ = ':';                 /* report a missing argument as ':' */
  for (int id = 0; id < OPT_COUNT; id++) {
    longopts[id].name = options[id].name;
    longopts[id].has_arg = options[id].arg ? required_argument : no_argument;
    longopts[id].flag = NULL;
    longopts[id].val = option_val(id);
    if (options[id].short_name) {
      *s++ = options[id].short_name;
      if (options[id].arg)
        *s++ = ':';
    }
  }
  memset(&longopts[OPT_COUNT], 0, sizeof longopts[OPT_COUNT]);
  *s = '\0';
}

/* getopt_long accepts unambiguous abbreviations (--lam).  Scripts that
 * rely on them break when an option is added, so insist on the full name.
 * The option's own word is argv[optind - 1], or argv[optind - 2] when its
 * argument was the next word. */
static int check_spelling(int id, char **argv)
{
  const char *word = argv[optind - 1];
  size_t len;
  if (optarg && optarg == word)
    word = argv[optind - 2];
  if (strncmp(word, "--", 2) != 0)
    return 0;                 /* the short form */
  word += 2;
  len = strcspn(word, "=");
  if (len == strlen(options[id].name) &&
      strncmp(word, options[id].name, len) == 0)
    return 0;
  cli_error("option '--%.*s' must be spelled out as '--%s'", (int)len, word,
            options[id].name);
  return -1;
}

/* "--t" is a prefix of --torque and --tol: list them.  Returns 0 if the
 * word is not ambiguous. */
static int report_ambiguous(const char *word)
{
  char names[256] = "";
  size_t len, used = 0;
  int matches = 0;
  if (strncmp(word, "--", 2) != 0)
    return 0;
  len = strcspn(word + 2, "=");
  for (int id = 0; id < OPT_COUNT; id++)
    if (strncmp(word + 2, options[id].name, len) == 0 && used < sizeof names) {
      used += (size_t)snprintf(names + used, sizeof names - used, " --%s",
                               options[id].name);
      matches++;
    }
  if (matches < 2)
    return 0;
  cli_error("option '%.*s' is ambiguous; spell out one of%s", (int)len + 2,
            word, names);
  return 1;
}

/* getopt_long returned '?' or ':'; say why in one line. */
static void report_getopt_error(int c, char **argv)
{
  int id = option_of_val(optopt);
  const char *word = argv[optind - 1];
  if (c == ':' && id >= 0)
    cli_error("option '--%s' requires an argument %s", options[id].name,
              options[id].arg);
  else if (id >= 0)           /* --help=x: a flag given a value */
    cli_error("option '--%s' does not take an argument", options[id].name);
  else if (optopt)
    cli_error("unrecognized option '-%c'", optopt);
  else if (!report_ambiguous(word))
    cli_error("unrecognized option '%s'", word);
}

/* ---- which options go with which mode ---------------------------------
 *
 * One table (issue 16): the options each mode takes, the ones it cannot do
 * without, and the options that need another.  An option outside its
 * mode's set is refused with the modes it goes with; what a set cannot say
 * (the physical units' moduli and coating, --tol against a fixed --n) is
 * in check_si and check_grid below. */
#define B(o) (1ULL << (o))
#define COMMON                                                               \
  (B(OPT_SUBSTRATE) | B(OPT_METHOD) | B(OPT_GRID) | B(OPT_N) | B(OPT_TOL) |  \
   B(OPT_FORMAT) | B(OPT_VERBOSE) | B(OPT_HELP) | B(OPT_VERSION))
#define SI_OPTIONS                                                           \
  (B(OPT_RADIUS) | B(OPT_LOAD) | B(OPT_SHEAR_MODULUS) |                      \
   B(OPT_YOUNGS_MODULUS) | B(OPT_POISSON) | B(OPT_VISCOSITY) |               \
   B(OPT_SPEED) | B(OPT_TORQUE_SI) | B(OPT_THICKNESS) |                    \
   B(OPT_CAVITY_PRESSURE_SI))
/* the layer's parameters (check_layer: with --substrate layer alone) */
#define LAYER_OPTIONS (B(OPT_THICKNESS) | B(OPT_POISSON) | B(OPT_BASE))

/* cavitation: every mode that solves, on the graded grid (its solve is
 * verified there; fill_options picks it for auto, check_grid refuses
 * another); a sweep's file records the outlet and the rupture
 * (cli_sweepfile.c), and the --table readers take the outlet from it
 * (--torque-curves) or check it against the command line's (--sliding,
 * physical units).  Physical units take P in Pa (--cavity-pressure-si). */
#define CAVITATION (B(OPT_CAVITATION) | B(OPT_CAVITY_PRESSURE))

typedef struct {
  cli_mode mode;
  const char *name;         /* in messages                              */
  unsigned long long takes; /* the options it accepts                   */
  int needs[6];             /* the ones it cannot do without; -1 ends   */
  const char *why;          /* said when one of them is missing         */
} mode_rule;

static const mode_rule modes[] = {
    {CLI_MODE_SOLVE, "a single solve",
     COMMON | LAYER_OPTIONS | B(OPT_LAMBDA) | B(OPT_TORQUE) | B(OPT_PROFILE) |
         CAVITATION,
     {OPT_LAMBDA, -1}, NULL},
    {CLI_MODE_CONVERGENCE, "--convergence",
     COMMON | LAYER_OPTIONS | B(OPT_CONVERGENCE) | B(OPT_LAMBDA) |
         B(OPT_TORQUE) | B(OPT_LEVELS) | B(OPT_OUTPUT) | CAVITATION,
     {OPT_LAMBDA, -1}, NULL},
    {CLI_MODE_BOUNDARY_LAYER, "--boundary-layer",
     COMMON | B(OPT_BOUNDARY_LAYER) | B(OPT_LAMBDA_RANGE) | B(OPT_TORQUE) |
         B(OPT_OUTPUT) | CAVITATION,
     {OPT_LAMBDA_RANGE, -1}, NULL},
    {CLI_MODE_SLIDING, "--sliding",
     COMMON | LAYER_OPTIONS | B(OPT_SLIDING) | B(OPT_TORQUE) |
         B(OPT_LAMBDA_RANGE) | B(OPT_TABLE) | CAVITATION,
     {-1}, NULL},
    {CLI_MODE_SI, "physical units",
     COMMON | SI_OPTIONS | B(OPT_LAMBDA_RANGE) | B(OPT_TABLE) |
         B(OPT_CAVITATION),
     {OPT_RADIUS, OPT_LOAD, OPT_POISSON, OPT_VISCOSITY, OPT_SPEED, -1}, NULL},
    {CLI_MODE_SWEEP, "--sweep",
     COMMON | LAYER_OPTIONS | B(OPT_SWEEP) | B(OPT_OUTPUT) | B(OPT_RESUME) |
         B(OPT_THREADS) | B(OPT_TORQUE_CURVES) | CAVITATION,
     {OPT_OUTPUT, -1}, "the table is written row by row"},
    {CLI_MODE_CURVES, "--torque-curves",
     COMMON | B(OPT_TORQUE_CURVES) | B(OPT_TABLE), {OPT_TABLE, -1},
     "a sweep file; or compute one with --sweep LO:HI:N --output FILE"},
    {CLI_MODE_LAYER_FAMILY, "--layer-family",
     B(OPT_LAYER_FAMILY) | B(OPT_LAMBDA_RANGE) | B(OPT_OUTPUT) |
         B(OPT_POISSON) | B(OPT_BASE) | B(OPT_THREADS) | B(OPT_SUBSTRATE) |
         B(OPT_TOL) | B(OPT_FORMAT) | B(OPT_VERBOSE) | B(OPT_HELP) |
         B(OPT_VERSION),
     {OPT_LAMBDA_RANGE, OPT_OUTPUT, -1}, "the table is written to a file"},
    {CLI_MODE_CONSTANTS, "--constants",
     B(OPT_CONSTANTS) | B(OPT_SUBSTRATE) | B(OPT_FORMAT) | B(OPT_TOL) |
         B(OPT_METHOD) | B(OPT_VERBOSE) | B(OPT_HELP) | B(OPT_VERSION),
     {-1}, NULL},
};
#define N_MODES (sizeof modes / sizeof modes[0])

/* options that need another, whatever the mode */
static const struct {
  int option, needs;
} needs_other[] = {{OPT_RESUME, OPT_OUTPUT}};

/* what to use instead, where an option is refused in a mode */
static const struct {
  int option;
  cli_mode mode;
  const char *instead;
} instead[] = {
    {OPT_TORQUE, CLI_MODE_SI, "use --torque-si"},
    {OPT_CAVITY_PRESSURE, CLI_MODE_SI, "use --cavity-pressure-si [Pa]"},
    {OPT_CAVITATION, CLI_MODE_CURVES, "the curves take the table's outlet"},
    {OPT_CAVITY_PRESSURE, CLI_MODE_CURVES,
     "the curves take the table's outlet"},
    {OPT_TORQUE, CLI_MODE_SWEEP, "use --torque-curves"},
    {OPT_TORQUE, CLI_MODE_CURVES, "use --torque-curves"},
    {OPT_LAMBDA, CLI_MODE_SLIDING, "Lambda is found, not given"},
    {OPT_LAMBDA, CLI_MODE_SI, "Lambda is found, not given"},
    {OPT_LAMBDA, CLI_MODE_BOUNDARY_LAYER, "use --lambda-range"},
    {OPT_PROFILE, CLI_MODE_CONVERGENCE, "a study writes --output"},
    {OPT_PROFILE, CLI_MODE_BOUNDARY_LAYER, "a study writes --output"},
    {OPT_OUTPUT, CLI_MODE_SOLVE, "a single solve writes --profile"},
    {OPT_TABLE, CLI_MODE_SWEEP, "a sweep writes --output"},
};

static const mode_rule *rule_of(cli_mode m)
{
  for (size_t k = 0; k < N_MODES; k++)
    if (modes[k].mode == m)
      return &modes[k];
  return &modes[0];
}

/* The mode the command line asks for (a->mode), from the options that
 * choose one; -1 after an error if it asks for two. */
static int select_mode(cli_args *a, const int *count)
{
  static const struct {
    int option;
    cli_mode mode;
  } chooser[] = {
      {OPT_CONSTANTS, CLI_MODE_CONSTANTS},
      {OPT_CONVERGENCE, CLI_MODE_CONVERGENCE},
      {OPT_BOUNDARY_LAYER, CLI_MODE_BOUNDARY_LAYER},
      {OPT_SLIDING, CLI_MODE_SLIDING},
      {OPT_SWEEP, CLI_MODE_SWEEP},
      {OPT_LAYER_FAMILY, CLI_MODE_LAYER_FAMILY},
  };
  int chosen = -1, si = -1;
  /* the layer's --thickness D and --poisson are its parameters, not
   * physical units (which the other SI options select) */
  unsigned long long si_options =
      a->substrate == EHL_LAYER || count[OPT_LAYER_FAMILY]
          ? SI_OPTIONS & ~LAYER_OPTIONS
          : SI_OPTIONS;
  for (int id = 0; id < OPT_COUNT && si < 0; id++)
    if (count[id] && (si_options & B(id)))
      si = id;
  a->mode = CLI_MODE_SOLVE;
  for (size_t k = 0; k < sizeof chooser / sizeof chooser[0]; k++) {
    if (!count[chooser[k].option])
      continue;
    if (chosen >= 0) {
      cli_error("--%s conflicts with --%s: one mode at a time",
                options[chooser[k].option].name, options[chosen].name);
      return -1;
    }
    chosen = chooser[k].option;
    a->mode = chooser[k].mode;
  }
  if (si >= 0) {
    if (chosen >= 0) {
      cli_error("--%s (physical units) conflicts with --%s: one mode at a "
                "time", options[si].name, options[chosen].name);
      return -1;
    }
    a->mode = CLI_MODE_SI;
  } else if (chosen < 0 && count[OPT_TORQUE_CURVES]) {
    a->mode = CLI_MODE_CURVES;
  }
  return 0;
}

/* The modes that take option id, as "--sweep or --sliding" into buf; their
 * number */
static size_t modes_taking(int id, char *buf, size_t len)
{
  size_t used = 0, found = 0, total = 0;
  for (size_t k = 0; k < N_MODES; k++)
    total += (modes[k].takes & B(id)) != 0;
  buf[0] = '\0';
  for (size_t k = 0; k < N_MODES && used < len; k++) {
    if (!(modes[k].takes & B(id)))
      continue;
    found++;
    used += (size_t)snprintf(buf + used, len - used, "%s%s",
                             found == 1       ? ""
                             : found == total ? " or "
                                              : ", ",
                             modes[k].name);
  }
  return total;
}

/* Every option given is one the mode takes, and every one it needs is
 * there (0, or -1 after an error). */
static int check_mode_options(const cli_args *a, const int *count)
{
  const mode_rule *r = rule_of(a->mode);
  for (int id = 0; id < OPT_COUNT; id++) {
    char with[160];
    const char *hint = NULL;
    if (!count[id] || (r->takes & B(id)))
      continue;
    for (size_t k = 0; k < sizeof instead / sizeof instead[0]; k++)
      if (instead[k].option == id && instead[k].mode == a->mode)
        hint = instead[k].instead;
    if (modes_taking(id, with, sizeof with) == N_MODES - 1)
      cli_error("--%s conflicts with %s%s%s%s", options[id].name, r->name,
                hint ? " (" : "", hint ? hint : "", hint ? ")" : "");
    else
      cli_error("--%s goes with %s, not with %s%s%s%s", options[id].name,
                with, r->name, hint ? " (" : "", hint ? hint : "",
                hint ? ")" : "");
    return -1;
  }
  for (size_t k = 0; k < sizeof needs_other / sizeof needs_other[0]; k++)
    if (count[needs_other[k].option] && !count[needs_other[k].needs]) {
      cli_error("--%s needs --%s %s", options[needs_other[k].option].name,
                options[needs_other[k].needs].name,
                options[needs_other[k].needs].arg);
      return -1;
    }
  for (int k = 0; r->needs[k] >= 0; k++)
    if (!count[r->needs[k]]) {
      if (r->mode == CLI_MODE_SOLVE) /* the plain command's one need */
        cli_error("missing required option --%s %s",
                  options[r->needs[k]].name, options[r->needs[k]].arg);
      else
        cli_error("%s needs --%s %s%s%s%s", r->name,
                  options[r->needs[k]].name, options[r->needs[k]].arg,
                  r->why ? " (" : "", r->why ? r->why : "",
                  r->why ? ")" : "");
      return -1;
    }
  return 0;
}

/* The physical units: one of the two moduli (G from E if E is given), and
 * the coating's thickness exactly when the substrate is the coating. */
static int check_si(cli_args *a, const int *count)
{
  if (count[OPT_SHEAR_MODULUS] && count[OPT_YOUNGS_MODULUS]) {
    cli_error("--shear-modulus conflicts with --youngs-modulus: give one");
    return -1;
  }
  if (!count[OPT_SHEAR_MODULUS] && !count[OPT_YOUNGS_MODULUS]) {
    cli_error("physical units: missing --shear-modulus G (or "
              "--youngs-modulus E)");
    return -1;
  }
  if (count[OPT_YOUNGS_MODULUS]) {
    a->shear_modulus = a->youngs_modulus / (2 * (1 + a->poisson));
    if (!(a->shear_modulus > 0) || !isfinite(a->shear_modulus)) {
      cli_error("--youngs-modulus: E / (2 (1 + nu)) is not a usable "
                "shear modulus");
      return -1;
    }
  }
  if (a->substrate == EHL_THIN) {
    if (!count[OPT_THICKNESS]) {
      cli_error("physical units: --substrate thin needs --thickness D");
      return -1;
    }
    if (a->poisson == 0.5) {
      cli_error("--poisson 0.5 (incompressible) has no Winkler response: "
                "--substrate thin needs nu < 1/2");
      return -1;
    }
  } else if (a->substrate == EHL_LAYER) {
    if (!count[OPT_THICKNESS]) {
      cli_error("physical units: --substrate layer needs --thickness D "
                "(the layer's thickness d, m)");
      return -1;
    }
    if (!(a->poisson >= 0)) {
      cli_error("--poisson: %g must be in [0, 1/2] for the layer",
                a->poisson);
      return -1;
    }
  } else if (count[OPT_THICKNESS]) {
    cli_error("--thickness goes with --substrate thin (the thick "
              "substrate is a half-space)");
    return -1;
  }
  return 0;
}

/* The layer: its thickness given, its Poisson ratio in [0, 1/2], the
 * graded grid; its parameters with --substrate layer alone. */
static int check_layer(cli_args *a, const int *count)
{
  if (a->mode == CLI_MODE_SI)
    return 0; /* check_si */
  if (a->mode == CLI_MODE_LAYER_FAMILY) { /* the layer by definition */
    if (count[OPT_SUBSTRATE] && a->substrate != EHL_LAYER) {
      cli_error("--layer-family: the substrate is the layer (--substrate "
                "%s conflicts)", a->substrate == EHL_THIN ? "thin" : "thick");
      return -1;
    }
    a->substrate = EHL_LAYER;
    if (!count[OPT_POISSON])
      a->poisson = 0.5;
    else if (!(a->poisson >= 0)) {
      cli_error("--poisson: %g must be in [0, 1/2] for the layer",
                a->poisson);
      return -1;
    }
    return 0;
  }
  if (a->substrate != EHL_LAYER) {
    for (int id = 0; id < OPT_COUNT; id++)
      if ((LAYER_OPTIONS & B(id)) && count[id]) {
        cli_error("--%s goes with --substrate layer", options[id].name);
        return -1;
      }
    return 0;
  }
  if (a->mode == CLI_MODE_CURVES)
    return 0; /* the table holds the layer's D and nu */
  if (a->mode != CLI_MODE_SOLVE && a->mode != CLI_MODE_CONVERGENCE &&
      a->mode != CLI_MODE_SWEEP && a->mode != CLI_MODE_SLIDING) {
    for (size_t m = 0; m < N_MODES; m++)
      if (modes[m].mode == a->mode)
        cli_error("--substrate layer: not with %s yet (a single solve, "
                  "--convergence, --sweep, --sliding, --torque-curves and "
                  "physical units take it)", modes[m].name);
    return -1;
  }
  if (!count[OPT_THICKNESS]) {
    cli_error("--substrate layer needs --thickness D (d / a, the layer's "
              "thickness over the half-space contact's half-width)");
    return -1;
  }
  if (!(a->thickness <= 1e4)) {
    cli_error("--thickness: %g must be at most 1e4 (a thicker layer is the "
              "half-space: --substrate thick)", a->thickness);
    return -1;
  }
  if (!count[OPT_POISSON])
    a->poisson = 0.5;
  else if (!(a->poisson >= 0)) {
    cli_error("--poisson: %g must be in [0, 1/2] for the layer", a->poisson);
    return -1;
  }
  return 0;
}

/* A fixed grid: no error target, and no grid for a study that chooses its
 * own. */
static int check_grid(const cli_args *a, const int *count)
{
  if (count[OPT_N] && a->n != 0 && a->mode == CLI_MODE_BOUNDARY_LAYER) {
    cli_error("--n conflicts with --boundary-layer: each Lambda chooses its "
              "grid from --tol");
    return -1;
  }
  if (a->cavitation != EHL_CAVITATION_NONE && a->grid != CLI_GRID_AUTO &&
      a->grid != EHL_GRID_GRADED) {
    cli_error("--cavitation reynolds needs --grid graded (or auto): its "
              "solve is made correct on the graded grid only");
    return -1;
  }
  if (count[OPT_CAVITY_PRESSURE] && a->cavitation == EHL_CAVITATION_NONE) {
    cli_error("--cavity-pressure needs --cavitation reynolds");
    return -1;
  }
  if (count[OPT_CAVITY_PRESSURE_SI] &&
      a->cavitation == EHL_CAVITATION_NONE) {
    cli_error("--cavity-pressure-si needs --cavitation reynolds");
    return -1;
  }
  if (count[OPT_TOL] && a->n != 0) {
    cli_error("--tol conflicts with --n %zu: a fixed grid has no error "
              "target (use --n 0 or drop --tol)", a->n);
    return -1;
  }
  return 0;
}

/* Checks that need the whole command line (0, or -1 after an error). */
static int check_combination(cli_args *a, const int *count)
{
  if (select_mode(a, count) != 0 || check_mode_options(a, count) != 0 ||
      (a->mode == CLI_MODE_SI && check_si(a, count) != 0) ||
      check_layer(a, count) != 0 || check_grid(a, count) != 0)
    return -1;
  if (a->mode == CLI_MODE_CONSTANTS)
    a->substrate_given = count[OPT_SUBSTRATE] > 0;
  return 0;
}

cli_parse_status cli_parse(int argc, char **argv, cli_args *args)
{
  struct option longopts[OPT_COUNT + 1];
  char shortopts[3 * OPT_COUNT + 2];
  int count[OPT_COUNT] = {0};
  int c, longindex;

  set_defaults(args);
  build_getopt(longopts, shortopts);
  opterr = 0;                 /* our messages, not getopt's */
  optind = 0;                 /* 0: full reset in glibc and musl (fuzzing) */
  while (longindex = -1,
         (c = getopt_long(argc, argv, shortopts, longopts, &longindex)) != -1) {
    int id = option_of_val(c);
    if (c == '?' || c == ':' || id < 0) {
      report_getopt_error(c, argv);
      return CLI_PARSE_ERROR;
    }
    if (longindex >= 0 && check_spelling(id, argv) != 0)
      return CLI_PARSE_ERROR;
    /* A repeated value is most likely a script bug: refuse, do not pick. */
    if (++count[id] > 1 && options[id].arg) {
      cli_error("option '--%s' given more than once", options[id].name);
      return CLI_PARSE_ERROR;
    }
    if (set_option(id, optarg, args) != 0)
      return CLI_PARSE_ERROR;
    /* As in GNU tools, --help and --version act when they are read. */
    if (args->help)
      return CLI_PARSE_HELP;
    if (args->version)
      return CLI_PARSE_VERSION;
  }
  if (optind < argc) {
    cli_error("unexpected argument '%s' (options take the form --name "
              "value)", argv[optind]);
    return CLI_PARSE_ERROR;
  }
  return check_combination(args, count) ? CLI_PARSE_ERROR : CLI_PARSE_RUN;
}

void cli_print_help(FILE *out)
{
  fputs("Usage: " CLI_PROGRAM " --lambda L [OPTION]...\n"
        "       " CLI_PROGRAM " --convergence --lambda L [--levels K]\n"
        "       " CLI_PROGRAM " --boundary-layer --lambda-range LO:HI[:N]\n"
        "       " CLI_PROGRAM " --sliding LAMBDA_S [--torque T]\n"
        "       " CLI_PROGRAM " --radius R --load L --shear-modulus G "
        "--poisson NU\n"
        "                    --viscosity MU --speed V [--torque-si TAU]\n"
        "       " CLI_PROGRAM " --sweep LO:HI:N --output FILE [--resume]\n"
        "       " CLI_PROGRAM " --torque-curves T1,... --table FILE\n"
        "       " CLI_PROGRAM " --constants [--substrate S] [--format F]\n"
        "Soft elastohydrodynamic lubrication of a rigid cylinder sliding and\n"
        "spinning near an elastic substrate: solve at one entrainment speed\n"
        "Lambda and print c, A, B, E, h_min, h(0), p_max, Omega, lambda and\n"
        "D,"
        " each with an error estimate from grid refinement.\n\nOptions:\n",
        out);
  for (int id = 0; id < OPT_COUNT; id++) {
    const cli_option *o = &options[id];
    char left[64];
    int len = snprintf(left, sizeof left, "  %c%c%s--%s%s%s",
                       o->short_name ? '-' : ' ',
                       o->short_name ? o->short_name : ' ',
                       o->short_name ? ", " : "  ", o->name,
                       o->arg ? "=" : "", o->arg ? o->arg : "");
    fprintf(out, "%s%*s%s", left, len < 30 ? 30 - len : 1, "", o->help);
    if (o->def)
      fprintf(out, " (default %s)", o->def);
    fputc('\n', out);
  }
  fputs("\nExit status: 0 success, 2 bad command line or --profile path,\n"
        "3 the solve did not converge or missed --tol (output still "
        "printed),\n4 other error, 130 interrupted (SIGINT; the shell's "
        "128 + signal:\nnothing half-written is left).\nSee " CLI_PROGRAM
        "(1) for the output keys and the error estimates.\n", out);
}
