/* dense.c -- the baseline most papers in this field use: Newton-Raphson
 * with the full dense Jacobian (exact influence coefficients for every
 * |i-j|) and an LU factorization, O(n^2) memory and O(n^3) time per step.
 *
 * It solves the same discrete system as the Newton-Krylov path (the rows of
 * reynolds.c, the derivatives of jacobian.h) and stops on the same test,
 * ehl_relative_residual <= rtol, so on one grid both must agree to solver
 * tolerance: an independent check of KINSOL, GMRES and the preconditioner.
 * It is also the graded grid's fallback near dry (solver.c), for its step
 * rule: no Newton step may thin the film below zero.
 *
 * The LU runs in the BLAS LAPACKE links against (OpenBLAS here), with as
 * many threads as it is allowed (OPENBLAS_NUM_THREADS; the tests set 1). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jacobian.h"
#include "solver_impl.h"

/* Step halvings before the line search gives up (t >= 2^-30). */
#define MAX_HALVINGS 30

void ehl_dense_jacobian(ehl_solver *s, const double *u, double *J)
{
  size_t n = s->n, N = n + 1;
  const double *h = s->hj;
  double pL, pR, dL, dR;
  int kernel = s->kernel;

  ehl_film(s, u, u[n], s->deltaj, s->hj);
  s->hj_valid = 0; /* KINSOL's cached point is not this one */
  memset(J, 0, N * N * sizeof(double));
  ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, &dL, &dR);
  J[0] = 1.0;
  J[n] = -dL;
  J[(n - 1) * N + n - 1] = 1.0;
  J[(n - 1) * N + n] = -dR;
  for (size_t i = 1; i + 1 < n; i++) {
    double Fp[3], Fh[4], *row = J + i * N;
    ehl_row_derivatives(s, u, h, i, Fp, Fh);
    for (int k = 0; k < 3; k++)
      row[i - 1 + k] += Fp[k];
    for (int k = (i < 2); k < 4; k++) {
      size_t m = i - 2 + k;
      row[n] -= Fh[k]; /* dh/dc = -1 */
      if (!kernel) {
        row[m] += Fh[k]; /* dh/dp = +I (W) */
        continue;
      }
      if (s->kmat) { /* clustered, coarse contact: the kernel matrix */
        const double *Km = s->kmat + m * n;
        for (size_t j = 0; j < n; j++)
          row[j] -= Fh[k] * Km[j];
        continue;
      }
      if (s->iu) { /* clustered: the remapped coefficients (grid.c) */
        for (size_t j = 0; j < n; j++)
          row[j] -= Fh[k] * ehl_kernel_entry(s, m, j);
        continue;
      }
      /* dh_m/dp_j = -K[|m - j|] for every j (E): split at j = m so the
       * inner loops have no branch */
      for (size_t j = 0; j < m; j++)
        row[j] -= Fh[k] * s->K[m - j];
      for (size_t j = m; j < n; j++)
        row[j] -= Fh[k] * s->K[j - m];
    }
  }
  for (size_t j = 0; j < n; j++) /* load row: trapezoid weights / load */
    J[n * N + j] = s->wload[j] / s->load;
}

/* Row weights that make F relative, as in ehl_relative_residual: far-field
 * rows by max |p|, flux rows by the size of their flux terms, from the film
 * of the last ehl_residual (s->h). */
static void row_weights(ehl_solver *s, const double *u, double *w)
{
  size_t n = s->n;
  double pmax = 1e-300, prev = 0.0;
  for (size_t i = 0; i < n; i++)
    pmax = fmax(pmax, fabs(u[i]));
  for (size_t i = 0; i + 1 < n; i++) {
    double pois, cou, mag;
    ehl_face_terms(s, u, s->h, i, &pois, &cou);
    mag = fabs(pois) + fabs(cou);
    if (i >= 1)
      w[i] = s->Lambda * s->wcell[i] / fmax(mag + prev, 1e-300);
    prev = mag;
  }
  w[0] = w[n - 1] = 1.0 / pmax;
  w[n] = 1.0;
}

/* sum (w_i F_i)^2: the line search's merit, with weights frozen during one
 * step so that the Newton direction is a descent direction */
static double merit(size_t N, const double *w, const double *F)
{
  double sum = 0.0;
  for (size_t i = 0; i < N; i++)
    sum += (w[i] * F[i]) * (w[i] * F[i]);
  return sum;
}

/* The largest t <= 1 that keeps the film positive along u + t d: the
 * film changes by dh = -dc - K dp (thick; +dp thin), and no node may lose
 * more than FILM_SHARE of its film in one step.  Near dry the Newton step
 * in c alone can exceed the film many times over (at Lambda = 1e-12 the
 * film is 6e-8 against c = 1.19); halving from t = 1 then needs more
 * trials than any line search allows. */
#define FILM_SHARE 0.9

static double film_step(ehl_solver *s, const double *d, double *dh)
{
  size_t n = s->n;
  double t = 1.0;
  s->model->deflect(s, d, dh);
  for (size_t i = 0; i < n; i++) {
    double change = -d[n] - dh[i]; /* h = x^2 - c - delta */
    if (change < 0 && s->h[i] > 0)
      t = fmin(t, FILM_SHARE * s->h[i] / -change);
  }
  return t;
}

int ehl_dense_newton(ehl_solver *s, long *steps, double *resid)
{
  size_t n = s->n, N = n + 1;
  double *u = N_VGetArrayPointer(s->u), r, t;
  double *J = malloc(N * N * sizeof(double));
  double *work = malloc(5 * N * sizeof(double));
  double *F = work, *d = work + N, *trial = work + 2 * N, *w = work + 3 * N;
  double *dh = work + 4 * N;
  lapack_int *ipiv = malloc(N * sizeof(lapack_int)), info;
  int rc = EHL_SUCCESS;

  *steps = 0;
  *resid = r = ehl_relative_residual(s, u);
  if (!J || !work || !ipiv) {
    rc = ehl_fail(s, EHL_ENOMEM, "dense Jacobian: cannot allocate %zu x %zu",
                  N, N);
    goto done;
  }
  if (!isfinite(r)) {
    rc = ehl_fail(s, EHL_ERESIDUAL, "dense Newton: h <= 0 at the start");
    goto done;
  }
  /* the same test as the Newton-Krylov path: every row within rtol plus
   * its own round-off level, or its noise (ehl_stopping_excess) */
  while (!(ehl_stopping_excess(s, u) <= s->opt.tuning.rtol)) {
    double m0;
    if (*steps >= s->opt.tuning.max_newton) {
      rc = ehl_fail(s, EHL_ENOCONV, "dense Newton: %ld steps", *steps);
      goto done;
    }
    if (ehl_budget_spend(s)) {
      rc = ehl_fail(s, EHL_ENOCONV, "dense Newton: work limit reached");
      goto done;
    }
    ehl_residual(s, u, F); /* cannot fail: r is finite, so h > 0 */
    row_weights(s, u, w);
    m0 = merit(N, w, F);
    ehl_dense_jacobian(s, u, J);
    /* J is row-major, i.e. J^T in LAPACK's column-major view: factor J^T
     * and solve with its transpose, J d = -F */
    info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)N, (lapack_int)N, J,
                          (lapack_int)N, ipiv);
    if (info != 0) {
      rc = ehl_fail(s, EHL_ELINSOLVE, "dense Jacobian singular (dgetrf %d)",
                    (int)info);
      goto done;
    }
    for (size_t i = 0; i < N; i++)
      d[i] = -F[i];
    info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'T', (lapack_int)N, 1, J,
                          (lapack_int)N, ipiv, d, (lapack_int)N);
    if (info != 0) {
      rc = ehl_fail(s, EHL_EEXTERNAL, "dgetrs returned %d", (int)info);
      goto done;
    }
    /* the film of u is in s->h (ehl_residual above): limit the step to
     * keep it positive, then backtrack while the residual refuses the
     * point or the merit does not decrease */
    t = film_step(s, d, dh);
    for (int half = 0;; half++) {
      for (size_t i = 0; i < N; i++)
        trial[i] = u[i] + t * d[i];
      if (ehl_budget_spend(s)) {
        rc = ehl_fail(s, EHL_ENOCONV, "dense Newton: work limit reached");
        goto done;
      }
      if (ehl_residual(s, trial, F) == 0 && merit(N, w, F) < m0)
        break;
      if (half == MAX_HALVINGS) {
        rc = ehl_fail(s, EHL_ENOCONV,
                      "dense Newton line search: no decrease in %d halvings",
                      MAX_HALVINGS);
        goto done;
      }
      t *= 0.5;
    }
    memcpy(u, trial, N * sizeof(double));
    *resid = r = ehl_relative_residual(s, u);
    ++*steps;
    if (s->opt.tuning.verbose >= 2)
      fprintf(stderr, "ehl: dense Newton %ld step %.3g residual %.2e\n",
              *steps, t, r);
  }
done:
  free(J);
  free(work);
  free(ipiv);
  return rc;
}
