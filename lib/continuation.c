/* continuation.c -- continuation in Lambda, and the hand-over between
 * grids.
 *
 * From a cold start that Newton reaches directly (guess.c), the target is
 * approached in steps of log Lambda with a secant predictor; a failed step
 * is halved and retried.  The thin coating first tries Newton at the
 * target itself (its Jacobian is exact). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>


#include "solver_impl.h"

/* Cold starts are made inside [START_MIN, START_MAX], where Newton
 * converges from the guesses; targets outside are reached by steps. */
#define START_MIN 0.1
#define START_MAX 1e3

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
/* The graded grid halves instead (nested grids, linear hand-over) down to
 * this many intervals: the continuation from Lambda = 0.1 runs where its
 * dense LU costs nothing (n = 800 at 1e-4: 46 LU on 801 nodes, 0.55 s;
 * from 100 intervals, 0.05 s) */
#define GRADED_START_N ((size_t)128)
/* The coarsest of those grids (128 to 255 intervals) resolves the thick
 * substrate's edge layers too coarsely below this Lambda for Newton on the
 * next grid to start from its solution: at 1e-12 and 3e-12 the hand-over
 * from 200 to 400 intervals failed (KINSOL, then the dense Newton), and
 * ehl_handover's retries at 10 and 100 times Lambda re-solved the coarse
 * grid and then the finer one twice.  Handing over at 1e-10 and continuing
 * on 401 nodes reaches the 401-node level at 1e-12 in 0.24 s instead of
 * 0.50 s (3e-12: 0.15 s against 0.35 s; 1e-11, where the hand-over
 * worked: 0.22 s against 0.19 s; wall, min of 3 on a loaded machine). */
#define COARSE_HANDOVER_LAMBDA 1e-10

/* how much longer than the current step the last one may be */
#define LAND_STRETCH 1.15

int ehl_handover(ehl_solver *s, ehl_solver *coarse, double Lambda, double T,
                 ehl_result *res)
{
  int rc = EHL_ENOCONV;
  if (ehl_solver_guess_from(s, coarse) == EHL_SUCCESS &&
      (rc = ehl_solve(s, Lambda, T, res)) == EHL_SUCCESS)
    return EHL_SUCCESS;
  /* Near dry the coarser grid's c can be off by more than the film itself
   * (at Lambda = 1e-8: 2.8e-4 against 1.6e-5), so Newton from its state
   * meets h <= 0.  Both grids resolve a thicker film: hand over at
   * 10, 100, 1000 times Lambda and continue down on the finer grid, which
   * costs a few steps instead of a whole continuation from Lambda = 0.1. */
  for (double up = 10; up <= 1000 && Lambda * up < 0.1 && !s->budget_hit &&
                       !coarse->budget_hit;
       up *= 10) {
    ehl_result tmp;
    if (ehl_solve_continuation(coarse, Lambda * up, T, &tmp) != EHL_SUCCESS)
      break;
    if (ehl_solver_guess_from(s, coarse) == EHL_SUCCESS &&
        ehl_solve(s, Lambda * up, T, &tmp) == EHL_SUCCESS)
      return ehl_solve_continuation(s, Lambda, T, res);
  }
  if (s->budget_hit || coarse->budget_hit)
    return EHL_ENOCONV; /* res holds the message of the spent budget */
  return rc < 0 ? rc : EHL_ENOCONV;
}

static int cold_start_from_coarse(ehl_solver *s, double Lambda, double T,
                                  ehl_result *res)
{
  ehl_options o = s->opt;
  ehl_solver *coarse = NULL;
  int rc;
  /* the clustered grid: a quarter of its intervals; graded: half (every
   * other node) */
  o.tuning.n = s->graded ? s->opt.tuning.n / 2 : s->opt.tuning.n / 4;
  o.problem.x_min = s->x_min;
  o.problem.x_max = s->x_max;
  rc = ehl_solver_create(&o, s->graded ? s->grid_Lambda : Lambda, &coarse);
  if (rc == EHL_SUCCESS) {
    /* the coarsest graded grid hands over at COARSE_HANDOVER_LAMBDA at
     * most, the finer one continues from there */
    double at = s->graded && s->kernel && o.tuning.n < 2 * GRADED_START_N
                    ? fmax(Lambda, COARSE_HANDOVER_LAMBDA)
                    : Lambda;
    coarse->budget = s->budget; /* one budget for the call */
    rc = ehl_solve_continuation(coarse, at, T, res);
    if (rc == EHL_SUCCESS)
      rc = ehl_handover(s, coarse, at, T, res);
    if (rc == EHL_SUCCESS && at != Lambda)
      rc = ehl_solve_continuation(s, Lambda, T, res);
    s->budget_hit |= coarse->budget_hit;
  }
  ehl_solver_free(coarse);
  if (rc != EHL_SUCCESS)
    s->have_solution = 0; /* the caller goes on from the built-in guess */
  return rc;
}

/* The secant step t, where it would take a film to zero or below,
 * shortened to s so that no film thins faster than geometrically: the
 * film is affine in the state, so u1 + s (u1 - u0) has h1 + s (h1 - h0),
 * and s <= (rho^t - 1) / (1 - 1/rho), rho = h1 / h0 < 1, keeps node i at
 * h1 rho^t or above (s -> t as rho -> 1).  Near dry h ~ Lambda^(3/5): a
 * step of 4 in Lambda took h0 = 2.3 h1 to h1 - 1.3 h1 < 0 by the plain
 * secant, and every such step was tried twice (n = 201, 0.1 to 1e-12: 18
 * of 37 solves failed at once with h <= 0).  Where the secant keeps the
 * film positive it stands (shortened everywhere, a uniform continuation
 * with GMRES(2) at Lambda = 0.01 crawled and failed on n = 1024). */
static double film_step(ehl_solver *s, N_Vector u1, N_Vector u0, double t)
{
  const double *a = N_VGetArrayPointer(u1), *b = N_VGetArrayPointer(u0);
  double *h1 = s->dh, *h0 = s->h, step = t;
  size_t n = s->n;
  int thins = 0;
  ehl_film(s, a, a[n], s->delta, s->h);
  memcpy(h1, s->h, n * sizeof *h1);
  ehl_film(s, b, b[n], s->dtmp, h0);
  for (size_t i = 0; i < n; i++)
    if (h1[i] > 0 && h0[i] > h1[i]) {
      double rho = h1[i] / h0[i];
      thins |= !(h1[i] + t * (h1[i] - h0[i]) > 0);
      step = fmin(step, (pow(rho, t) - 1) / (1 - 1 / rho));
    }
  return thins ? step : t;
}

/* u = u1 + (u1 - u0) * t: the secant predictor in log Lambda. */
static void predict(ehl_solver *s, N_Vector u, N_Vector u0, double t)
{
  if (t > 0)
    t = film_step(s, u, u0, t);
  N_VLinearSum(1.0 + t, u, -t, u0, u);
}

static int continuation(ehl_solver *s, double Lambda, double T,
                        ehl_result *res);

/* Cold starts from the near-dry guess at Lambda, 10 and 100 times lower,
 * each continued up to Lambda (with no fold retry of its own): EHL_SUCCESS
 * with *res the state reached, else EHL_ENOCONV; the work is added to
 * newton, krylov and steps */
static int near_dry_starts(ehl_solver *s, double Lambda, double T,
                           ehl_result *res, long *newton, long *krylov,
                           int *steps)
{
  ehl_result tmp;
  int rc = EHL_ENOCONV;
  for (double at = Lambda; at > Lambda / 150 && rc != EHL_SUCCESS;
       at /= 10) {
    int rc2;
    if (s->opt.tuning.verbose)
      fprintf(stderr, "ehl: a near-dry start at %g for Lambda = %g\n", at,
              Lambda);
    s->have_solution = 0;
    s->have_prev = 0;
    rc2 = ehl_solve(s, at, T, &tmp);
    *newton += tmp.newton_iterations;
    *krylov += tmp.krylov_iterations;
    ++*steps;
    if (rc2 == EHL_SUCCESS && at != Lambda) {
      rc2 = continuation(s, Lambda, T, &tmp); /* up: no fold retry */
      *newton += tmp.newton_iterations;
      *krylov += tmp.krylov_iterations;
      *steps += tmp.continuation_steps;
    }
    if (rc2 == EHL_SUCCESS) {
      *res = tmp;
      rc = EHL_SUCCESS;
    } else if (s->budget_hit || rc2 > 0) {
      break;
    }
  }
  return rc;
}

static int continuation(ehl_solver *s, double Lambda, double T,
                        ehl_result *res)
{
  N_Vector keep = NULL;
  double step = M_LN2, min_step = 0.01, t0 = now_s();
  int rc, steps = 0;
  long newton = 0, krylov = 0, failed_newton = 0;
  if (!s->have_solution && (s->graded ? s->opt.tuning.n >= 2 * GRADED_START_N &&
                                            s->opt.tuning.n % 2 == 0
                                      : s->opt.tuning.n > COARSE_START_N)) {
    rc = cold_start_from_coarse(s, Lambda, T, res);
    if (rc == EHL_SUCCESS || s->budget_hit) {
      res->wall_s = now_s() - t0;
      return rc;
    }
  }
  if (!s->have_solution) {
    double start = fmin(fmax(Lambda, START_MIN), START_MAX);
    s->have_prev = 0;
    if (s->opt.problem.substrate == EHL_THIN && start != Lambda) {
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
    /* a start Newton does not reach from the guess is tried again 10
     * times lower, down to START_MIN: the rigid guess misses the film of a
     * cavity that closes (P = 0.1: no convergence at Lambda = 1000 on any
     * grid, where a start at 100 continues up to 1e4) */
    for (double at = start; !s->have_solution; at /= 10) {
      rc = ehl_solve(s, at, T, res);
      newton += res->newton_iterations;
      krylov += res->krylov_iterations;
      steps++;
      if (rc != EHL_SUCCESS &&
          (rc > 0 || s->budget_hit || at / 10 < START_MIN))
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
    /* a remainder within LAND_STRETCH of the step is taken at once: the
     * steps of 10 from 0.0125 ended 1.25e-10 -> 1e-10 by a solve of its
     * own (one of the 201-node path's 12, one of the 401-node path's 5
     * at Lambda = 1e-12) */
    if (fabs(dl) > LAND_STRETCH * step)
      dl = dl > 0 ? step : -step;
    next = fabs(log(Lambda / L1) - dl) < 1e-12 ? Lambda : L1 * exp(dl);
    N_VScale(1.0, s->u, keep);
    if (s->have_prev && s->prev_Lambda != L1)
      predict(s, s->u, s->uprev, dl / log(L1 / s->prev_Lambda));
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
      if (failed_newton > 5L * s->opt.tuning.max_newton) {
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
  /* A branch that folds: continued down from START_MIN the solution can
   * end at a turning point above the target, where no state of that branch
   * is left to converge to, and the target lies on another branch that
   * comes from the dry limit (doc/model.md sec. 7: the incompressible
   * layer D = 1e-2, Lambda = 1e-6; the branch from 0.1 turns at 1.158e-6
   * on every grid, the near-dry one from 1e-7 turns at 1.93e-6).  A cold
   * start from the near-dry guess at the target, 10 and 100 times lower,
   * continued up to it.  The layer only (the model's dry_branches): the
   * thick substrate's stall near 2.5e-14 was not helped, its near-dry
   * starts at 1e-14 .. 1e-16 failing too (54 more cold starts); it was
   * Newton at the state's own precision (solver.c, state_converged). */
  if (rc == EHL_ENOCONV && !s->budget_hit && s->have_solution &&
      s->model->dry_branches && Lambda < s->sol_Lambda &&
      Lambda < START_MIN) {
    double from = s->sol_Lambda;
    if (s->opt.tuning.verbose)
      fprintf(stderr, "ehl: the branch continued down ends at %g above "
                      "Lambda = %g\n", from, Lambda);
    rc = near_dry_starts(s, Lambda, T, res, &newton, &krylov, &steps);
    if (rc != EHL_SUCCESS) { /* the branch's end, as before */
      N_VScale(1.0, keep, s->u);
      s->have_solution = 1;
      s->have_prev = 0;
      s->sol_Lambda = from;
      s->Lambda = from;
    }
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

static int near_dry_branch(ehl_solver *s, double Lambda, double T,
                           ehl_result *res)
{
  long newton = 0, krylov = 0;
  int steps = 0, rc;
  double t0 = now_s();
  if (!s->model->dry_branches || !(Lambda < START_MIN))
    return EHL_EINVAL;
  rc = near_dry_starts(s, Lambda, T, res, &newton, &krylov, &steps);
  res->newton_iterations = (int)newton;
  res->krylov_iterations = (int)krylov;
  res->continuation_steps = steps;
  res->wall_s = now_s() - t0;
  return rc;
}

int ehl_near_dry_branch(ehl_solver *s, double Lambda, double T,
                        ehl_result *res)
{
  return ehl_budgeted_call(s, near_dry_branch, Lambda, T, res);
}
