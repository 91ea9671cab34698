/* t-reynolds.c -- the discrete system against manufactured solutions, the
 * exact J*v against finite differences (Taylor test), the preconditioner
 * against the exact Jacobian where its band covers everything. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <float.h>
#include <lapacke.h>

#include "jacobian.h"
#include "solver_impl.h"
#include "tap.h"

#define LAMBDA_MMS 0.5
#define C_MMS 0.3

/* Manufactured thin-coating solution: p = P exp(-x^2) with load 4/3,
 * h = x^2 - c + p (W); the source is Q'(x) / Lambda with Q = h^3 p' - L h. */
static double mms_p(double x) { return 4.0 / 3 / sqrt(M_PI) * exp(-x * x); }

static double mms_source(double x)
{
  double p = mms_p(x), dp = -2 * x * p, d2p = (4 * x * x - 2) * p;
  double h = x * x - C_MMS + p, dh = 2 * x + dp;
  return (3 * h * h * dh * dp + h * h * h * d2p - LAMBDA_MMS * dh) / LAMBDA_MMS;
}

static ehl_solver *mms_solver(size_t n)
{
  ehl_options o;
  ehl_solver *s = NULL;
  double *src = malloc(n * sizeof(double));
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.problem.farfield = 0; /* the Gaussian is 1e-16 at the ends */
  o.tuning.n = n;
  o.problem.x_min = -6;
  o.problem.x_max = 6;
  if (ehl_solver_create(&o, LAMBDA_MMS, &s) != EHL_SUCCESS)
    return NULL;
  for (size_t i = 0; i < n; i++)
    src[i] = mms_source(s->x[i]);
  ehl_solver_set_source(s, src);
  s->Lambda = LAMBDA_MMS;
  free(src);
  return s;
}

static void test_mms_residual_and_solve(void)
{
  size_t sizes[] = {401, 801, 1601, 3201};
  double res_err[4], c_err[4], p_err[4];
  for (int k = 0; k < 4; k++) {
    size_t n = sizes[k];
    ehl_solver *s = mms_solver(n);
    double *u, *F = malloc((n + 1) * sizeof(double)), worst = 0.0;
    ehl_result r;
    u = ehl_solver_state(s);
    for (size_t i = 0; i < n; i++)
      u[i] = mms_p(s->x[i]);
    u[n] = C_MMS - s->c_ref; /* the state holds c - c_ref */
    ehl_residual(s, u, F);
    /* rows i >= 3: node 1 sees the switch from the central first face to
     * the upwind faces, a one-node O(dx) truncation that does not reduce
     * the global order (the solve below shows order 2) */
    for (size_t i = 3; i + 1 < n; i++)
      worst = fmax(worst, fabs(F[i]));
    res_err[k] = worst;
    /* solve from a perturbed start */
    for (size_t i = 0; i < n; i++)
      u[i] *= 1 + 0.1 * exp(-u[i]);
    u[n] = C_MMS + 0.05 - s->c_ref;
    int rc = ehl_solve(s, LAMBDA_MMS, 0.0, &r);
    ok(rc == EHL_SUCCESS,
       "thin MMS n=%zu: Newton converges (residual %.1e, %d Newton steps)", n,
       r.residual, r.newton_iterations);
    c_err[k] = fabs(ehl_state_c(s, u) - C_MMS);
    p_err[k] = 0.0;
    for (size_t i = 0; i < n; i++)
      p_err[k] = fmax(p_err[k], fabs(u[i] - mms_p(s->x[i])));
    diag("n=%zu truncation %.3e  |c-c*| %.3e  max|p-p*| %.3e", n, res_err[k],
         c_err[k], p_err[k]);
    free(F);
    ehl_solver_free(s);
  }
  for (int k = 1; k < 4; k++) {
    double oc = log2(c_err[k - 1] / c_err[k]), op = log2(p_err[k - 1] / p_err[k]);
    double ot = log2(res_err[k - 1] / res_err[k]);
    ok(ot > 1.8 && ot < 2.3,
       "thin MMS residual at the exact solution: order %.3f in [1.8, 2.3] "
       "(second-order flux form, n=%zu)", ot, sizes[k]);
    ok(oc > 1.8 && oc < 2.3,
       "thin MMS solve: order of c %.3f in [1.8, 2.3] (n=%zu)", oc, sizes[k]);
    ok(op > 1.8 && op < 2.3,
       "thin MMS solve: order of max|p - p*| %.3f in [1.8, 2.3] (n=%zu)", op,
       sizes[k]);
  }
}

static double randu(unsigned *state)
{
  *state = *state * 1103515245u + 12345u;
  return ((*state >> 8) & 0xffffff) / (double)0x1000000 - 0.5;
}

/* ||F(u + e v) - F(u) - e J v|| must fall like e^2: ratio 4 per halving. */
static const char *grid_name(ehl_grid g)
{
  return g == EHL_GRID_CLUSTERED ? "clustered" : "uniform";
}

static void taylor_test(ehl_substrate sub, double Lambda, ehl_grid grid)
{
  ehl_options o;
  ehl_solver *s;
  ehl_result r;
  size_t n = 512;
  unsigned seed = 2385;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = n;
  o.tuning.grid = grid;
  ehl_solver_create(&o, Lambda, &s);
  ehl_solve_continuation(s, Lambda, 0.0, &r);
  n = ehl_solver_size(s);
  double *u = malloc((n + 1) * sizeof(double)), *v = malloc((n + 1) * sizeof(double));
  double *F0 = malloc((n + 1) * sizeof(double)), *F1 = malloc((n + 1) * sizeof(double));
  double *Jv = malloc((n + 1) * sizeof(double)), rem[8], best = 0.0;
  memcpy(u, ehl_solver_state(s), (n + 1) * sizeof(double));
  for (size_t i = 0; i <= n; i++)
    v[i] = randu(&seed) * (i == n ? 1.0 : fabs(u[i]) + 1e-3);
  v[0] = v[n - 1] = 0.0;
  s->hj_valid = 0;
  ehl_jtimes(s, u, v, Jv);
  ehl_residual(s, u, F0);
  for (int k = 0; k < 8; k++) {
    double e = 1e-2 / (1 << k), *ue = malloc((n + 1) * sizeof(double));
    for (size_t i = 0; i <= n; i++)
      ue[i] = u[i] + e * v[i];
    ehl_residual(s, ue, F1);
    rem[k] = 0.0;
    for (size_t i = 0; i <= n; i++)
      rem[k] = fmax(rem[k], fabs(F1[i] - F0[i] - e * Jv[i]));
    free(ue);
    if (k > 0)
      best = fmax(best, rem[k - 1] / rem[k]);
  }
  diag("%s %s Lambda=%g Taylor remainders: %.2e %.2e %.2e %.2e %.2e",
       sub == EHL_THICK ? "thick" : "thin", grid_name(grid), Lambda, rem[0],
       rem[1], rem[2], rem[3], rem[4]);
  ok(best > 3.6 && best < 4.4 && rem[4] < rem[0] / 200,
     "%s %s grid (%zu nodes) Lambda=%g: J*v Taylor remainder falls as e^2 "
     "(best ratio %.3f in [3.6, 4.4]; 4 halvings cut it by %.1e < 1/200)",
     sub == EHL_THICK ? "thick" : "thin", grid_name(grid), n, Lambda, best,
     rem[4] / rem[0]);
  free(u);
  free(v);
  free(F0);
  free(F1);
  free(Jv);
  ehl_solver_free(s);
}

/* With a band that covers the whole kernel (thick) or with the local kernel
 * (thin) the preconditioner is the exact Jacobian: P^{-1} J v = v.  So is
 * the dense preconditioner of a clustered grid with a coarse contact
 * (dense = 1: max_n = n makes the solver choose it).  It factorizes the
 * dense Jacobian built from the kernel matrix (BLAS dot products over the
 * hats, grid.c); the J here is built without it, from ehl_kernel_entry's
 * own sums. */
static void precond_exact_kind(ehl_substrate sub, ehl_grid grid,
                               double Lambda, int dense, size_t n_dense)
{
  ehl_options o;
  ehl_solver *s;
  ehl_result r;
  size_t n = dense ? n_dense : grid == EHL_GRID_CLUSTERED ? 512 : 128;
  unsigned seed = 77;
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = n;
  o.tuning.grid = grid;
  o.problem.x_min = -3;
  o.problem.x_max = 3;
  o.tuning.precond_band = dense ? 8 : (int)n;
  if (dense)
    o.driver.max_n = n;
  ehl_solver_create(&o, Lambda, &s);
  rc = ehl_solve_continuation(s, Lambda, 0.0, &r);
  n = ehl_solver_size(s);
  ok(rc == EHL_SUCCESS && s->pc.dense == dense,
     "%s %s n=%zu: solve for the %s preconditioner test",
     sub == EHL_THICK ? "thick" : "thin", grid_name(grid), n,
     dense ? "dense" : "full-band");
  double *u = ehl_solver_state(s), err = 0.0, vmax = 0.0;
  double *v = malloc((n + 1) * sizeof(double));
  double *Jv = malloc((n + 1) * sizeof(double));
  for (size_t i = 0; i <= n; i++)
    v[i] = randu(&seed);
  s->hj_valid = 0;
  ehl_jtimes(s, u, v, Jv);
  ehl_precond_setup(s, u);
  ehl_precond_solve(s, u, Jv);
  for (size_t i = 0; i <= n; i++) {
    err = fmax(err, fabs(Jv[i] - v[i]));
    vmax = fmax(vmax, fabs(v[i]));
  }
  /* the bound: 100 eps times the condition number of J (LAPACK's 1-norm
   * estimate from the dense LU) */
  double kappa = INFINITY, rcond = 0.0, anorm = 0.0, dense_err = 0.0;
  {
    size_t N = n + 1;
    double *J = malloc(N * N * sizeof(double));
    lapack_int *ipiv = malloc(N * sizeof(lapack_int));
    /* without the kernel matrix: dense.c sums each entry itself, and the
     * film of J and of J*v is the FFT's (kmat NULL and no dgemv) */
    double *kmat = s->kmat;
    int kdefl = s->kmat_deflection;
    s->kmat = NULL;
    s->kmat_deflection = 0;
    ehl_dense_jacobian(s, u, J);
    /* the dense Jacobian (the --method dense baseline) times v against
     * the FFT J*v, relative to sum |J_ij v_j| */
    s->hj_valid = 0;
    ehl_jtimes(s, u, v, Jv);
    s->kmat = kmat;
    s->kmat_deflection = kdefl;
    for (size_t i = 0; i < N; i++) {
      double sum = 0.0, mag = 0.0;
      for (size_t j = 0; j < N; j++) {
        sum += J[i * N + j] * v[j];
        mag += fabs(J[i * N + j] * v[j]);
      }
      dense_err = fmax(dense_err, fabs(sum - Jv[i]) / fmax(mag, 1e-300));
    }
    for (size_t j = 0; j < N; j++) {
      double col = 0.0;
      for (size_t i = 0; i < N; i++)
        col += fabs(J[i * N + j]);
      anorm = fmax(anorm, col);
    }
    if (LAPACKE_dgetrf(LAPACK_ROW_MAJOR, (lapack_int)N, (lapack_int)N, J,
                       (lapack_int)N, ipiv) == 0 &&
        LAPACKE_dgecon(LAPACK_ROW_MAJOR, '1', (lapack_int)N, J, (lapack_int)N,
                       anorm, &rcond) == 0 && rcond > 0)
      kappa = 1 / rcond;
    free(J);
    free(ipiv);
  }
  ok(dense_err <= 2.0 * (double)(n + 1) * DBL_EPSILON,
     "%s %s Lambda=%g: dense J v = J*v to %.1e <= 2 (n+1) eps relative to "
     "sum |J v|", sub == EHL_THICK ? "thick" : "thin", grid_name(grid),
     Lambda, dense_err);
  ok(err <= 100 * DBL_EPSILON * kappa * vmax,
     "%s %s Lambda=%g: %s preconditioner inverts the exact J: "
     "|P^-1 J v - v| = %.2e <= 100 eps cond(J) = %.2e",
     sub == EHL_THICK ? "thick" : "thin", grid_name(grid), Lambda,
     dense ? "dense" : "full-band", err / vmax, 100 * DBL_EPSILON * kappa);
  if (dense)
    ok(r.krylov_iterations <= r.newton_iterations + 2,
       "dense preconditioner: %d Krylov iterations in %d Newton steps",
       r.krylov_iterations, r.newton_iterations);
  free(v);
  free(Jv);
  ehl_solver_free(s);
}

static void precond_exact(ehl_substrate sub, ehl_grid grid, double Lambda)
{
  precond_exact_kind(sub, grid, Lambda, 0, 0);
}

int main(void)
{
  test_mms_residual_and_solve();
  for (int g = 0; g < 2; g++) {
    ehl_grid grid = g ? EHL_GRID_CLUSTERED : EHL_GRID_UNIFORM;
    taylor_test(EHL_THICK, 1.0, grid);
    taylor_test(EHL_THICK, 0.01, grid);
    taylor_test(EHL_THIN, 1.0, grid);
    taylor_test(EHL_THIN, 100.0, grid);
    precond_exact(EHL_THIN, grid, 0.7);
    precond_exact(EHL_THICK, grid, 0.7);
  }
  precond_exact(EHL_THICK, EHL_GRID_CLUSTERED, 1e-3);
  precond_exact(EHL_THIN, EHL_GRID_CLUSTERED, 1e-3);
  precond_exact_kind(EHL_THICK, EHL_GRID_CLUSTERED, 1e-3, 1, 512);
  precond_exact_kind(EHL_THICK, EHL_GRID_CLUSTERED, 1e-6, 1, 16384);
  return tap_done();
}
