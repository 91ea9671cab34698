/* continuation.c -- initial guesses and continuation in Lambda.
 *
 * Cold starts use the two limits of FORMULATION.md sec. 4: the dry Hertz
 * contact with a flat film of thickness ~ Lambda^(3/5) (thick) or
 * Lambda^(1/2) (thin) at small Lambda, and the rigid-cylinder pressure with
 * the small-deformation indentation at large Lambda.  From a start that
 * Newton reaches directly, the target is approached in steps of log Lambda
 * with a secant predictor; a failed step is halved and retried.  The thin
 * coating first tries Newton at the target itself (its Jacobian is exact). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include "solver_impl.h"

/* Below this Lambda the Hertz guess is used, above it the rigid one. */
#define GUESS_SWITCH 3.0
/* Cold starts are made inside [START_MIN, START_MAX], where Newton
 * converges from the guesses; targets outside are reached by steps. */
#define START_MIN 0.1
#define START_MAX 1e3

void ehl_initial_guess(ehl_solver *s, double Lambda, double *u)
{
  size_t n = s->n;
  int thick = s->opt.substrate == EHL_THICK;
  if (Lambda <= GUESS_SWITCH) {
    /* dry contact + flat film: h = film inside |x| < 1 (sec. 4) */
    double film = thick ? 0.7 * pow(Lambda, 0.6) : 0.7 * sqrt(Lambda);
    double c_dry = thick ? 0.5 + M_LN2 : 1.0;
    for (size_t i = 0; i < n; i++) {
      double x = s->x[i], q = 1 - x * x;
      u[i] = q > 0 ? (thick ? sqrt(q) : q) : 0.0;
    }
    u[n] = c_dry - film;
  } else {
    /* rigid pressure p0 = -(Lambda/3) x / (h0 + x^2)^2, h0 = -c */
    double h0 = thick ? pow(48.0, -1.0 / 3) * pow(Lambda, 2.0 / 3)
                      : pow(M_PI / 128, 2.0 / 7) * pow(Lambda, 4.0 / 7);
    for (size_t i = 0; i < n; i++) {
      double x = s->x[i], d = h0 + x * x;
      u[i] = -(Lambda / 3) * x / (d * d);
    }
    u[n] = -h0;
  }
  ehl_boundary_pressure(s, Lambda, u[n], &u[0], &u[n - 1], NULL, NULL);
}

int ehl_solver_guess_from(ehl_solver *s, const ehl_solver *src)
{
  const double *us = N_VGetArrayPointer(src->u);
  double *u = N_VGetArrayPointer(s->u);
  gsl_interp *interp;
  gsl_interp_accel *acc;
  if (!src->have_solution)
    return EHL_EINVAL;
  /* Steffen's method: monotone between nodes, so the interpolated pressure
   * does not overshoot in the boundary layers */
  interp = gsl_interp_alloc(gsl_interp_steffen, src->n);
  acc = gsl_interp_accel_alloc();
  if (!interp || !acc) {
    gsl_interp_free(interp);
    gsl_interp_accel_free(acc);
    return EHL_ENOMEM;
  }
  gsl_interp_init(interp, src->x, us, src->n);
  for (size_t i = 0; i < s->n; i++) {
    double x = fmin(fmax(s->x[i], src->x_min), src->x_max), y = 0.0;
    if (gsl_interp_eval_e(interp, src->x, us, x, acc, &y) != GSL_SUCCESS)
      y = 0.0;
    u[i] = y;
  }
  u[s->n] = us[src->n];
  gsl_interp_free(interp);
  gsl_interp_accel_free(acc);
  s->have_solution = 1;
  s->have_prev = 0;
  s->sol_Lambda = s->Lambda = src->sol_Lambda;
  return EHL_SUCCESS;
}

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Above this size a cold start first solves on a grid 4 times coarser
 * (recursively) and starts from its interpolated solution: cheaper, and
 * Newton from the built-in guesses fails on very fine grids (measured: from
 * n = 2^18 at Lambda = 0.1). */
#define COARSE_START_N ((size_t)1 << 16)

static int cold_start_from_coarse(ehl_solver *s, double Lambda, double T,
                                  ehl_result *res)
{
  ehl_options o = s->opt;
  ehl_solver *coarse = NULL;
  int rc;
  o.n = s->opt.n / 4; /* the clustered grid: a quarter of its intervals */
  o.x_min = s->x_min;
  o.x_max = s->x_max;
  rc = ehl_solver_create(&o, Lambda, &coarse);
  if (rc == EHL_SUCCESS) {
    coarse->budget = s->budget; /* one budget for the call */
    rc = ehl_solve_continuation(coarse, Lambda, T, res);
    s->budget_hit = coarse->budget_hit;
  }
  if (rc == EHL_SUCCESS)
    rc = ehl_solver_guess_from(s, coarse);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve(s, Lambda, T, res);
  ehl_solver_free(coarse);
  if (rc != EHL_SUCCESS)
    s->have_solution = 0; /* the caller goes on from the built-in guess */
  return rc;
}

/* u = u1 + (u1 - u0) * t: the secant predictor in log Lambda. */
static void predict(N_Vector u, N_Vector u0, double t)
{
  N_VLinearSum(1.0 + t, u, -t, u0, u);
}

static int continuation(ehl_solver *s, double Lambda, double T,
                        ehl_result *res)
{
  N_Vector keep = NULL;
  double step = M_LN2, min_step = 0.01, t0 = now_s();
  int rc, steps = 0;
  long newton = 0, krylov = 0, failed_newton = 0;
  if (!s->have_solution && s->opt.n > COARSE_START_N) {
    rc = cold_start_from_coarse(s, Lambda, T, res);
    if (rc == EHL_SUCCESS || s->budget_hit) {
      res->wall_s = now_s() - t0;
      return rc;
    }
  }
  if (!s->have_solution) {
    double start = fmin(fmax(Lambda, START_MIN), START_MAX);
    s->have_prev = 0;
    if (s->opt.substrate == EHL_THIN && start != Lambda) {
      /* Thin coating: Newton with the exact banded Jacobian converges from
       * the built-in guess at the target itself over 1e-6 <= Lambda <= 1e6
       * on any grid that resolves the Lambda^(1/2) boundary layers
       * (measured: 2 to 8 steps), where the clamped start costs up to 18
       * continuation steps.  On an under-resolved grid this attempt fails
       * after a few steps and the continuation below takes over. */
      rc = ehl_solve(s, Lambda, T, res);
      newton += res->newton_iterations;
      krylov += res->krylov_iterations;
      steps++;
      if (rc > 0 || s->budget_hit)
        goto done;
    }
    if (!s->have_solution) {
      rc = ehl_solve(s, start, T, res);
      newton += res->newton_iterations;
      krylov += res->krylov_iterations;
      steps++;
      if (rc != EHL_SUCCESS)
        goto done;
    }
  }
  keep = N_VClone(s->u);
  if (!keep) {
    rc = EHL_ENOMEM;
    goto done;
  }
  rc = EHL_SUCCESS;
  while (s->sol_Lambda != Lambda) {
    double L1 = s->sol_Lambda, dl = log(Lambda / L1), next;
    if (fabs(dl) > step)
      dl = dl > 0 ? step : -step;
    next = fabs(log(Lambda / L1) - dl) < 1e-12 ? Lambda : L1 * exp(dl);
    N_VScale(1.0, s->u, keep);
    if (s->have_prev && s->prev_Lambda != L1)
      predict(s->u, s->uprev, dl / log(L1 / s->prev_Lambda));
    rc = ehl_solve(s, next, T, res);
    if (rc != EHL_SUCCESS && s->have_prev && !s->budget_hit) {
      /* retry without the predictor */
      N_VScale(1.0, keep, s->u);
      rc = ehl_solve(s, next, T, res);
    }
    newton += res->newton_iterations;
    krylov += res->krylov_iterations;
    steps++;
    if (rc != EHL_SUCCESS) {
      N_VScale(1.0, keep, s->u);
      s->Lambda = L1;
      step *= 0.5;
      if (step < min_step || rc > 0 || s->budget_hit)
        break;
      /* a path that keeps failing is not worth unbounded work */
      failed_newton += res->newton_iterations;
      if (failed_newton > 5L * s->opt.max_newton) {
        snprintf(res->message, sizeof res->message,
                 "continuation to Lambda = %g stopped at %g after %ld Newton "
                 "steps in failed attempts (limit 5 max_newton); the grid "
                 "may not resolve the boundary layers", Lambda, L1,
                 failed_newton);
        rc = EHL_ENOCONV;
        break;
      }
      continue;
    }
    N_VScale(1.0, keep, s->uprev);
    s->prev_Lambda = L1;
    s->have_prev = 1;
    if (res->newton_iterations <= 6)
      step = fmin(2 * step, log(10.0));
    rc = EHL_SUCCESS;
  }
  if (rc == EHL_SUCCESS && s->sol_Lambda == Lambda && steps == 0) {
    N_VScale(1.0, s->u, s->usave);
    rc = ehl_solve(s, Lambda, T, res); /* already there: report it */
    newton += res->newton_iterations;
    krylov += res->krylov_iterations;
  }
done: /* every outcome reports the whole path */
  if (keep)
    N_VDestroy(keep);
  res->newton_iterations = (int)newton;
  res->krylov_iterations = (int)krylov;
  res->continuation_steps = steps;
  res->wall_s = now_s() - t0; /* the whole path, not its last step */
  return rc;
}

int ehl_solve_continuation(ehl_solver *s, double Lambda, double T,
                           ehl_result *res)
{
  return ehl_budgeted_call(s, continuation, Lambda, T, res);
}
