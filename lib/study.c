/* study.c -- what researchers run besides a single solve: grid-refinement
 * studies and power-law fits with confidence intervals. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include "solver_impl.h"

int ehl_convergence_study(const ehl_options *opts, double Lambda, double T,
                          size_t n0, int levels, ehl_result *rows)
{
  ehl_options o;
  ehl_solver *prev = NULL;
  int rc = EHL_SUCCESS;
  if (!rows || levels < 1 || levels > 24 || n0 < 16 ||
      !ehl_inputs_valid(Lambda, T) || n0 > ((size_t)1 << 26) >> (levels - 1))
    return EHL_EINVAL;
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  memset(rows, 0, (size_t)levels * sizeof *rows);
  for (int k = 0; k < levels; k++) {
    ehl_solver *s = NULL;
    o.tuning.n = n0 << k;
    /* the clustered grids: one node pattern, n0's */
    rc = ehl_solver_create_on(&o, Lambda, NULL, n0, &s);
    if (rc != EHL_SUCCESS) {
      snprintf(rows[k].message, sizeof rows[k].message,
               "cannot create the n = %zu grid: %s", o.tuning.n,
               ehl_strerror(rc));
      break;
    }
    /* from the coarser grid's solution when it gets there, else cold */
    if (!(prev && ehl_solver_guess_from(s, prev) == EHL_SUCCESS &&
          ehl_solve(s, Lambda, T, &rows[k]) == EHL_SUCCESS)) {
      s->have_solution = 0;
      rc = ehl_solve_continuation(s, Lambda, T, &rows[k]);
    }
    ehl_solver_free(prev);
    prev = s;
    if (rc != EHL_SUCCESS)
      break;
  }
  ehl_solver_free(prev);
  return rc;
}

int ehl_fit_power(size_t m, const double *x, const double *y, ehl_fit *fit)
{
  double *lx, *ly, c0, c1, cov00, cov01, cov11, sumsq, mean = 0.0, t;
  if (!fit || !x || !y || m < 3)
    return EHL_EINVAL;
  for (size_t i = 0; i < m; i++)
    if (!(x[i] > 0) || !(y[i] > 0) || !isfinite(x[i]) || !isfinite(y[i]))
      return EHL_EINVAL;
  lx = malloc(m * sizeof(double));
  ly = malloc(m * sizeof(double));
  if (!lx || !ly) {
    free(lx);
    free(ly);
    return EHL_ENOMEM;
  }
  for (size_t i = 0; i < m; i++)
    mean += log(x[i]) / (double)m;
  /* centred abscissa: slope and intercept come out uncorrelated */
  for (size_t i = 0; i < m; i++) {
    lx[i] = log(x[i]) - mean;
    ly[i] = log(y[i]);
  }
  gsl_fit_linear(lx, 1, ly, 1, m, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  free(lx);
  free(ly);
  t = m > 2 ? gsl_cdf_tdist_Pinv(0.975, (double)(m - 2)) : NAN;
  fit->exponent = c1;
  fit->exponent_ci = t * sqrt(cov11);
  /* ln C = c0 - c1 mean: variance cov00 + mean^2 cov11 (cov01 = 0) */
  fit->prefactor = exp(c0 - c1 * mean);
  fit->prefactor_ci =
      fit->prefactor * t * sqrt(cov00 + mean * mean * cov11 - 2 * mean * cov01);
  fit->rms_log_residual = sqrt(sumsq / (double)m);
  fit->points = m;
  return EHL_SUCCESS;
}
