/* inspect.c -- a solver's counters and the operators of one Newton step,
 * one at a time, through the public API (benchmarks time them; a solve
 * calls them itself).  Public states carry c itself; the solver's own
 * carry c - c_ref (solver_impl.h), converted here. */
#include <stdlib.h>
#include <string.h>

#include "solver_impl.h"

int ehl_solver_get_stats(const ehl_solver *s, ehl_solver_stats *st)
{
  if (!s || !st)
    return EHL_EINVAL;
  st->residual_evals = s->residual_evals;
  st->jv_evals = s->jv_evals;
  st->pc_setups = s->pc_setups;
  st->dense_pc = s->pc.dense;
  st->coarse_pc = s->coarse.m > 0;
  return EHL_SUCCESS;
}

int ehl_solver_get_state(const ehl_solver *s, double *u)
{
  if (!s || !u)
    return EHL_EINVAL;
  memcpy(u, N_VGetArrayPointer(s->u), s->n * sizeof(double));
  u[s->n] = ehl_state_c(s, N_VGetArrayPointer(s->u));
  return EHL_SUCCESS;
}

int ehl_solver_cold_state(ehl_solver *s, double Lambda, double *u)
{
  if (!s || !u || !ehl_inputs_valid(Lambda, 0.0))
    return EHL_EINVAL;
  ehl_initial_guess(s, Lambda, u);
  u[s->n] = ehl_state_c(s, u);
  return EHL_SUCCESS;
}

int ehl_solver_apply(ehl_solver *s, ehl_operator op, const double *u,
                     const double *in, double *out)
{
  size_t n;
  double *w;
  int rc = EHL_SUCCESS;
  if (!s || !u || (op != EHL_OP_PRECOND_SETUP && (!in || !out)) ||
      (op == EHL_OP_DEFLECTION && !s->kernel) || op < EHL_OP_RESIDUAL ||
      op > EHL_OP_PRECOND_SOLVE)
    return EHL_EINVAL;
  n = s->n;
  if (op == EHL_OP_DEFLECTION) {
    ehl_deflection(s, in, out);
    return EHL_SUCCESS;
  }
  if (!(w = malloc((n + 1) * sizeof *w)))
    return EHL_ENOMEM;
  memcpy(w, u, (n + 1) * sizeof *w);
  w[n] -= s->c_ref; /* the solver's state: c - c_ref */
  switch (op) {
  case EHL_OP_RESIDUAL:
    rc = ehl_residual(s, w, out) == 0 ? EHL_SUCCESS : EHL_ERESIDUAL;
    break;
  case EHL_OP_JTIMES:
    s->hj_valid = 0; /* J at this u, whatever point the film was last at */
    ehl_jtimes(s, w, in, out);
    break;
  case EHL_OP_PRECOND_SETUP:
    rc = ehl_precond_setup(s, w) == 0 ? EHL_SUCCESS : EHL_ELINSOLVE;
    break;
  default: /* EHL_OP_PRECOND_SOLVE */
    memcpy(out, in, (n + 1) * sizeof *out);
    rc = ehl_precond_solve(s, w, out) == 0 ? EHL_SUCCESS : EHL_ELINSOLVE;
    break;
  }
  free(w);
  return rc;
}
