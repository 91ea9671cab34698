/* t-solver.c -- the thick-substrate solver: grid convergence order, load
 * balance, the first integral, an independent check of the converged state
 * with the direct O(n^2) deflection, bounded Krylov counts, the torque
 * identity, the error estimate, and every error path (after which the
 * solver must still solve). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver_impl.h"
#include "tap.h"

static int solve_on(size_t n, double Lambda, double x_max, ehl_result *r,
                    ehl_solver **keep)
{
  ehl_options o;
  ehl_solver *s;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = n;
  o.problem.x_min = -x_max;
  o.problem.x_max = x_max;
  if (ehl_solver_create(&o, Lambda, &s) != EHL_SUCCESS)
    return -100;
  rc = ehl_solve_continuation(s, Lambda, 0.0, r);
  if (keep)
    *keep = s;
  else
    ehl_solver_free(s);
  return rc;
}

/* The observed order from four nested grids must be that of the scheme. */
static void convergence_order(double Lambda, double X)
{
  size_t n0 = 1024;
  double c[4], A[4], B[4];
  for (int k = 0; k < 4; k++) {
    ehl_result r;
    int rc = solve_on(n0 << k, Lambda, X, &r, NULL);
    ok(rc == EHL_SUCCESS, "Lambda=%g n=%zu converges (%d Newton, %d Krylov)",
       Lambda, n0 << k, r.newton_iterations, r.krylov_iterations);
    c[k] = r.c.value;
    A[k] = r.A.value;
    B[k] = r.B.value;
  }
  for (int k = 2; k < 4; k++) {
    double oc = log2((c[k - 2] - c[k - 1]) / (c[k - 1] - c[k]));
    double oa = log2((A[k - 2] - A[k - 1]) / (A[k - 1] - A[k]));
    double ob = log2((B[k - 2] - B[k - 1]) / (B[k - 1] - B[k]));
    ok(oc > 1.7 && oc < 2.3, "Lambda=%g: observed order of c %.3f in [1.7, 2.3] "
       "(second-order scheme; grids %zu..%zu)", Lambda, oc, n0 << (k - 2), n0 << k);
    ok(oa > 1.7 && oa < 2.3, "Lambda=%g: observed order of A %.3f in [1.7, 2.3]",
       Lambda, oa);
    ok(ob > 1.5 && ob < 2.5, "Lambda=%g: observed order of B %.3f in [1.5, 2.5]",
       Lambda, ob);
  }
}

/* The converged state checked with the direct O(n^2) deflection sum. */
static void independent_check(double Lambda)
{
  ehl_solver *s = NULL;
  ehl_result r;
  size_t n = 2048;
  int rc = solve_on(n, Lambda, 16, &r, &s);
  double *u = ehl_solver_state(s), *delta = malloc(n * sizeof(double));
  double *F = malloc((n + 1) * sizeof(double)), *K = malloc(n * sizeof(double));
  double worst = 0.0, hmin = INFINITY, scale = 0.0;
  ok(rc == EHL_SUCCESS, "Lambda=%g: solve for the independent check", Lambda);
  ehl_influence(n, s->dx, K);
  ehl_conv_direct(n, K, u, delta);
  ehl_residual(s, u, F); /* s->h: the solver's film at u */
  for (size_t i = 0; i < n; i++) {
    double h = s->x2[i] - ehl_state_c(s, u) - delta[i] -
               Lambda * s->tail_shape[i];
    hmin = fmin(hmin, h);
    worst = fmax(worst, fabs(h - s->h[i]));
    scale = fmax(scale, fabs(delta[i]));
  }
  ok(hmin > 0, "Lambda=%g: film from the direct sum is positive (min %.3e)",
     Lambda, hmin);
  ok(worst <= 1e-12 * scale, "Lambda=%g: FFT film = direct-sum film to %.2e "
     "<= 1e-12 max|delta| (round-off of n=%zu sums)", Lambda, worst / scale, n);
  is_abs(r.load_error, 0.0, 1e-12, "Lambda=%g: load balance Int p = pi/2", Lambda);
  ok(r.flux_error < 1e-7, "Lambda=%g: first integral h^3 p' - Lambda h constant "
     "to %.2e < 1e-7 (relative)", Lambda, r.flux_error);
  ok(r.residual <= 1e-10, "Lambda=%g: relative residual %.1e <= rtol 1e-10",
     Lambda, r.residual);
  free(delta);
  free(F);
  free(K);
  ehl_solver_free(s);
}

/* Krylov iterations per Newton step must not grow with n. */
static void krylov_flat(void)
{
  double per[4];
  size_t sizes[4] = {2048, 8192, 32768, 131072};
  for (int k = 0; k < 4; k++) {
    ehl_options o;
    ehl_solver *s;
    ehl_result r;
    ehl_options_default(&o);
    o.tuning.n = sizes[k];
    ehl_solver_create(&o, 0.3, &s);
    ehl_solve_continuation(s, 0.3, 0.0, &r);
    ehl_solve(s, 0.2, 0.0, &r); /* a warm step, as in continuation */
    per[k] = (double)r.krylov_iterations / r.newton_iterations;
    diag("n=%zu: %d Newton, %d Krylov, %.2f Krylov per Newton", sizes[k],
         r.newton_iterations, r.krylov_iterations, per[k]);
    ehl_solver_free(s);
  }
  ok(per[3] <= 1.5 * per[0] + 1,
     "Krylov per Newton step flat in n: %.2f at n=131072 <= 1.5 x %.2f + 1 "
     "at n=2048", per[3], per[0]);
}

static void torque_identity(void)
{
  ehl_result r;
  solve_on(2048, 0.5, 16, &r, NULL);
  double T[] = {-0.3, -0.1, 0.0, 0.05, 0.2};
  for (int k = 0; k < 5; k++) {
    ehl_result q = r;
    ehl_apply_torque(&q, T[k]);
    double L = q.Lambda, W = q.Omega.value;
    double back = (q.A.value - (L - 2 * W) / L * q.B.value / 3) / (2 * M_PI);
    is_abs(back, T[k], 1e-14, "torque identity: T from Omega(T=%g) fed back",
           T[k]);
    is_abs(q.lambda.value + W, L, 1e-14, "lambda + Omega = Lambda at T=%g",
           T[k]);
  }
}

/* ehl_compute's error bar must cover the error against a much finer grid. */
static void error_estimate_honest(void)
{
  ehl_options o;
  ehl_result coarse, fine;
  ehl_options_default(&o);
  o.tuning.n = 2048;
  ehl_compute(&o, 0.5, 0.0, &coarse);
  o.tuning.n = 32768;
  ehl_compute(&o, 0.5, 0.0, &fine);
  double err = fabs(coarse.c.value - fine.c.value);
  ok(coarse.converged && err <= 2 * coarse.c.error + fine.c.error,
     "error bar of c at n=2048 (%.2e) covers its distance %.2e to n=32768",
     coarse.c.error, err);
  ok(coarse.c.error < 30 * err + 1e-9 && coarse.observed_order > 1.6,
     "n=2048: error bar %.2e not over 30 x the true distance %.2e (observed "
     "order %.2f)", coarse.c.error, err, coarse.observed_order);
  err = fabs(coarse.B.value - fine.B.value);
  ok(err <= 2 * coarse.B.error + fine.B.error,
     "error bar of B at n=2048 (%.2e) covers its distance %.2e to n=32768",
     coarse.B.error, err);
}

static void error_paths(void)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_result r;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = 2;
  ok(ehl_solver_create(&o, 1.0, &s) == EHL_EINVAL && s == NULL,
     "n=2 is rejected with EHL_EINVAL");
  o.tuning.n = 1024;
  ok(ehl_solver_create(&o, NAN, &s) == EHL_EINVAL, "Lambda hint NaN: EINVAL");
  o.tuning.rtol = -1;
  ok(ehl_solver_create(&o, 1.0, &s) == EHL_EINVAL, "rtol < 0: EINVAL");
  o.tuning.rtol = 1e-10;
  o.problem.x_min = -0.5;
  o.problem.x_max = 3;
  ok(ehl_solver_create(&o, 1.0, &s) == EHL_EINVAL,
     "domain not containing the contact: EINVAL");
  o.problem.x_min = o.problem.x_max = 0;
  ok(ehl_solver_create(&o, 1.0, &s) == EHL_SUCCESS, "valid options: created");
  ok(ehl_solve(s, -1.0, 0.0, &r) == EHL_EINVAL, "solve at Lambda=-1: EINVAL");
  ok(ehl_solve(s, INFINITY, 0.0, &r) == EHL_EINVAL, "solve at Lambda=inf: EINVAL");
  ok(ehl_solve(s, 1.0, NAN, &r) == EHL_EINVAL, "solve with T=NaN: EINVAL");
  rc = ehl_solve_continuation(s, 1.0, 0.0, &r);
  ok(rc == EHL_SUCCESS, "solve at Lambda=1");
  double c1 = r.c.value;
  /* a jump with no continuation to a regime Newton cannot reach at once */
  rc = ehl_solve(s, 1e-7, 0.0, &r);
  ok(rc < 0 && !r.converged && strlen(r.message) > 0,
     "jump to Lambda=1e-7 without continuation fails cleanly (%d: %s)", rc,
     r.message);
  rc = ehl_solve(s, 1.0, 0.0, &r);
  ok(rc == EHL_SUCCESS && fabs(r.c.value - c1) < 1e-9,
     "after the failure the solver solves Lambda=1 again (c %.12g)", r.c.value);
  ehl_solver_free(s);
  ehl_solver_free(NULL); /* a no-op, like free(NULL): a crash fails the test */
  ok(strcmp(ehl_strerror(EHL_ENOCONV), "unknown status code") != 0 &&
         strcmp(ehl_strerror(12345), "unknown status code") == 0,
     "ehl_strerror knows the codes and says so for others");
  o.tuning.max_newton = 1;
  o.tuning.n = 1024;
  ehl_solver_create(&o, 0.05, &s);
  rc = ehl_solve(s, 0.05, 0.0, &r);
  ok(rc == EHL_ENOCONV && !r.converged,
     "one Newton step from the cold guess at Lambda=0.05: EHL_ENOCONV (%s)",
     r.message);
  ehl_solver_free(s);
}

int main(void)
{
  convergence_order(1.0, 16.0);
  convergence_order(0.05, 8.0);
  independent_check(0.1);
  independent_check(20.0);
  krylov_flat();
  torque_identity();
  error_estimate_honest();
  error_paths();
  return tap_done();
}
