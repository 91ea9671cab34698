/* cli_options.h -- the command line of ehl-spectral.
 *
 * One table (cli_options.c) holds every option: long name, short form,
 * argument name, help text and default.  getopt_long's tables and the
 * --help text are both generated from it, and tests/cli-bad-input.sh checks
 * that the man page lists every option it prints.
 *
 * Every usage error is one line on stderr, "ehl-spectral: <what is wrong>",
 * naming the option, and exit status CLI_EXIT_USAGE. */
#ifndef EHL_CLI_OPTIONS_H
#define EHL_CLI_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

#include "ehl.h"

#define CLI_PROGRAM "ehl-spectral"

/** Exit statuses (the contract of issues 2 and 7, and the man page). */
enum {
  CLI_EXIT_OK = 0,
  CLI_EXIT_USAGE = 2,     /**< bad command line or unusable --profile path */
  CLI_EXIT_NOCONV = 3,    /**< the solve ran but did not converge          */
  CLI_EXIT_RUNTIME = 4    /**< other runtime failure (I/O, memory, ...)    */
};

/** Grid sizes accepted by --n (0 means automatic). */
#define CLI_N_MIN ((size_t)32)
#define CLI_N_MAX ((size_t)1 << 24)
#define CLI_THREADS_MAX 64

typedef enum { CLI_FORMAT_TEXT, CLI_FORMAT_JSON } cli_format;

/** What to run. */
typedef enum {
  CLI_MODE_SOLVE,          /**< one Lambda (default)                      */
  CLI_MODE_CONVERGENCE,    /**< --convergence: grid-refinement table      */
  CLI_MODE_BOUNDARY_LAYER, /**< --boundary-layer: scaling study and fits  */
  CLI_MODE_SLIDING,        /**< --sliding: every state at lambda and T    */
  CLI_MODE_SI,             /**< --radius ... --speed: physical units      */
  CLI_MODE_SWEEP,          /**< --sweep: a table of log-spaced Lambda     */
  CLI_MODE_CURVES,         /**< --torque-curves --table: curves only      */
  CLI_MODE_CONSTANTS,      /**< --constants: the theory's constants       */
  CLI_MODE_LAYER_FAMILY    /**< --layer-family: the layer between limits  */
} cli_mode;

/** Most torques in --torque-curves. */
#define CLI_MAX_CURVES 32

/** What the command line asked for. */
/* --grid auto: clustered where one grid serves one Lambda. */
#define CLI_GRID_AUTO (-1)

typedef struct {
  double Lambda;           /**< --lambda, required                        */
  double T;                /**< --torque, default 0                       */
  ehl_substrate substrate; /**< --substrate, default EHL_THICK            */
  ehl_method method;       /**< --method, default EHL_NEWTON_KRYLOV       */
  int grid;                /**< --grid: an ehl_grid, or CLI_GRID_AUTO     */
  size_t n;                /**< --n, 0 = automatic                        */
  double tol;              /**< --tol, default 1e-6                       */
  cli_format format;       /**< --format, default text                    */
  const char *profile;     /**< --profile FILE (points into argv) or NULL */
  cli_mode mode;           /**< --convergence / --boundary-layer          */
  double lambda_lo, lambda_hi; /**< --lambda-range LO:HI                  */
  size_t lambda_points;    /**< --lambda-range :N, default 8              */
  int levels;              /**< --levels, default 5                       */
  const char *output;      /**< --output FILE (a study's CSV) or NULL     */
  int lambda_points_given; /**< --lambda-range had its :N                */
  double lambda_s;         /**< --sliding                                 */
  double radius, load;     /**< --radius [m], --load [N/m]                */
  double shear_modulus;    /**< --shear-modulus [Pa], or from E and nu    */
  double youngs_modulus;   /**< --youngs-modulus [Pa]                     */
  double poisson;          /**< --poisson                                 */
  double viscosity;        /**< --viscosity [Pa s]                        */
  double speed;            /**< --speed: sliding speed v_w [m/s]          */
  double torque_si;        /**< --torque-si [N m / m], default 0          */
  ehl_cavitation cavitation; /**< --cavitation, default none               */
  double cavity_pressure;  /**< --cavity-pressure P, default 0            */
  double cavity_pressure_si; /**< --cavity-pressure-si [Pa], default 0    */
  double thickness;        /**< --thickness [m] (thin coating)            */
  double sweep_lo, sweep_hi; /**< --sweep LO:HI:N                         */
  size_t sweep_points;
  int resume;              /**< --resume                                  */
  size_t threads;          /**< --threads (0: the cores online)           */
  const char *table;       /**< --table FILE (a --sweep file) or NULL     */
  double curve_T[CLI_MAX_CURVES]; /**< --torque-curves                    */
  double family_D[CLI_MAX_CURVES]; /**< --layer-family D1,D2,...          */
  size_t family_count;     /**< number of thicknesses in family_D         */
  size_t curves;           /**< number of torques in curve_T              */
  int verbose;             /**< number of --verbose flags                 */
  int help, version;       /**< --help / --version seen                   */
  int substrate_given;     /**< --substrate was on the command line       */
  ehl_layer_base base;     /**< --base (--substrate layer)                */
} cli_args;

/** Outcome of cli_parse(). */
typedef enum {
  CLI_PARSE_RUN,           /**< solve with *args                          */
  CLI_PARSE_HELP,          /**< print cli_print_help() and exit 0         */
  CLI_PARSE_VERSION,       /**< print the version and exit 0              */
  CLI_PARSE_ERROR          /**< message printed on stderr; exit 2         */
} cli_parse_status;

/** @brief Parse argv into *args (defaults first).  On error prints one line
 * on stderr.  Uses getopt_long, so it may permute argv. */
cli_parse_status cli_parse(int argc, char **argv, cli_args *args);

/** @brief The --help text, generated from the option table. */
void cli_print_help(FILE *out);

/** @brief Print "ehl-spectral: <fmt...>" and a newline on stderr, as one
 * line (newlines in the arguments are replaced by spaces). */
void cli_error(const char *fmt, ...)
#ifdef __GNUC__
  __attribute__((format(printf, 1, 2)))
#endif
  ;

/** @brief Strict real number: the whole string, finite, no overflow or
 * underflow.  Returns NULL on success, else why not ("is not a number"). */
const char *cli_parse_double(const char *text, double *value);

/** @brief Strict decimal integer in [0, SIZE_MAX]: digits only, an optional
 * leading '+'.  Returns NULL on success, else why not. */
const char *cli_parse_size(const char *text, size_t *value);

#endif /* EHL_CLI_OPTIONS_H */
