/* budget.c -- the parts of an error bar that grid refinement cannot see:
 * the truncation of the domain and the Newton tolerance (with round-off)
 * of the finest grid.  estimate.c adds them to the discretization error of
 * ehl_richardson, so that every bar is discretization + domain + solver.
 *
 * Domain.  Refinement on one domain converges to that domain's solution;
 * the truncated tails (doc/model.md sec. 4: p ~ |x|^-3, B's integrand
 * ~ x^-2, carried beyond the ends by the far-field terms) leave an error
 * that no n shows.  A second solve on a graded grid DOMAIN_FACTOR times
 * longer, with the same nodes where the two overlap (whole steps of the
 * map), differs from the first by that truncation, and by the quadrature
 * of the added tails (removed below).  The truncation error e(X) ~ X^-k,
 * k >= 1, so e(X) = (q(X') - q(X)) / (1 - (X/X')^k) <= |q(X') - q(X)| /
 * (1 - 1/DOMAIN_FACTOR).  The truncation is a property of the continuous
 * problem, to first order independent of the grid: the pair is solved on
 * the refinement's coarsest graded grid, where it is cheap.
 *
 * Solver.  Newton stops at a relative residual rtol (plus its round-off
 * level near dry).  With quadratic convergence the next Newton step is the
 * remaining error of the state, so its effect on each quantity is that
 * quantity's solver error; near dry, where the residual is round-off, the
 * step is round-off noise and its effect measures that noise.  The step is
 * solved by GMRES with the exact J*v and the solver's preconditioner. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sunlinsol/sunlinsol_spgmr.h>

#include "solver_impl.h"

#define DOMAIN_FACTOR EHL_DOMAIN_FACTOR
/* The extension's tails get refine nodes per step of the graded map, as
 * if the whole grid had TAIL_RESOLUTION intervals (at least 4), and once
 * more with twice that: their own quadrature error, which a single pair
 * cannot tell from truncation, falls like refine^-2, and Richardson on the
 * two removes it.  Measured at the coarsest level N = 200, Lambda = 1e-4,
 * where the truncation of A is -5e-12: the pair's A differs by -1.4e-9
 * with refine 4, -9.4e-11 with 16, -2.7e-11 with 32 (Richardson on 16 and
 * 32: -4.9e-12); at Lambda = 10 by 1.3e-5 and 8e-7 with 4 and 16. */
#define TAIL_RESOLUTION 1600
/* The thin coating's banded solves make 8x that cheap, and its torque-
 * free Omega at large Lambda, a cancellation (1 - 3A/B), needs it: thin,
 * Lambda = 1e5, Omega's domain part 6.8e-3 at 1600 (the pair's Omega
 * moving by 5.4e-2 and 1.3e-2 with 8 and 16 nodes per step). */
#define TAIL_RESOLUTION_THIN 12800
#define STEP_KRYLOV 30
#define STEP_RESTARTS 1
/* ... and with a whole-Jacobian preconditioner (dgetrf's LU, or HODLR to
 * ~1e-8 per row): one iteration is the Newton step, and near dry the
 * linear residual then stalls at its round-off, so the 61 iterations
 * allowed above all ran (Lambda = 1e-10: 61 of the 84 products on the
 * finest grid, 3201 nodes), changing the step only at that round-off */
#define STEP_KRYLOV_WHOLE 4
#define STEP_LINEAR_TOL 0.05
/* a quantity's solver error: this many times the next step's effect, plus
 * the rounding of the quantity itself */
#define STEP_SAFETY 2.0
#define ROUNDING 1e-13

int ehl_tail_refine(const ehl_solver *s)
{
  int r = (int)((s->kernel ? TAIL_RESOLUTION : TAIL_RESOLUTION_THIN) /
                 (s->n - 1));
  return r < 4 ? 4 : r;
}

int ehl_extended_options(const ehl_solver *s, int refine, ehl_options *o,
                         ehl_grid_spec *nodes)
{
  size_t N = s->n - 1;
  ehl_grid_spec g = {
      s->grid_Lambda,
      ehl_problem_length(&s->opt.problem, s->grid_Lambda),
      s->model,
      s->x_min,
      s->x_max,
      N,
      N,
      0,
      0,
      0,
      0,
      s->pin,
      s->pin_N,
      s->pin2_set,
      s->pin2};
  int rc;
  if (!s->graded)
    return EHL_EINVAL;
  rc = ehl_graded_extend(&g, DOMAIN_FACTOR, refine, nodes);
  if (rc != EHL_SUCCESS)
    return rc;
  *o = s->opt;
  o->tuning.n = ehl_graded_intervals(nodes);
  o->problem.x_min = s->x_min;
  o->problem.x_max = s->x_max;
  if (o->tuning.n > o->driver.max_n)
    o->driver.max_n = o->tuning.n;
  return s->kernel && o->tuning.n > EHL_GRADED_MAX_N ? EHL_EINVAL : EHL_SUCCESS;
}

/* GMRES (SUNDIALS SPGMR) on J d = -F at the state, right-preconditioned
 * by the solver's own preconditioner: a plain defect correction with the
 * banded preconditioner diverged on clustered grids (its A changed by
 * 1.5e-9 where the Newton step changes it by 1e-14) */
typedef struct {
  ehl_solver *s;
  const double *u;
} step_data;

static int step_atimes(void *data, N_Vector v, N_Vector z)
{
  step_data *d = data;
  ehl_jtimes(d->s, d->u, N_VGetArrayPointer(v), N_VGetArrayPointer(z));
  return 0;
}

static int step_psolve(void *data, N_Vector r, N_Vector z, sunrealtype tol,
                       int lr)
{
  step_data *d = data;
  (void)tol;
  (void)lr;
  N_VScale(1.0, r, z);
  return ehl_precond_solve(d->s, d->u, N_VGetArrayPointer(z)) ? -1 : 0;
}

int ehl_solver_step_effect(ehl_solver *s, ehl_result *next)
{
  step_data sd = {s, N_VGetArrayPointer(s->u)};
  N_Vector F = N_VClone(s->u), d = N_VClone(s->u), v = N_VClone(s->u);
  SUNLinearSolver ls = NULL;
  int rc = EHL_ENOMEM;
  if (!F || !d || !v)
    goto done;
  ls = SUNLinSol_SPGMR(d, SUN_PREC_RIGHT,
                       s->pc.dense ? STEP_KRYLOV_WHOLE : STEP_KRYLOV, s->ctx);
  if (!ls)
    goto done;
  rc = EHL_ELINSOLVE;
  if (ehl_residual(s, sd.u, N_VGetArrayPointer(F)) != 0)
    goto done;
  /* a fresh preconditioner at the state, unless it is a whole-Jacobian
   * LU (reused across Newton steps; GMRES absorbs that) */
  s->hj_valid = 0;
  if (!(s->pc.dense && s->pc.factored) && ehl_precond_setup(s, sd.u) != 0)
    goto done;
  s->hj_valid = 0;
  N_VScale(-1.0, F, v);
  N_VConst(0.0, d);
  if (SUNLinSolSetATimes(ls, &sd, step_atimes) ||
      SUNLinSolSetPreconditioner(ls, &sd, NULL, step_psolve) ||
      SUNLinSolSetScalingVectors(ls, s->uscale, s->fscale) ||
      SUNLinSol_SPGMRSetMaxRestarts(ls, s->pc.dense ? 0 : STEP_RESTARTS) ||
      SUNLinSolInitialize(ls))
    goto done;
  {
    N_Vector w = N_VClone(s->u);
    double fnorm;
    if (!w)
      goto done;
    N_VProd(F, s->fscale, w);
    fnorm = sqrt(N_VDotProd(w, w));
    N_VDestroy(w);
    /* a digit of the step is enough (STEP_SAFETY covers the rest); the
     * linear residual stalls at its round-off, a few hundredths of the
     * residual near dry: SUNLS_RES_REDUCED is then the answer */
    if (fnorm > 0) {
      int flag = SUNLinSolSolve(ls, NULL, d, v, STEP_LINEAR_TOL * fnorm);
      if (flag < 0)
        goto done;
    }
  }
  N_VLinearSum(1.0, s->u, 1.0, d, v);
  memset(next, 0, sizeof *next);
  ehl_quantities(s, N_VGetArrayPointer(v), next);
  rc = EHL_SUCCESS;
done:
  if (F && rc == EHL_SUCCESS) /* the work arrays describe the state again */
    ehl_residual(s, sd.u, N_VGetArrayPointer(F));
  s->hj_valid = 0;
  if (ls)
    SUNLinSolFree(ls);
  if (F)
    N_VDestroy(F);
  if (d)
    N_VDestroy(d);
  if (v)
    N_VDestroy(v);
  return rc;
}

/* The quantities of ehl_result that carry a budget.  The torque ones,
 * Omega, lambda and D, take their domain and solver parts from their own
 * values in the pair and the step, like the others: Omega = (Lambda/2)
 * (1 - 3A/B) cancels, and the tails move A and B alike (thin, Lambda =
 * 1e5: the linearized sum of A's and B's parts made Omega's bar 0.35%). */
static ehl_estimate *budgeted(ehl_result *r, int k)
{
  ehl_estimate *q[] = {&r->c,       &r->A,       &r->B,
                       &r->E,       &r->h_min,   &r->x_h_min,
                       &r->h0,      &r->p_max,   &r->x_p_max,
                       &r->outlet_offset, &r->inlet_width,
                       &r->x_rupture, &r->cavitated_length,
                       &r->Omega,   &r->lambda,  &r->D};
  return k < (int)(sizeof q / sizeof q[0]) ? q[k] : NULL;
}

/* The rounding of a quantity that is not relative to its value: a
 * position is read from the nodal values near an extremum or a crossing,
 * to a rounding of the pressure or film over its slope, whatever its
 * distance from 0; E and D are moments that cancel between the contact's
 * halves, to a rounding of their halves, O(1) in the contact's units.
 * Near dry these quantities are small (x_p_max 1.3e-10, E -4.1e-10 at
 * Lambda = 1e-12) and their bars relative to themselves fell below that
 * rounding: x_p_max +- 7.9e-15 (thin, 1e-10) scattered by 1.2e-13 over
 * finer grids, and E at 1e-13 (thick) by 3e-16, 4 to 7 times its bar,
 * between solver paths (doc/audit.md, finding 8).  The floors below are 8
 * and 20 times those scatters, in units of the contact's half-width. */
#define ROUNDING_POSITION 1e-12
#define ROUNDING_MOMENT 1e-14

static double rounding_floor(const ehl_result *r, const ehl_estimate *q)
{
  double b = r->contact_halfwidth > 1 ? r->contact_halfwidth : 1;
  if (q == &r->x_h_min || q == &r->x_p_max || q == &r->outlet_offset ||
      q == &r->inlet_width || q == &r->x_rupture)
    return ROUNDING_POSITION * b;
  if (q == &r->E || q == &r->D)
    return ROUNDING_MOMENT * b;
  return 0;
}

void ehl_budget_solver(ehl_result *res, const ehl_result *state,
                       const ehl_result *next)
{
  ehl_estimate *q;
  for (int k = 0; (q = budgeted(res, k)) != NULL; k++) {
    double step = fabs(budgeted((ehl_result *)next, k)->value -
                       budgeted((ehl_result *)state, k)->value);
    q->solver = isfinite(step) ? STEP_SAFETY * step + ROUNDING * fabs(q->value) +
                                     rounding_floor(res, q)
                               : NAN;
  }
}

void ehl_budget_domain(ehl_result *res, const ehl_result *base,
                       const ehl_result *ext, const ehl_result *ext2)
{
  ehl_estimate *q;
  for (int k = 0; (q = budgeted(res, k)) != NULL; k++) {
    double a = budgeted((ehl_result *)base, k)->value,
           d1 = budgeted((ehl_result *)ext, k)->value - a,
           d2 = budgeted((ehl_result *)ext2, k)->value - a;
    /* the tails' quadrature error ~ refine^-2 leaves the pair by
     * Richardson; a tenth of the correction stands for what it leaves */
    double t = d2 + (d2 - d1) / 3;
    q->domain = (fabs(t) + 0.1 * fabs(d2 - d1)) / (1 - 1 / DOMAIN_FACTOR);
    if (isnan(a) && isnan(d1 + d2))
      q->domain = 0; /* undefined on all (thin outlet_offset) */
  }
  /* a cavity to the domain's end (P = 0): the film downstream stays at
   * the cavity pressure, which is the ambient, and never reforms, so the
   * cavity's length is unbounded (x_max - x_rupture would be the domain's
   * length, not the cavity's) */
  if (base->cavitated_length.value == base->x_max - base->x_rupture.value) {
    ehl_estimate *q = &res->cavitated_length;
    q->value = INFINITY;
    q->discretization = q->domain = q->solver = 0;
  }
}

void ehl_budget_total(ehl_result *res)
{
  ehl_estimate *q;
  for (int k = 0; (q = budgeted(res, k)) != NULL; k++)
    q->error = q->discretization + q->domain + q->solver;
}
