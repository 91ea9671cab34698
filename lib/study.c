/* study.c -- what researchers run besides a single solve: grid-refinement
 * studies and power-law fits with confidence intervals. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit.h>

#include "solver_impl.h"

/* The levels of a study: on the plain grids, or (pin finite) on graded
 * maps bent to put pin, and pin2 if finite, on a node of every level. */
static int study_levels(const ehl_options *opts, double Lambda, double T,
                        size_t n0, int levels, double pin, double pin2,
                        ehl_result *rows)
{
  ehl_options o = *opts;
  ehl_solver *prev = NULL;
  int rc = EHL_SUCCESS;
  memset(rows, 0, (size_t)levels * sizeof *rows);
  for (int k = 0; k < levels; k++) {
    ehl_solver *s = NULL;
    o.tuning.n = n0 << k;
    /* the clustered grids: one node pattern, n0's */
    rc = isnan(pin) ? ehl_solver_create_on(&o, Lambda, NULL, n0, &s)
         : isnan(pin2)
             ? ehl_solver_create_pinned(&o, Lambda, n0, pin, n0, &s)
             : ehl_solver_create_pinned2(&o, Lambda, n0, pin, pin2, n0, &s);
    if (rc == EHL_SUCCESS && !isnan(pin) &&
        (!ehl_solver_has_node(s, pin) ||
         (!isnan(pin2) && !ehl_solver_has_node(s, pin2)))) {
      ehl_solver_free(s); /* the map could not be bent (graded.c) */
      s = NULL;
      rc = EHL_EINVAL;
    }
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

/* With a cavity (doc/model.md sec. 8) the discrete rupture sits at a node
 * of each grid and moves by up to a cell as n doubles, so that the
 * differences between plain levels are no order's (thick Lambda = 1, n =
 * 800 .. 3200: A's orders 0.92, 2.96, 3.84, c's 1.65, 2.35, 1.91; pinned
 * 2.05, 2.02, 2.01 and 1.99, 2.00, 2.00).  On the graded grid the levels are solved
 * again on maps bent to put the finest plain level's rupture (and its
 * reformation, inside the domain) on a node of each: one free boundary
 * for all, whose place is off by up to a cell of the finest level, the
 * same on every level.  The plain levels stay if that fails. */
int ehl_convergence_study(const ehl_options *opts, double Lambda, double T,
                          size_t n0, int levels, ehl_result *rows)
{
  ehl_options o;
  ehl_result *pinned;
  double pin, pin2;
  int rc;
  if (!rows || levels < 1 || levels > 24 || n0 < 16 ||
      !ehl_inputs_valid(Lambda, T) || n0 > ((size_t)1 << 26) >> (levels - 1))
    return EHL_EINVAL;
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  rc = study_levels(&o, Lambda, T, n0, levels, NAN, NAN, rows);
  if (rc != EHL_SUCCESS || levels < 3 ||
      o.problem.cavitation != EHL_CAVITATION_REYNOLDS ||
      o.tuning.grid != EHL_GRID_GRADED)
    return rc;
  pin = rows[levels - 1].x_rupture.value;
  pin2 = pin + rows[levels - 1].cavitated_length.value;
  if (!isfinite(pin) || !(pin2 < rows[levels - 1].x_max))
    pin2 = NAN; /* a cavity open to the end: one pin */
  pinned = malloc((size_t)levels * sizeof *pinned);
  if (!isfinite(pin) || !pinned) {
    free(pinned);
    return rc;
  }
  if (study_levels(&o, Lambda, T, n0, levels, pin, pin2, pinned) ==
      EHL_SUCCESS)
    memcpy(rows, pinned, (size_t)levels * sizeof *rows);
  free(pinned);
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
  fit->corrections = 0;
  fit->correction_exponent = 0;
  return EHL_SUCCESS;
}

/* ln y = b0 + k (ln x - mean) + sum_{j=1..K} b_{j+1} x^(j sp): k, ln C =
 * b0 - k mean and their 95% half-widths */
static int fit_corrected(size_t m, const double *x, const double *y,
                         double sp, int K, double mean, double *k,
                         double *k_ci, double *lnC, double *lnC_ci,
                         double *rms)
{
  size_t p = (size_t)K + 2;
  gsl_matrix *X = gsl_matrix_alloc(m, p), *cov = gsl_matrix_alloc(p, p);
  gsl_vector *v = gsl_vector_alloc(m), *c = gsl_vector_alloc(p);
  gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(m, p);
  int rc = EHL_ENOMEM;
  double chisq, t, var;
  if (!X || !cov || !v || !c || !w)
    goto done;
  for (size_t i = 0; i < m; i++) {
    gsl_matrix_set(X, i, 0, 1.0);
    gsl_matrix_set(X, i, 1, log(x[i]) - mean);
    for (int j = 1; j <= K; j++)
      gsl_matrix_set(X, i, (size_t)j + 1, pow(x[i], j * sp));
    gsl_vector_set(v, i, log(y[i]));
  }
  if (gsl_multifit_linear(X, v, c, cov, &chisq, w) != 0) {
    rc = EHL_EINVAL;
    goto done;
  }
  /* gsl_multifit_linear's cov is (X^T X)^-1: scale by the residual variance */
  var = chisq / (double)(m - p);
  t = gsl_cdf_tdist_Pinv(0.975, (double)(m - p));
  *k = gsl_vector_get(c, 1);
  *k_ci = t * sqrt(var * gsl_matrix_get(cov, 1, 1));
  *lnC = gsl_vector_get(c, 0) - *k * mean;
  *lnC_ci = t * sqrt(var * (gsl_matrix_get(cov, 0, 0) +
                            mean * mean * gsl_matrix_get(cov, 1, 1) -
                            2 * mean * gsl_matrix_get(cov, 0, 1)));
  *rms = sqrt(chisq / (double)m);
  rc = EHL_SUCCESS;
done:
  gsl_multifit_linear_free(w);
  gsl_vector_free(c);
  gsl_vector_free(v);
  gsl_matrix_free(cov);
  gsl_matrix_free(X);
  return rc;
}

int ehl_fit_power_corrected(size_t m, const double *x, const double *y,
                            double sp, int max_corrections, ehl_fit *fit)
{
  double mean = 0, k[2], kci[2], lnC[2], lnCci[2], rms[2];
  int K, rc;
  if (!fit || !x || !y || m < 3 || !(sp > 0) || max_corrections < 0)
    return EHL_EINVAL;
  for (size_t i = 0; i < m; i++)
    if (!(x[i] > 0) || !(y[i] > 0) || !isfinite(x[i]) || !isfinite(y[i]))
      return EHL_EINVAL;
  /* K terms and 2 degrees of freedom: K <= m - 4 */
  K = m >= 4 ? (int)fmin((double)max_corrections, (double)(m - 4)) : 0;
  if (K < 1)
    return ehl_fit_power(m, x, y, fit);
  for (size_t i = 0; i < m; i++)
    mean += log(x[i]) / (double)m;
  for (int j = 0; j < 2; j++)
    if ((rc = fit_corrected(m, x, y, sp, K - j, mean, &k[j], &kci[j],
                            &lnC[j], &lnCci[j], &rms[j])) != EHL_SUCCESS)
      return rc;
  fit->exponent = k[0];
  fit->exponent_ci = kci[0] + fabs(k[0] - k[1]);
  fit->prefactor = exp(lnC[0]);
  fit->prefactor_ci = fit->prefactor * (lnCci[0] + fabs(lnC[0] - lnC[1]));
  fit->rms_log_residual = rms[0];
  fit->points = m;
  fit->corrections = K;
  fit->correction_exponent = sp;
  return EHL_SUCCESS;
}
