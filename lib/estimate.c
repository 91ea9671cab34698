/* estimate.c -- numbers with error bars: solves on grids n, n/2, n/4 of one
 * domain, the observed order, Richardson extrapolation, automatic refinement
 * to a requested tolerance, and the torque post-processing of FORMULATION.md
 * section 3. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "solver_impl.h"

#define LEVELS 3

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void ehl_apply_torque(ehl_result *r, double T)
{
  int thick = r->substrate == EHL_THICK;
  double L = r->Lambda, A = r->A.value, B = r->B.value;
  double kT = thick ? 6 * M_PI : 16.0, kE = thick ? 2 / M_PI : 0.75;
  double dA = -1.5 * L / B, dB = 0.5 * L * (3 * A - kT * T) / (B * B);
  r->T = T;
  r->Omega.value = 0.5 * L * (1 - (3 * A - kT * T) / B);
  r->Omega.error = fabs(dA) * r->A.error + fabs(dB) * r->B.error;
  r->lambda.value = L - r->Omega.value;
  r->lambda.error = r->Omega.error;
  r->D.value = kE * r->E.value + T;
  r->D.error = kE * r->E.error;
}

/* Combine a quantity from grids n (q[0]), n/2 (q[1]), n/4 (q[2]).  A
 * second-order scheme has error ~ C dx^2: with an observed order near 2 the
 * Richardson value q0 + (q0 - q1)/3 is reported; otherwise q0 with the full
 * difference |q0 - q1| as its error. */
static double combine(const double *q, int levels, ehl_estimate *out)
{
  double d01 = q[0] - q[1], order = 0.0;
  if (levels >= 3) {
    double d12 = q[1] - q[2];
    if (d01 != 0 && d12 != 0 && d01 * d12 > 0)
      order = log2(fabs(d12 / d01));
  }
  if (order > 1.6 && order < 2.6) {
    /* Richardson on (n, n/2) and on (n/2, n/4): their difference,
     * (4 d01 - d12) / 3, is the error of the coarser extrapolation and so
     * bounds that of the finer one */
    double d12 = q[1] - q[2];
    out->value = q[0] + d01 / 3;
    out->error = fabs(4 * d01 - d12) / 3;
  } else {
    out->value = q[0];
    out->error = levels >= 3 ? fmax(fabs(d01), 0.5 * fabs(q[1] - q[2]))
                             : fabs(d01);
  }
  /* the solver tolerance and round-off bound what refinement can show */
  out->error += 1e-13 * fabs(q[0]);
  return order;
}

static void combine_levels(ehl_result *lv, int levels, ehl_result *out)
{
  double q[LEVELS];
#define COMBINE(field)                                                       \
  do {                                                                       \
    for (int k = 0; k < levels; k++)                                         \
      q[k] = lv[k].field.value;                                              \
    combine(q, levels, &out->field);                                         \
  } while (0)
  COMBINE(A);
  COMBINE(B);
  COMBINE(E);
  COMBINE(h_min);
  COMBINE(x_h_min);
  COMBINE(h0);
  COMBINE(p_max);
  COMBINE(x_p_max);
  COMBINE(outlet_offset);
  COMBINE(inlet_width);
#undef COMBINE
  for (int k = 0; k < levels; k++)
    q[k] = lv[k].c.value;
  out->observed_order = combine(q, levels, &out->c);
}

static double worst_relative_error(const ehl_result *r)
{
  double e = r->c.error / fmax(fabs(r->c.value), 1.0);
  e = fmax(e, r->A.error / fabs(r->A.value));
  e = fmax(e, r->B.error / fabs(r->B.value));
  return isfinite(e) ? e : INFINITY;
}

/* The first grid of the automatic refinement: its coarsest level (n/4)
 * must resolve the edge boundary layers, of width ~ Lambda^(2/5) (thick) or
 * Lambda^(1/2) (thin) (FORMULATION.md sec. 4), with about eight points. */
static size_t starting_size(const ehl_options *o, double Lambda)
{
  size_t n = 4 * ehl_grid_size_hint(o, Lambda);
  return n < o->max_n ? n : o->max_n;
}

size_t ehl_grid_size_hint(const ehl_options *opts, double Lambda)
{
  ehl_options o;
  double width, coarse;
  size_t n;
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  if (!(Lambda > 0) || !isfinite(Lambda))
    return 0;
  width = fmin(1.0, pow(Lambda, o.substrate == EHL_THICK ? 0.4 : 0.5));
  coarse = 2 * ehl_domain_halfwidth(&o, Lambda) / (width / 8);
  n = o.substrate == EHL_THICK ? 512 : 256;
  while (n < coarse && n < ((size_t)1 << 24))
    n *= 2;
  return n;
}

/* Solve on s: from the next coarser grid's state if given, else (or if that
 * fails) by continuation from a cold start. */
static int solve_level(ehl_solver *s, ehl_solver *coarse, double Lambda,
                       double T, ehl_result *res)
{
  if (coarse && ehl_solver_guess_from(s, coarse) == EHL_SUCCESS &&
      ehl_solve(s, Lambda, T, res) == EHL_SUCCESS)
    return EHL_SUCCESS;
  /* Near dry the coarser grid's c can be off by more than the film itself
   * (at Lambda = 1e-8: 2.8e-4 against 1.6e-5), so Newton from its state
   * meets h <= 0.  Both grids resolve a thicker film: hand over at
   * 10, 100, 1000 times Lambda and continue down on the finer grid, which
   * costs a few steps instead of a whole continuation from Lambda = 0.1. */
  for (double up = 10; coarse && up <= 1000 && Lambda * up < 0.1 &&
                       !s->budget_hit && !coarse->budget_hit;
       up *= 10) {
    ehl_result tmp;
    if (ehl_solve_continuation(coarse, Lambda * up, T, &tmp) != EHL_SUCCESS)
      break;
    if (ehl_solver_guess_from(s, coarse) == EHL_SUCCESS &&
        ehl_solve(s, Lambda * up, T, &tmp) == EHL_SUCCESS)
      return ehl_solve_continuation(s, Lambda, T, res);
  }
  if (s->budget_hit)
    return EHL_ENOCONV; /* res holds the message of the spent budget */
  s->have_solution = 0;
  return ehl_solve_continuation(s, Lambda, T, res);
}

int ehl_compute(const ehl_options *opts, double Lambda, double T,
                ehl_result *res, ehl_solver **finest)
{
  ehl_options o;
  ehl_solver *s[LEVELS] = {NULL, NULL, NULL};
  ehl_result lv[LEVELS];
  double t0 = now_s();
  int rc = EHL_SUCCESS, levels, automatic, steps = 0;
  size_t n;
  long budget, limit;

  if (finest)
    *finest = NULL;
  if (!res)
    return EHL_EINVAL;
  memset(res, 0, sizeof *res);
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  {
    const char *bad = !ehl_inputs_valid(Lambda, 0.0) ? "Lambda must be in (0, 1e12]"
                      : !ehl_inputs_valid(1.0, T)      ? "T must be in [-1e6, 1e6]"
                      : !(o.tol > 0) || !(o.tol < 1)   ? "tol must be in (0, 1)"
                      : o.n != 0 && o.n < 32           ? "n must be 0 or >= 32"
                      : o.max_n < 64                   ? "max_n must be >= 64"
                      : o.max_convolutions < 0 ? "max_convolutions must be >= 0"
                                                       : NULL;
    if (bad) {
      snprintf(res->message, sizeof res->message, "%s", bad);
      return EHL_EINVAL;
    }
  }
  budget = limit = ehl_work_limit(&o); /* one budget for every grid */
  automatic = o.n == 0;
  n = automatic ? starting_size(&o, Lambda) : o.n;
  if (!automatic)
    o.max_n = n; /* the finest grid of the call: its solvers plan for it */
  levels = n / 4 >= 16 ? 3 : 2; /* every level has >= 16 points */
  if (o.grid_ref_n == 0) /* one node pattern for the whole refinement */
    o.grid_ref_n = n >> (levels - 1);

  /* coarsest first: each finer grid starts from the coarser solution.  A
   * coarse level that does not converge (too few points for the boundary
   * layers) is dropped with everything coarser; the estimate then rests on
   * the levels left, and on none if only the finest remains. */
  for (int k = levels - 1; k >= 0; k--) {
    ehl_options ok = o;
    ok.n = n >> k;
    rc = ehl_solver_create(&ok, Lambda, &s[k]);
    if (rc != EHL_SUCCESS)
      goto fail;
    s[k]->budget = &budget;
    rc = solve_level(s[k], k + 1 < levels ? s[k + 1] : NULL, Lambda, T, &lv[k]);
    steps += lv[k].continuation_steps;
    if (rc != EHL_SUCCESS && k > 0 && rc < 0 && !s[k]->budget_hit) {
      for (int j = k; j < levels; j++) {
        ehl_solver_free(s[j]);
        s[j] = NULL;
      }
      levels = k;
      continue;
    }
    if (rc != EHL_SUCCESS) {
      *res = lv[k];
      goto fail;
    }
  }
  if (levels < 2) {
    *res = lv[0];
    rc = EHL_ENOCONV;
    snprintf(res->message, sizeof res->message,
             "the grid n/2 = %zu for the error estimate did not converge: "
             "use a larger n", n / 2);
    goto fail;
  }
  for (;;) {
    *res = lv[0];
    combine_levels(lv, levels, res);
    if (!automatic || worst_relative_error(res) <= o.tol)
      break;
    if (2 * n > o.max_n) {
      rc = EHL_EACCURACY;
      snprintf(res->message, sizeof res->message,
               "estimated relative error %.1e > tol %.1e on the finest "
               "allowed grid n = %zu",
               worst_relative_error(res), o.tol, n);
      break;
    }
    /* refine: drop the coarsest level, add 2n from the n solution */
    ehl_solver_free(s[levels - 1]);
    for (int k = levels - 1; k > 0; k--) {
      s[k] = s[k - 1];
      lv[k] = lv[k - 1];
    }
    n *= 2;
    {
      ehl_options ok = o;
      ok.n = n;
      s[0] = NULL;
      rc = ehl_solver_create(&ok, Lambda, &s[0]);
      if (rc != EHL_SUCCESS)
        goto fail;
      s[0]->budget = &budget;
      rc = solve_level(s[0], s[1], Lambda, T, &lv[0]);
      steps += lv[0].continuation_steps;
      if (rc != EHL_SUCCESS) {
        *res = lv[0];
        goto fail;
      }
    }
  }
  ehl_apply_torque(res, T);
  res->converged = 1;
  res->continuation_steps = steps;
  res->n = n;
  res->wall_s = now_s() - t0;
  res->total_convolutions = limit - budget;
  if (finest) {
    s[0]->budget = NULL; /* the call's budget ends with it */
    *finest = s[0];
    s[0] = NULL;
  }
  for (int k = 0; k < levels; k++)
    ehl_solver_free(s[k]);
  return rc;
fail:
  res->converged = 0;
  res->wall_s = now_s() - t0;
  res->total_convolutions = limit - budget;
  if (!res->message[0])
    snprintf(res->message, sizeof res->message, "%s", ehl_strerror(rc));
  for (int k = 0; k < levels; k++)
    ehl_solver_free(s[k]);
  return rc;
}
