/* ehl-spectral.c -- the command-line front end of libehl.
 *
 * Parse (cli_options.c), solve with ehl_compute(), print (cli_output.c).
 * Exit status: 0 success, 2 bad input, 3 no convergence (output still
 * printed, "converged": false), 4 any other runtime failure. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "ehl.h"
#include "cli_options.h"
#include "cli_output.h"
#include "cli_study.h"
#include "cli_coupling.h"
#include "cli_layer.h"
#include "cli_curves.h"
#include "cli_constants.h"
#include "blas_threads.h"

/* Exit status for a status code of ehl_compute(). */
static int exit_status(int status)
{
  switch (status) {
  case EHL_SUCCESS:
    return CLI_EXIT_OK;
  case EHL_EINVAL:            /* the library refused an argument */
    return CLI_EXIT_USAGE;
  case EHL_ENOCONV:
  case EHL_ELINSOLVE:
  case EHL_ERESIDUAL:
  case EHL_EACCURACY:
    return CLI_EXIT_NOCONV;
  default:                    /* ENOMEM, EIO, EEXTERNAL, unknown */
    return CLI_EXIT_RUNTIME;
  }
}

static void report_failure(int status, const ehl_result *r)
{
  if (r->message[0])
    cli_error("%s: %s", ehl_strerror(status), r->message);
  else
    cli_error("%s", ehl_strerror(status));
}

static void fill_options(const cli_args *a, ehl_options *o)
{
  ehl_options_default(o);
  o->problem.substrate = a->substrate;
  if (a->substrate == EHL_LAYER || a->mode == CLI_MODE_LAYER_FAMILY) {
    /* D = d / a: check_layer (a family's D per row) */
    o->problem.thickness = a->thickness;
    o->problem.poisson = a->poisson;
    o->problem.base = a->base;
  }
  o->problem.cavitation = a->cavitation;
  o->problem.cavity_pressure = a->cavity_pressure;
  o->tuning.method = a->method;
  /* a graded grid is built for one Lambda: where each Lambda has its own
   * ehl_compute (a solve, a sweep's points, the studies, the constants)
   * it is the grid; continuations of one solver across a range (sliding
   * states, torque curves, physical units) keep the uniform grid, whose
   * accuracy does not depend on where Lambda goes.  (A sweep on the
   * uniform grid missed tol at 4 of 40 points from 1e-3 to 100, Lambda =
   * 7 to 17, its domain's truncation alone 1.2e-6; graded: none, in 0.85x
   * the time.) */
  if (a->grid != CLI_GRID_AUTO)
    o->tuning.grid = (ehl_grid)a->grid;
  else if (a->substrate == EHL_LAYER) /* its contact and tails: graded */
    o->tuning.grid = EHL_GRID_GRADED;
  else if (a->cavitation != EHL_CAVITATION_NONE) /* verified there only */
    o->tuning.grid = EHL_GRID_GRADED;
  else
    o->tuning.grid =
        a->mode == CLI_MODE_SOLVE || a->mode == CLI_MODE_CONVERGENCE ||
                a->mode == CLI_MODE_BOUNDARY_LAYER ||
                a->mode == CLI_MODE_CONSTANTS || a->mode == CLI_MODE_SWEEP
            ? EHL_GRID_GRADED
            : EHL_GRID_UNIFORM;
  o->tuning.n = a->n;
  o->driver.tol = a->tol;
  o->tuning.verbose = a->verbose > 2 ? 2 : a->verbose;
  if (o->tuning.n > o->driver.max_n) /* a grid asked for by name is allowed */
    o->driver.max_n = o->tuning.n;
}

/* A "success" with a NaN in it is not one: never print it with
 * confidence.  Returns the (possibly changed) status. */
static int vet_result(int status, ehl_result *r)
{
  const char *bad = cli_result_nonfinite(r);
  if (status != EHL_SUCCESS || (r->converged && !bad))
    return status;
  r->converged = 0;
  if (bad)
    snprintf(r->message, sizeof r->message,
             "the result holds a non-finite value (%s)", bad);
  else
    snprintf(r->message, sizeof r->message,
             "the library returned success without convergence");
  return EHL_ENOCONV;
}

/* The message goes on one stderr line and one text line. */
static void one_line(char *s)
{
  for (; *s; s++)
    if ((unsigned char)*s < 0x20 || *s == 0x7f)
      *s = ' ';
}

static int solve(const cli_args *a, cli_profile *pf)
{
  ehl_options opts;
  ehl_result res;
  ehl_family *family = NULL;
  int status, code;

  fill_options(a, &opts);
  memset(&res, 0, sizeof res);
  status = ehl_family_create(&opts, &family);
  if (status == EHL_SUCCESS)
    status = ehl_family_compute(family, a->Lambda, a->T, &res);
  res.message[sizeof res.message - 1] = '\0';
  one_line(res.message);
  if (status > 0) { /* refused: nothing was computed */
    report_failure(status, &res);
    ehl_family_free(family);
    return exit_status(status);
  }
  status = vet_result(status, &res);
  /* a failed solve's result may hold zeros: no rupture lines without the
   * outlet */
  if (opts.problem.cavitation == EHL_CAVITATION_NONE)
    res.x_rupture.value = res.cavitated_length.value = NAN;
  code = exit_status(status);
  /* The profile first: if it cannot be written, print no result either. */
  if (code == CLI_EXIT_OK && pf) {
    const ehl_solver *finest = ehl_family_finest(family);
    if (!finest) {
      cli_error("--profile: the library returned no solver to read");
      code = CLI_EXIT_RUNTIME;
    } else if (cli_profile_commit(pf, finest) != 0) {
      code = CLI_EXIT_RUNTIME;
    }
    if (code != CLI_EXIT_OK) {
      ehl_family_free(family);
      return code;
    }
  }
  if (a->format == CLI_FORMAT_JSON)
    cli_print_json(stdout, &res, status);
  else
    cli_print_text(stdout, &res, status, opts.tuning.n != 0);
  if (code != CLI_EXIT_OK)
    report_failure(status, &res);
  ehl_family_free(family);
  return code;
}

/* --convergence or --boundary-layer, with --output created up front. */
static int study(const cli_args *a)
{
  ehl_options opts;
  cli_profile csv;
  int code;
  fill_options(a, &opts);
  if (a->output && cli_file_open(&csv, a->output, "--output") != 0)
    return CLI_EXIT_USAGE;
  code = a->mode == CLI_MODE_CONVERGENCE
             ? cli_run_convergence(a, &opts, a->output ? &csv : NULL)
             : cli_run_boundary_layer(a, &opts, a->output ? &csv : NULL);
  if (a->output)
    cli_profile_discard(&csv);
  return code;
}

/* Flush stdout and report a failed write (a full disk, a closed pipe). */
static int close_stdout(int code)
{
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    if (errno)
      cli_error("write error on standard output: %s", strerror(errno));
    else
      cli_error("write error on standard output");
    return code == CLI_EXIT_OK ? CLI_EXIT_RUNTIME : code;
  }
  return code;
}

int main(int argc, char **argv)
{
  cli_args args;
  cli_profile pf;
  int code;

  gsl_set_error_handler_off();  /* libehl reports through status codes */
  ehl_app_one_blas_thread(); /* blas_threads.h says why */
  switch (cli_parse(argc, argv, &args)) {
  case CLI_PARSE_HELP:
    cli_print_help(stdout);
    return close_stdout(CLI_EXIT_OK);
  case CLI_PARSE_VERSION:
    printf(CLI_PROGRAM " (libehl) %s\n", ehl_version());
    return close_stdout(CLI_EXIT_OK);
  case CLI_PARSE_ERROR:
    return CLI_EXIT_USAGE;
  case CLI_PARSE_RUN:
    break;
  }
  if (args.mode == CLI_MODE_SLIDING || args.mode == CLI_MODE_SI ||
      args.mode == CLI_MODE_SWEEP || args.mode == CLI_MODE_CURVES) {
    ehl_options opts;
    fill_options(&args, &opts);
    code = args.mode == CLI_MODE_SWEEP    ? cli_run_sweep(&args, &opts)
           : args.mode == CLI_MODE_CURVES ? cli_run_curves(&args, &opts)
                                          : cli_run_sliding(&args, &opts);
    return close_stdout(code);
  }
  if (args.mode == CLI_MODE_CONSTANTS) {
    ehl_options opts;
    fill_options(&args, &opts);
    return close_stdout(cli_run_constants(&args, &opts));
  }
  if (args.mode == CLI_MODE_LAYER_FAMILY) {
    ehl_options opts;
    fill_options(&args, &opts);
    return close_stdout(cli_run_layer_family(&args, &opts));
  }
  if (args.mode != CLI_MODE_SOLVE)
    return close_stdout(study(&args));
  /* Create the profile's file before the solve: a bad path fails now. */
  if (args.profile && cli_profile_open(&pf, args.profile) != 0)
    return CLI_EXIT_USAGE;
  code = solve(&args, args.profile ? &pf : NULL);
  if (args.profile)
    cli_profile_discard(&pf);
  return close_stdout(code);
}
