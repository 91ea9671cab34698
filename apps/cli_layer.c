/* cli_layer.c -- --layer-family: the elastic layer mapped between its two
 * limits (issue 18).  At each Lambda of --lambda-range: the half-space (the
 * deep layer's limit), the layer at each D, and, where the layer has a
 * Winkler limit (s > 0) and is thin (D < 1), the coating mapped into the
 * layer's units
 * (ehl_layer_winkler_limit): torque-free Omega / lambda, h_min, h0 and c
 * with their bars, one CSV row each, in --output; --format json prints
 * the same rows on stdout. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_layer.h"
#include "cli_output.h"
#include "cli_sweepfile.h"

typedef enum { ROW_HALF_SPACE, ROW_LAYER, ROW_WINKLER } row_kind;

typedef struct {
  row_kind kind;
  double D, Lambda;
  int status;
  ehl_result r;
} family_row;

typedef struct {
  const cli_args *a;
  const ehl_options *o;
  family_row *rows;
  size_t count;
  FILE *csv;
  int verbose;
} family_job;

static const char *kind_name(row_kind k)
{
  return k == ROW_HALF_SPACE ? "half-space" : k == ROW_LAYER ? "layer"
                                                             : "winkler";
}

static void family_body(size_t i, void *data)
{
  family_job *j = data;
  family_row *row = &j->rows[i];
  ehl_options o = *j->o;
  o.problem.thickness = row->D;
  if (row->kind == ROW_HALF_SPACE) {
    o.problem.substrate = EHL_THICK;
    row->status = ehl_compute(&o, row->Lambda, 0.0, &row->r);
  } else if (row->kind == ROW_LAYER) {
    o.problem.substrate = EHL_LAYER;
    row->status = ehl_compute(&o, row->Lambda, 0.0, &row->r);
  } else {
    row->status = ehl_layer_winkler_limit(&o, row->Lambda, 0.0, &row->r);
  }
}

/* a value and its bar, or two empty cells if it was not computed */
static void csv_pair(FILE *f, int ok, double v, double e)
{
  if (ok && isfinite(v) && isfinite(e))
    fprintf(f, ",%.17g,%.17g", v, e);
  else
    fputs(",,", f);
}

/* Omega / lambda at T = 0 and its bar (Omega and lambda = Lambda - Omega
 * share Omega's error: d(O/(L - O)) = L / (L - O)^2 dO) */
static void omega_ratio(const ehl_result *r, double *v, double *e)
{
  double l = r->Lambda - r->Omega.value;
  *v = r->Omega.value / l;
  *e = r->Lambda / (l * l) * r->Omega.error;
}

static int family_commit(size_t i, void *data)
{
  family_job *j = data;
  const family_row *row = &j->rows[i];
  const ehl_result *r = &row->r;
  int ok = row->status == EHL_SUCCESS;
  double w, we;
  omega_ratio(r, &w, &we);
  fprintf(j->csv, "%s,%.17g,%.17g,%s", kind_name(row->kind),
          row->kind == ROW_HALF_SPACE ? INFINITY : row->D, row->Lambda,
          ok ? "success" : ehl_strerror(row->status));
  csv_pair(j->csv, ok, w, we);
  csv_pair(j->csv, ok, r->h_min.value, r->h_min.error);
  csv_pair(j->csv, ok, r->h0.value, r->h0.error);
  csv_pair(j->csv, ok, r->c.value, r->c.error);
  fprintf(j->csv, ",%.6g\n", r->wall_s);
  if (j->verbose)
    fprintf(stderr, "ehl-spectral: layer family %zu/%zu: %s D = %g, Lambda "
                    "= %g: %s (%.2f s)\n", i + 1, j->count,
            kind_name(row->kind), row->D, row->Lambda,
            ok ? "success" : ehl_strerror(row->status), r->wall_s);
  return ferror(j->csv) ? -1 : 0;
}

/* the rows: for each Lambda the half-space, then per D the layer and its
 * Winkler limit (where it has one) */
static size_t family_rows(const cli_args *a, family_row *rows)
{
  size_t k = 0;
  for (size_t l = 0; l < a->lambda_points; l++) {
    double L = sweep_Lambda(a->lambda_lo, a->lambda_hi, a->lambda_points, l);
    rows[k++] = (family_row){ROW_HALF_SPACE, 0.0, L, 0, {0}};
    for (size_t d = 0; d < a->family_count; d++) {
      double s, alpha;
      rows[k++] = (family_row){ROW_LAYER, a->family_D[d], L, 0, {0}};
      if (a->family_D[d] < 1 && /* thin against its contact, b ~ 1 */
          ehl_layer_compliance(a->family_D[d], a->poisson, a->base, &s,
                               &alpha) == EHL_SUCCESS && s > 0)
        rows[k++] = (family_row){ROW_WINKLER, a->family_D[d], L, 0, {0}};
    }
  }
  return k;
}

static void print_json(const family_job *j)
{
  printf("{\"version\": ");
  cli_json_string(stdout, ehl_version());
  printf(", \"poisson\": %.17g, \"base\": \"%s\", \"rows\": [\n",
         j->a->poisson, j->a->base == EHL_BASE_SLIP ? "slip" : "bonded");
  for (size_t i = 0; i < j->count; i++) {
    const family_row *row = &j->rows[i];
    int ok = row->status == EHL_SUCCESS;
    double w, we;
    omega_ratio(&row->r, &w, &we);
    printf("  {\"model\": \"%s\", ", kind_name(row->kind));
    if (row->kind == ROW_HALF_SPACE)
      printf("\"D\": null, ");
    else
      cli_json_num(stdout, "D", row->D, 1);
    cli_json_num(stdout, "Lambda", row->Lambda, 1);
    cli_json_text(stdout, "status", ok ? "success"
                                       : ehl_strerror(row->status), 1);
    cli_json_num(stdout, "Omega_over_lambda", ok ? w : NAN, 1);
    cli_json_num(stdout, "Omega_over_lambda_error", ok ? we : NAN, 1);
    cli_json_num(stdout, "h_min", ok ? row->r.h_min.value : NAN, 1);
    cli_json_num(stdout, "h_min_error", ok ? row->r.h_min.error : NAN, 1);
    cli_json_num(stdout, "h0", ok ? row->r.h0.value : NAN, 1);
    cli_json_num(stdout, "h0_error", ok ? row->r.h0.error : NAN, 1);
    cli_json_num(stdout, "c", ok ? row->r.c.value : NAN, 1);
    cli_json_num(stdout, "c_error", ok ? row->r.c.error : NAN, 0);
    printf("}%s\n", i + 1 < j->count ? "," : "");
  }
  printf("]}\n");
}

int cli_run_layer_family(const cli_args *a, const ehl_options *o)
{
  size_t max_rows = a->lambda_points * (1 + 2 * a->family_count);
  family_job j = {a, o, calloc(max_rows, sizeof(family_row)), 0, NULL,
                  a->verbose};
  cli_profile out;
  int failed = 0, rc;
  if (!j.rows) {
    cli_error("out of memory");
    return CLI_EXIT_RUNTIME;
  }
  if (cli_file_open(&out, a->output, "--output") != 0) {
    free(j.rows);
    return CLI_EXIT_USAGE;
  }
  j.count = family_rows(a, j.rows);
  j.csv = out.file;
  fprintf(j.csv, "# ehl-spectral layer family: nu=%.17g base=%s tol=%.17g\n"
                 "model,D,Lambda,status,Omega_over_lambda,"
                 "Omega_over_lambda_error,h_min,h_min_error,h0,h0_error,c,"
                 "c_error,wall_s\n",
          a->poisson, a->base == EHL_BASE_SLIP ? "slip" : "bonded",
          o->driver.tol);
  rc = ehl_parallel_map(j.count, (int)a->threads, family_body, family_commit,
                        &j);
  if (rc != 0 || cli_file_commit(&out) != 0) {
    if (rc != 0)
      cli_error("--output: cannot write '%s'", a->output);
    cli_profile_discard(&out);
    free(j.rows);
    return CLI_EXIT_RUNTIME;
  }
  for (size_t i = 0; i < j.count; i++)
    failed += j.rows[i].status != EHL_SUCCESS;
  if (a->format == CLI_FORMAT_JSON)
    print_json(&j);
  else
    printf("# layer family: %zu rows (%zu Lambda, %zu thicknesses, with the "
           "half-space and the coating's limits) written to %s; %d failed\n",
           j.count, a->lambda_points, a->family_count, a->output, failed);
  free(j.rows);
  return failed ? CLI_EXIT_NOCONV : CLI_EXIT_OK;
}
