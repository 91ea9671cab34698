/* cli_study.c -- ehl-spectral --convergence and --boundary-layer.
 *
 * --convergence: one Lambda on grids n0, 2 n0, ... (one domain); the table
 * of c, A, B, h_min, their differences and observed orders.
 *
 * --boundary-layer: log-spaced Lambda, each solved by ehl_compute with its
 * error bars; the boundary-layer measures (defined in ehl.h: h(0), h_min,
 * the outlet offset x_hmin - 1, the inlet width -1 - x(h = 2 h(0))) are
 * fitted to power laws with 95% intervals, next to the asymptotic theory
 * (doc/model.md sec. 4); and the paper's prefactors A / Lambda^(4/5) and
 * (B - 2 Lambda / h(0)) / Lambda^(4/5) are computed locally, with error
 * bars, to test whether they are constant. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_multifit.h>

#include "cli_options.h"
#include "cli_output.h"
#include "cli_study.h"

/* ---------------------------------------------------------- helpers */

static double order_of(double d_prev, double d)
{
  if (d_prev == 0 || d == 0 || !isfinite(d_prev) || !isfinite(d))
    return NAN;
  return log2(fabs(d_prev / d));
}

static void progress(const cli_args *a, const char *fmt, double v)
{
  if (a->verbose || isatty(STDERR_FILENO)) {
    fprintf(stderr, CLI_PROGRAM ": ");
    fprintf(stderr, fmt, v);
    fputc('\n', stderr);
  }
}

/* ------------------------------------------------------ convergence */

#define CONV_QUANTITIES 4
static const char *conv_names[CONV_QUANTITIES] = {"c", "A", "B", "h_min"};

static double conv_value(const ehl_result *r, int q)
{
  switch (q) {
  case 0: return r->c.value;
  case 1: return r->A.value;
  case 2: return r->B.value;
  default: return r->h_min.value;
  }
}

int cli_run_convergence(const cli_args *a, const ehl_options *o,
                        cli_profile *csv)
{
  int levels = a->levels, rc, ok_rows = 0;
  size_t n0 = a->n ? a->n >> (levels - 1) : ehl_grid_size_hint(o, a->Lambda);
  ehl_result *rows = calloc((size_t)levels, sizeof *rows);
  double diff[12][CONV_QUANTITIES], ord[12][CONV_QUANTITIES];
  FILE *out = stdout;
  if (!rows) {
    cli_error("out of memory");
    return CLI_EXIT_RUNTIME;
  }
  if (n0 < 16) {
    cli_error("--n %zu is too small for %d levels (the coarsest needs >= 16 "
              "points)", a->n, levels);
    free(rows);
    return CLI_EXIT_USAGE;
  }
  rc = ehl_convergence_study(o, a->Lambda, a->T, n0, levels, rows);
  for (int k = 0; k < levels; k++) {
    if (rows[k].converged)
      ok_rows = k + 1;
    for (int q = 0; q < CONV_QUANTITIES; q++) {
      diff[k][q] = k ? conv_value(&rows[k], q) - conv_value(&rows[k - 1], q)
                     : NAN;
      ord[k][q] = k >= 2 ? order_of(diff[k - 1][q], diff[k][q]) : NAN;
    }
  }
  if (a->format == CLI_FORMAT_JSON) {
    fputs("{", out);
    cli_json_text(out, "study", "convergence", 1);
    cli_json_text(out, "substrate",
                  ehl_substrate_name(o->problem.substrate), 1);
    cli_json_num(out, "Lambda", a->Lambda, 1);
    cli_json_num(out, "T", a->T, 1);
    fprintf(out, "\"rows\": [");
    for (int k = 0; k < ok_rows; k++) {
      const ehl_result *r = &rows[k];
      fprintf(out, "%s\n  {\"n\": %zu, ", k ? "," : "", r->n);
      cli_json_num(out, "dx", r->dx_min, 1);
      for (int q = 0; q < CONV_QUANTITIES; q++)
        cli_json_num(out, conv_names[q], conv_value(r, q), 1);
      cli_json_num(out, "h0", r->h0.value, 1);
      cli_json_num(out, "x_h_min", r->x_h_min.value, 1);
      cli_json_num(out, "E", r->E.value, 1);
      fprintf(out, "\"newton_iterations\": %d, \"krylov_iterations\": %d, ",
              r->newton_iterations, r->krylov_iterations);
      cli_json_num(out, "wall_s", r->wall_s, 0);
      fputc('}', out);
    }
    fprintf(out, "\n], ");
    /* the observed order from the finest three converged grids */
    for (int q = 0; q < CONV_QUANTITIES; q++) {
      char key[32];
      snprintf(key, sizeof key, q ? "order_%s" : "order", conv_names[q]);
      cli_json_num(out, key, ok_rows >= 3 ? ord[ok_rows - 1][q] : NAN, 1);
    }
    fprintf(out, "\"converged\": %s, \"message\": ", rc ? "false" : "true");
    cli_json_string(out, rc ? rows[ok_rows < levels ? ok_rows : 0].message : "");
    fprintf(out, "}\n");
  } else {
    fprintf(out,
            "# grid refinement at Lambda = %.6g (%s substrate), domain "
            "[%.6g, %.6g]\n",
            a->Lambda, ehl_substrate_name(o->problem.substrate),
            rows[0].x_min, rows[0].x_max);
    fprintf(out, "%9s %10s %18s %18s %18s %14s %10s %10s %10s %7s %7s %7s %7s "
                 "%8s\n", "n", "dx", "c", "A", "B", "h_min", "d_c", "d_A",
            "d_B", "p_c", "p_A", "p_B", "p_hmin", "wall_s");
    for (int k = 0; k < ok_rows; k++) {
      const ehl_result *r = &rows[k];
      fprintf(out, "%9zu %10.3e %18.12g %18.12g %18.12g %14.8g %10.2e %10.2e "
                   "%10.2e %7.3f %7.3f %7.3f %7.3f %8.3f\n", r->n,
              r->dx_min, r->c.value,
              r->A.value, r->B.value, r->h_min.value, diff[k][0], diff[k][1],
              diff[k][2], ord[k][0], ord[k][1], ord[k][2], ord[k][3],
              r->wall_s);
    }
    fprintf(out, "# d_q: change from the previous grid; p_q: observed order "
                 "log2(d_prev / d) (second-order scheme: 2)\n");
  }
  if (csv) {
    fprintf(csv->file, "n,dx,c,A,B,h_min,h0,d_c,d_A,d_B,d_h_min,order_c,"
                       "order_A,order_B,order_h_min,newton,krylov,wall_s\n");
    for (int k = 0; k < ok_rows; k++) {
      const ehl_result *r = &rows[k];
      fprintf(csv->file, "%zu,%.17g", r->n,
              r->dx_min);
      for (int q = 0; q < CONV_QUANTITIES; q++)
        fprintf(csv->file, ",%.17g", conv_value(r, q));
      fprintf(csv->file, ",%.17g", r->h0.value);
      for (int q = 0; q < CONV_QUANTITIES; q++)
        fprintf(csv->file, ",%.17g", diff[k][q]);
      for (int q = 0; q < CONV_QUANTITIES; q++)
        fprintf(csv->file, ",%.17g", ord[k][q]);
      fprintf(csv->file, ",%d,%d,%.6g\n", r->newton_iterations,
              r->krylov_iterations, r->wall_s);
    }
  }
  if (rc) {
    const ehl_result *bad = &rows[ok_rows < levels ? ok_rows : 0];
    cli_error("%s: %s", ehl_strerror(rc), bad->message);
  }
  free(rows);
  if (csv && cli_file_commit(csv) != 0)
    return CLI_EXIT_RUNTIME;
  return rc == EHL_SUCCESS ? CLI_EXIT_OK
         : rc > 0          ? CLI_EXIT_USAGE
                           : CLI_EXIT_NOCONV;
}

/* --------------------------------------------------- boundary layer */

typedef struct {
  const char *name;
  double theory;     /* asymptotic exponent (doc/model.md sec. 4) */
} bl_quantity;

static const bl_quantity bl_quantities[] = {
  {"h0", 0.6},            /* flat film h ~ Lambda^(3/5)              */
  {"h_min", 0.6},
  {"outlet_offset", 0.4}, /* layer width ~ Lambda^(2/5)              */
  {"inlet_width", 0.4},
  {"A", 0.8},
  {"B", 0.4},
};
#define BL_N (sizeof bl_quantities / sizeof bl_quantities[0])

static const ehl_estimate *bl_value(const ehl_result *r, size_t q)
{
  switch (q) {
  case 0: return &r->h0;
  case 1: return &r->h_min;
  case 2: return &r->outlet_offset;
  case 3: return &r->inlet_width;
  case 4: return &r->A;
  default: return &r->B;
  }
}

/* The thin coating's theory: widths and A, B ~ Lambda^(1/2), film too. */
static double bl_theory(const ehl_options *o, size_t q)
{
  return o->problem.substrate == EHL_THICK ? bl_quantities[q].theory : 0.5;
}

/* The prefactors and their small-Lambda models are the library's
 * (ehl_boundary_layer_prefactors, ehl_fit_prefactor): the paper takes C_A and K_B
 * constant, and the fits say how far they are from it. */

/* Every point that met --tol enters the fits.  A point that converged but
 * missed it (EHL_EACCURACY: c, A or B not known to tol on the finest
 * allowed grid) still has honest error bars: it enters the fit of each
 * quantity whose own bar is below BL_FIT_REL of its value, far below the
 * fits' scatter.  So the near-dry points, where A and B are short of 1e-6,
 * still give h0, h_min and the widths, while a prefactor whose bar is
 * large (K_B at 1e-8: the cancellation in B - 2 Lambda / h0 amplifies B's
 * bar 4e4 times) stays out of its limit fit. */
#define BL_FIT_REL 1e-3

static int bl_usable(const ehl_result *r, int status)
{
  return status == EHL_SUCCESS || (status == EHL_EACCURACY && r->converged);
}

static int bl_fits(const ehl_result *r, int status, const ehl_estimate *q)
{
  return status == EHL_SUCCESS ||
         (bl_usable(r, status) && isfinite(q->value) &&
          q->error <= BL_FIT_REL * fabs(q->value));
}

/* h0 / Lambda^(3/5) at the smallest Lambda whose h0 enters the fits. */
static double h0_scaled(const ehl_result *res, const int *status, size_t m)
{
  for (size_t j = 0; j < m; j++)
    if (bl_fits(&res[j], status[j], &res[j].h0))
      return res[j].h0.value / pow(res[j].Lambda, 0.6);
  return NAN;
}

/* A boundary-layer study: the solves, the power-law fits and the
 * prefactors' small-Lambda limits (thick). */
typedef struct {
  size_t m;
  ehl_result *res;
  int *status, failed;
  ehl_fit fits[BL_N];
  int fit_ok[BL_N];
  ehl_limit_fit lim[4]; /* lim[2 which + model] */
  int lim_ok[4];
} bl_study;

static void bl_solve(const cli_args *a, const ehl_options *o, bl_study *b)
{
  size_t m = b->m;
  ehl_result *res = b->res;
  int *status = b->status;
  for (size_t j = 0; j < m; j++) {
    double L = a->lambda_lo *
               pow(a->lambda_hi / a->lambda_lo, (double)j / (double)(m - 1));
    progress(a, "boundary layer: Lambda = %g", L);
    status[j] = ehl_compute(o, L, a->T, &res[j]);
    res[j].Lambda = L;
    if (status[j] != EHL_SUCCESS || !res[j].converged) {
      b->failed++;
      cli_error("Lambda = %g: %s: %s", L, ehl_strerror(status[j]),
                res[j].message);
    }
  }
}

/* The variable of the power laws' corrections: the boundary layer's
 * relative size, Lambda^(1/5) thick (the edge pressure scale; the
 * constants' fits use it too), Lambda^(1/3) thin (the inlet fold's) */
static double bl_correction_exponent(const ehl_options *o)
{
  return o->problem.substrate == EHL_THIN ? 1.0 / 3 : 0.2;
}

/* the fit of q = C Lambda^k (1 + q1 s + q2 s^2): over 1e-12..1e-2 the pure
 * power law's exponents missed the theory by 1.3 to 1.4 times their
 * scatter intervals (h0 0.60062 +- 4.6e-4), the corrections' trend; with
 * them h0 gives 0.59999 */
#define BL_CORRECTIONS 2
static int bl_power(const ehl_options *o, size_t k, const double *x,
                    const double *y, ehl_fit *f)
{
  return ehl_fit_power_corrected(k, x, y, bl_correction_exponent(o),
                                 BL_CORRECTIONS, f);
}

/* the fits of the usable points, in the work arrays x and y */
static void bl_fit(const ehl_options *o, bl_study *b, double *x, double *y)
{
  size_t m = b->m;
  const ehl_result *res = b->res;
  const int *status = b->status;
  for (size_t q = 0; q < BL_N; q++) {
    size_t k = 0;
    for (size_t j = 0; j < m; j++)
      if (bl_fits(&res[j], status[j], bl_value(&res[j], q)) &&
          bl_value(&res[j], q)->value > 0) {
        x[k] = res[j].Lambda;
        y[k++] = bl_value(&res[j], q)->value;
      }
    b->fit_ok[q] = k >= 3 && bl_power(o, k, x, y, &b->fits[q]) == EHL_SUCCESS;
    /* a quantity negative throughout (the Reynolds outlet's constriction
     * before the dry edge: outlet_offset < 0) is fitted as -q, and its
     * prefactor reported negative */
    if (!b->fit_ok[q] && k == 0) {
      for (size_t j = 0; j < m; j++)
        if (bl_fits(&res[j], status[j], bl_value(&res[j], q)) &&
            bl_value(&res[j], q)->value < 0) {
          x[k] = res[j].Lambda;
          y[k++] = -bl_value(&res[j], q)->value;
        }
      b->fit_ok[q] =
          k >= 3 && bl_power(o, k, x, y, &b->fits[q]) == EHL_SUCCESS;
      if (b->fit_ok[q])
        b->fits[q].prefactor = -b->fits[q].prefactor;
    }
  }
  /* the paper's prefactors, fitted by both small-Lambda models (thick);
   * lim[2 which + model] */
  for (int which = 0; which < 2 && o->problem.substrate == EHL_THICK; which++) {
    size_t k = 0;
    for (size_t j = 0; j < m; j++) {
      ehl_estimate C, K;
      ehl_boundary_layer_prefactors(&res[j], &C, &K);
      if (bl_fits(&res[j], status[j], which ? &K : &C)) {
        x[k] = res[j].Lambda;
        y[k++] = which ? K.value : C.value;
      }
    }
    for (int model = 0; model < 2; model++)
      b->lim_ok[2 * which + model] =
          ehl_fit_prefactor((ehl_limit_model)model, k, x, y,
                            &b->lim[2 * which + model]) == EHL_SUCCESS;
  }
}

static void bl_print_json(FILE *out, const cli_args *a, const ehl_options *o,
                          const bl_study *b)
{
  size_t m = b->m;
  const ehl_result *res = b->res;
  const int *status = b->status, *fit_ok = b->fit_ok, *lim_ok = b->lim_ok,
            failed = b->failed;
  const ehl_fit *fits = b->fits;
  const ehl_limit_fit *lim = b->lim;
  fputs("{", out);
  cli_json_text(out, "study", "boundary-layer", 1);
  cli_json_text(out, "substrate",
                ehl_substrate_name(o->problem.substrate), 1);
  cli_json_num(out, "T", a->T, 1);
  if (o->problem.cavitation == EHL_CAVITATION_REYNOLDS) { /* else: as ever */
    cli_json_text(out, "cavitation", "reynolds", 1);
    cli_json_num(out, "cavity_pressure", o->problem.cavity_pressure, 1);
  }
  fprintf(out, "\"rows\": [");
  for (size_t j = 0; j < m; j++) {
    const ehl_result *r = &res[j];
    ehl_estimate C, K;
    ehl_boundary_layer_prefactors(r, &C, &K);
    fprintf(out, "%s\n  {", j ? "," : "");
    cli_json_num(out, "Lambda", r->Lambda, 1);
    fprintf(out, "\"converged\": %s, \"tol_met\": %s, \"n\": %zu, ",
            bl_usable(r, status[j]) ? "true" : "false",
            status[j] == EHL_SUCCESS ? "true" : "false", r->n);
    for (size_t q = 0; q < BL_N; q++) {
      char key[48];
      cli_json_num(out, bl_quantities[q].name, bl_value(r, q)->value, 1);
      snprintf(key, sizeof key, "%s_error", bl_quantities[q].name);
      cli_json_num(out, key, bl_value(r, q)->error, 1);
    }
    cli_json_num(out, "C_A", C.value, 1);
    cli_json_num(out, "C_A_error", C.error, 1);
    cli_json_num(out, "K_B", K.value, 1);
    cli_json_num(out, "K_B_error", K.error, 1);
    cli_json_num(out, "wall_s", r->wall_s, 0);
    fputc('}', out);
  }
  fprintf(out, "\n], \"fits\": [");
  for (size_t q = 0; q < BL_N; q++) {
    fprintf(out, "%s\n  {", q ? "," : "");
    cli_json_text(out, "quantity", bl_quantities[q].name, 1);
    cli_json_num(out, "exponent", fit_ok[q] ? fits[q].exponent : NAN, 1);
    cli_json_num(out, "exponent_ci", fit_ok[q] ? fits[q].exponent_ci : NAN, 1);
    cli_json_num(out, "prefactor", fit_ok[q] ? fits[q].prefactor : NAN, 1);
    cli_json_num(out, "prefactor_ci", fit_ok[q] ? fits[q].prefactor_ci : NAN, 1);
    cli_json_num(out, "theory_exponent", bl_theory(o, q), 1);
    fprintf(out, "\"corrections\": %d, ", fit_ok[q] ? fits[q].corrections : 0);
    cli_json_num(out, "correction_exponent", bl_correction_exponent(o), 1);
    fprintf(out, "\"points\": %zu}", fit_ok[q] ? fits[q].points : 0);
  }
  fprintf(out, "\n], \"prefactor_limits\": [");
  for (int i = 0; i < 4; i++) {
    const ehl_limit_fit *f = &lim[i];
    fprintf(out, "%s\n  {", i ? "," : "");
    cli_json_text(out, "quantity", i >= 2 ? "K_B" : "C_A", 1);
    cli_json_text(out, "form", ehl_limit_form((ehl_limit_model)(i % 2)), 1);
    cli_json_num(out, "limit", lim_ok[i] ? f->coef[0] : NAN, 1);
    cli_json_num(out, "limit_ci", lim_ok[i] ? f->ci[0] : NAN, 1);
    cli_json_num(out, i % 2 ? "qL" : "q1", lim_ok[i] ? f->coef[1] : NAN, 1);
    cli_json_num(out, i % 2 ? "qL_ci" : "q1_ci", lim_ok[i] ? f->ci[1] : NAN, 1);
    cli_json_num(out, i % 2 ? "q1" : "q2", lim_ok[i] ? f->coef[2] : NAN, 1);
    cli_json_num(out, "max_residual", lim_ok[i] ? f->max_residual : NAN, 0);
    fputc('}', out);
  }
  fprintf(out, "\n], \"converged\": %s}\n", failed ? "false" : "true");
}

static void bl_print_text(FILE *out, const cli_args *a, const ehl_options *o,
                          const bl_study *b)
{
  size_t m = b->m;
  const ehl_result *res = b->res;
  const int *status = b->status, *fit_ok = b->fit_ok, *lim_ok = b->lim_ok;
  const ehl_fit *fits = b->fits;
  const ehl_limit_fit *lim = b->lim;
  fprintf(out, "# boundary layers, %s substrate: %zu Lambda from %g to %g\n",
          ehl_substrate_name(o->problem.substrate), m, a->lambda_lo,
          a->lambda_hi);
  if (o->problem.cavitation == EHL_CAVITATION_REYNOLDS)
    fprintf(out, "# Reynolds outlet (--cavitation reynolds), P = %g: the "
                 "constriction sits before the dry edge (outlet_offset < "
                 "0, fitted as -q)\n", o->problem.cavity_pressure);
  fprintf(out, "# outlet_offset = x_hmin - 1; inlet_width = -1 - x where "
               "p(x) = p(-1)/2 on the inlet side\n");
  fprintf(out, "%11s %8s %16s %16s %16s %16s %16s %16s %11s %11s\n",
          "Lambda", "n", "h0", "h_min", "outlet_offset", "inlet_width",
          "A", "B", "C_A", "K_B");
  for (size_t j = 0; j < m; j++) {
    const ehl_result *r = &res[j];
    ehl_estimate C, K;
    if (!bl_usable(r, status[j])) {
      fprintf(out, "%11.4e   (not converged: %s)\n", r->Lambda,
              ehl_strerror(status[j]));
      continue;
    }
    ehl_boundary_layer_prefactors(r, &C, &K);
    fprintf(out, "%11.4e %8zu", r->Lambda, r->n);
    for (size_t q = 0; q < BL_N; q++)
      fprintf(out, " %9.6g±%-6.1e%s", bl_value(r, q)->value,
              bl_value(r, q)->error,
              bl_fits(r, status[j], bl_value(r, q)) ? " " : "*");
    fprintf(out, " %11.6g%s %11.6g%s%s\n", C.value,
            bl_fits(r, status[j], &C) ? " " : "*", K.value,
            bl_fits(r, status[j], &K) ? " " : "*",
            status[j] == EHL_SUCCESS ? "" : "  (short of --tol)");
  }
  fprintf(out, "# *: short of --tol with an error bar above %g of the "
               "value: left out of the fits\n", BL_FIT_REL);
  fprintf(out, "\n# power-law fits q = prefactor Lambda^exponent (1 + q1 s "
               "+ q2 s^2), s = Lambda^%.4g, over the converged points; "
               "intervals: 95%% of the fit plus the change from one "
               "correction less (at most points - 4 corrections: a pure "
               "power law below 5 points)\n", bl_correction_exponent(o));
  fprintf(out, "%-14s %22s %24s %8s %7s\n", "quantity", "exponent",
          "prefactor", "theory", "points");
  for (size_t q = 0; q < BL_N; q++) {
    if (!fit_ok[q]) {
      fprintf(out, "%-14s   (not enough positive points to fit)\n",
              bl_quantities[q].name);
      continue;
    }
    fprintf(out, "%-14s %10.5f ± %-9.2e %11.5g ± %-10.3g %8.3f %7zu\n",
            bl_quantities[q].name, fits[q].exponent, fits[q].exponent_ci,
            fits[q].prefactor, fits[q].prefactor_ci, bl_theory(o, q),
            fits[q].points);
  }
  fprintf(out, "# C_A = A / Lambda^(4/5), K_B = (B - 2 Lambda / h0) / "
               "Lambda^(4/5): the source paper takes both constant\n");
  for (int i = 0; i < 4; i++)
    if (lim_ok[i])
      fprintf(out, "# %s = %s: q0 = %.5g ± %.2g, %s = %.5g ± %.2g, "
                   "%s = %.4g; max residual %.2g (%zu points)\n",
              i >= 2 ? "K_B" : "C_A", ehl_limit_form((ehl_limit_model)(i % 2)),
              lim[i].coef[0], lim[i].ci[0], i % 2 ? "qL" : "q1",
              lim[i].coef[1], lim[i].ci[1], i % 2 ? "q1" : "q2",
              lim[i].coef[2], lim[i].max_residual, lim[i].points);
  if (lim_ok[1] && fit_ok[0])
    fprintf(out, "# log model of C_A: qL = %.4g against (2/5) H^3 = %.4g "
                 "with H = %.5g, the h0 prefactor at the smallest Lambda\n",
            lim[1].coef[1], 0.4 * pow(h0_scaled(res, status, m), 3),
            h0_scaled(res, status, m));
}

static void bl_write_csv(FILE *f, const bl_study *b)
{
  size_t m = b->m;
  const ehl_result *res = b->res;
  const int *status = b->status;
  fprintf(f, "Lambda,converged,n");
  for (size_t q = 0; q < BL_N; q++)
    fprintf(f, ",%s,%s_error", bl_quantities[q].name,
            bl_quantities[q].name);
  fprintf(f, ",C_A,C_A_error,K_B,K_B_error,wall_s,tol_met\n");
  for (size_t j = 0; j < m; j++) {
    const ehl_result *r = &res[j];
    ehl_estimate C, K;
    ehl_boundary_layer_prefactors(r, &C, &K);
    fprintf(f, "%.17g,%d,%zu", r->Lambda, bl_usable(r, status[j]),
            r->n);
    for (size_t q = 0; q < BL_N; q++)
      fprintf(f, ",%.17g,%.17g", bl_value(r, q)->value,
              bl_value(r, q)->error);
    fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.6g,%d\n", C.value,
            C.error, K.value, K.error, r->wall_s, status[j] == EHL_SUCCESS);
  }
}

int cli_run_boundary_layer(const cli_args *a, const ehl_options *o,
                           cli_profile *csv)
{
  bl_study b;
  double *x, *y;
  memset(&b, 0, sizeof b);
  b.m = a->lambda_points;
  b.res = calloc(b.m, sizeof *b.res);
  b.status = calloc(b.m, sizeof *b.status);
  x = calloc(b.m, sizeof *x);
  y = calloc(b.m, sizeof *y);
  if (!b.res || !b.status || !x || !y) {
    cli_error("out of memory");
    free(b.res); free(b.status); free(x); free(y);
    return CLI_EXIT_RUNTIME;
  }
  bl_solve(a, o, &b);
  bl_fit(o, &b, x, y);
  if (a->format == CLI_FORMAT_JSON)
    bl_print_json(stdout, a, o, &b);
  else
    bl_print_text(stdout, a, o, &b);
  if (csv)
    bl_write_csv(csv->file, &b);
  free(b.res);
  free(b.status);
  free(x);
  free(y);
  if (csv && cli_file_commit(csv) != 0)
    return CLI_EXIT_RUNTIME;
  return b.failed ? CLI_EXIT_NOCONV : CLI_EXIT_OK;
}
