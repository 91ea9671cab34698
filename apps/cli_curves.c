/* cli_curves.c -- --torque-curves: Omega-lambda curves at given torques
 * from a --sweep table, by interpolation (no solve). */
#define _POSIX_C_SOURCE 200809L

#include "cli_curves.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_output.h"
#include "cli_sweepfile.h"

/* Omega-lambda curves at each torque of a->curve_T, by interpolation of
 * the table in ln Lambda (ehl_table_interp), 8 samples per table interval,
 * in order of Lambda along each curve; a branch ends where lambda turns.
 * A cavitating table (a->cavitation: the sweep's outlet) has the same
 * torque balance in its A and B (doc/model.md sec. 8); its outlet is named
 * in the output. */
int cli_write_curves(const cli_args *a, const ehl_result *rows,
                        size_t count)
{
  ehl_table_interp *t = NULL;
  double lo, hi;
  size_t samples;
  int rc = ehl_table_interp_create(rows, count, &t), json;
  if (rc != EHL_SUCCESS) {
    cli_error("--torque-curves: the table has fewer than 5 usable rows");
    return CLI_EXIT_USAGE;
  }
  ehl_table_interp_range(t, &lo, &hi);
  samples = 8 * (count - 1) + 1;
  json = a->format == CLI_FORMAT_JSON;
  if (json) {
    printf("{");
    if (a->cavitation == EHL_CAVITATION_REYNOLDS) { /* else: as ever */
      cli_json_text(stdout, "cavitation", "reynolds", 1);
      cli_json_num(stdout, "cavity_pressure", a->cavity_pressure, 1);
    }
    printf("\"curves\": [");
  } else {
    printf("# Omega-lambda curves by Akima interpolation in ln Lambda of a "
           "table of %zu rows (Lambda %g to %g)\n", count, lo, hi);
    if (a->cavitation == EHL_CAVITATION_REYNOLDS)
      printf("# Reynolds outlet (cavitation=reynolds), cavity_pressure = "
             "%.17g\n", a->cavity_pressure);
    printf("T,branch,Lambda,lambda,lambda_error,Omega,Omega_error\n");
  }
  for (size_t k = 0; k < a->curves; k++) {
    double T = a->curve_T[k], prev_lambda = NAN, prev_d = 0;
    int branch = 0;
    if (json) {
      printf("%s\n  {", k ? "," : "");
      cli_json_num(stdout, "T", T, 1);
      printf("\"points\": [");
    }
    for (size_t j = 0; j < samples; j++) {
      ehl_result r;
      double L = lo * pow(hi / lo, (double)j / (double)(samples - 1));
      if (ehl_table_interp_eval(t, j + 1 == samples ? hi : L, T, &r) != 0)
        continue;
      if (isfinite(prev_lambda)) {
        double d = r.lambda.value - prev_lambda;
        if (prev_d != 0 && d != 0 && (d > 0) != (prev_d > 0))
          branch++;
        if (d != 0)
          prev_d = d;
      }
      prev_lambda = r.lambda.value;
      if (json) {
        printf("%s\n    {\"branch\": %d, ", j ? "," : "", branch);
        cli_json_num(stdout, "Lambda", r.Lambda, 1);
        cli_json_num(stdout, "lambda", r.lambda.value, 1);
        cli_json_num(stdout, "lambda_error", r.lambda.error, 1);
        cli_json_num(stdout, "Omega", r.Omega.value, 1);
        cli_json_num(stdout, "Omega_error", r.Omega.error, 0);
        printf("}");
      } else
        printf("%.6g,%d,%.10g,%.10g,%.3g,%.10g,%.3g\n", T, branch, r.Lambda,
               r.lambda.value, r.lambda.error, r.Omega.value, r.Omega.error);
    }
    if (json)
      printf("\n  ]}");
  }
  if (json)
    printf("\n]}\n");
  ehl_table_interp_free(t);
  return CLI_EXIT_OK;
}

int cli_run_curves(const cli_args *a, const ehl_options *o)
{
  sweep_file sf;
  cli_args b = *a;
  int code;
  (void)o;
  if (read_sweep(a->table, "--table", &sf) != 0)
    return CLI_EXIT_USAGE;
  /* the outlet is the table's: the curves solve nothing */
  b.cavitation = sf.cavitation;
  b.cavity_pressure = sf.cavity_pressure;
  if (sf.rows != sf.points) {
    cli_error("--table: '%s' holds %zu of its %zu rows (an unfinished "
              "sweep: complete it with --resume)", a->table, sf.rows,
              sf.points);
    free(sf.row);
    return CLI_EXIT_USAGE;
  }
  code = cli_write_curves(&b, sf.row, sf.rows);
  free(sf.row);
  return code;
}
