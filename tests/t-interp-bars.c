/* t-interp-bars.c -- the error bars of a table's interpolation
 * (ehl_table_interp_eval, --torque-curves) cover the interpolation error.
 *
 * References: (1) a table of analytic functions of Lambda with the shapes
 * of the solutions (powers of Lambda with a crossover, c crossing zero),
 * whose exact values between the rows are known; (2) tables of direct
 * solves on one fixed grid and domain (thin 0.1 .. 10, thick 1 .. 100, 5
 * rows per decade) against direct solves on the same grid between the
 * rows, so that both sample one smooth function and the difference is the
 * interpolation error alone (the rows' bars are 0 there: single solves).
 * Before the leave-one-out term these bars were the rows' own, 0 here,
 * and 20 to 2000 times below the interpolation error on real tables
 * (doc/audit.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "ehl.h"
#include "tap.h"

#define NMAX 64

typedef struct {
  const char *name;
  size_t off;
} column;

static const column cols[] = {
  {"c", offsetof(ehl_result, c)},         {"A", offsetof(ehl_result, A)},
  {"B", offsetof(ehl_result, B)},         {"E", offsetof(ehl_result, E)},
  {"h_min", offsetof(ehl_result, h_min)}, {"h0", offsetof(ehl_result, h0)},
  {"p_max", offsetof(ehl_result, p_max)}, {"Omega", offsetof(ehl_result, Omega)},
  {"lambda", offsetof(ehl_result, lambda)}, {"D", offsetof(ehl_result, D)},
};
#define NCOLS (sizeof cols / sizeof cols[0])

static const ehl_estimate *col(const ehl_result *r, size_t k)
{
  return (const ehl_estimate *)((const char *)r + cols[k].off);
}

/* analytic "solutions": thick-like laws with a crossover near Lambda = 1 */
static void analytic(double L, ehl_result *r)
{
  memset(r, 0, sizeof *r);
  r->substrate = EHL_THICK;
  r->Lambda = L;
  r->converged = 1;
  r->A.value = 2.3 * pow(L, 0.8) * pow(1 + L, -2.0 / 15);
  r->B.value = 5.4 * pow(L, 0.4) * pow(1 + L, 4.0 / 15) * (1 + 0.1 * L / (1 + L));
  r->c.value = 1.19 - 0.35 * pow(L, 2.0 / 3);
  r->E.value = -0.5 * r->A.value;
  r->h_min.value = 0.294 * pow(L, 0.6) * pow(1 + L, 1.0 / 15);
  r->h0.value = 0.388 * pow(L, 0.6) * pow(1 + L, 1.0 / 15);
  r->p_max.value = 1 / (1 + 0.1 * pow(L, 0.3));
}

/* worst error / bar over 7 points inside each interval (and 1 at the rows,
 * where the value must be the row's) */
static void check(const char *what, const ehl_result *rows, size_t N,
                  const ehl_result *mid, size_t per, double T)
{
  ehl_table_interp *t = NULL;
  double worst[NCOLS] = {0};
  size_t misses[NCOLS] = {0}, samples = 0;
  int rc = ehl_table_interp_create(rows, N, &t);
  ok(rc == EHL_SUCCESS, "%s: interpolant of %zu rows", what, N);
  if (rc != EHL_SUCCESS)
    return;
  for (size_t i = 0; i + 1 < N; i++)
    for (size_t j = 0; j < per; j++) {
      const ehl_result *ref = &mid[i * per + j];
      ehl_result r, e = *ref;
      ehl_apply_torque(&e, T);
      if (ehl_table_interp_eval(t, ref->Lambda, T, &r) != EHL_SUCCESS)
        continue;
      samples++;
      for (size_t k = 0; k < NCOLS; k++) {
        double d = fabs(col(&r, k)->value - col(&e, k)->value);
        double b = col(&r, k)->error + col(&e, k)->error;
        if (d > b)
          misses[k]++;
        worst[k] = fmax(worst[k], b > 0 ? d / b : (d > 0 ? INFINITY : 0));
      }
    }
  for (size_t k = 0; k < NCOLS; k++)
    ok(misses[k] == 0,
       "%s, T = %g: interpolated %s within its bar at %zu points between "
       "the rows (worst error/bar %.3f)",
       what, T, cols[k].name, samples, worst[k]);
  /* at a row the table's own value */
  {
    ehl_result r;
    double L = rows[N / 2].Lambda;
    ehl_table_interp_eval(t, L, 0, &r);
    ok(fabs(r.A.value / rows[N / 2].A.value - 1) <= 1e-14 &&
           fabs(r.c.value - rows[N / 2].c.value) <= 1e-14,
       "%s: at the row Lambda = %.4g the row's A and c (rel %.1e, abs %.1e)",
       what, L, fabs(r.A.value / rows[N / 2].A.value - 1),
       fabs(r.c.value - rows[N / 2].c.value));
  }
  ehl_table_interp_free(t);
}

static void test_analytic(double per_decade, double lo, double hi)
{
  ehl_result rows[NMAX], mid[NMAX * 7];
  size_t N = (size_t)lround(per_decade * log10(hi / lo)) + 1;
  char what[96];
  for (size_t i = 0; i < N; i++)
    analytic(lo * pow(10, (double)i / per_decade), &rows[i]);
  for (size_t i = 0; i + 1 < N; i++)
    for (size_t j = 0; j < 7; j++)
      analytic(rows[i].Lambda *
                   pow(rows[i + 1].Lambda / rows[i].Lambda, (j + 1) / 8.0),
               &mid[i * 7 + j]);
  snprintf(what, sizeof what, "analytic, %g rows per decade", per_decade);
  check(what, rows, N, mid, 7, 0);
  check(what, rows, N, mid, 7, 0.1);
}

static void test_solves(ehl_substrate sub, double lo, size_t N, double xmax,
                        size_t n)
{
  ehl_options o;
  double L[NMAX], M[NMAX];
  ehl_result rows[NMAX], mid[NMAX];
  char what[96];
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = n;
  o.problem.x_min = -xmax;
  o.problem.x_max = xmax;
  for (size_t i = 0; i < N; i++)
    L[i] = lo * pow(10, (double)i / 5);
  for (size_t i = 0; i + 1 < N; i++)
    M[i] = sqrt(L[i] * L[i + 1]);
  snprintf(what, sizeof what, "%s, Lambda %g..%g, 5 rows per decade, n = %zu",
           sub == EHL_THIN ? "thin" : "thick", L[0], L[N - 1], n);
  if (!ok(ehl_scan_table(&o, L, N, rows) == EHL_SUCCESS &&
              ehl_scan_table(&o, M, N - 1, mid) == EHL_SUCCESS,
          "%s: direct solves at the rows and the midpoints", what))
    return;
  check(what, rows, N, mid, 1, 0);
  check(what, rows, N, mid, 1, 0.1);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_analytic(5, 1e-3, 1e3);
  test_analytic(2, 1e-3, 1e3);
  test_solves(EHL_THIN, 0.1, 11, 30, 4096);
  test_solves(EHL_THICK, 1, 11, 80, 8192);
  return tap_done();
}
