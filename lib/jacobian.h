/* jacobian.h -- the Jacobian of reynolds.c's residual, shared by the banded
 * preconditioner (precond.c) and the dense Newton baseline (dense.c), so
 * the derivative formulas exist once.
 *
 * Flux row i (0 < i < n-1) depends on p_{i-1..i+1} directly and on the
 * nodal film h_{i-2..i+1}; h = x^2 - c - delta(p), so dh/dc = -1 and
 * dh/dp = -K (thick, eq. E) or +I (thin, eq. W).  The far-field rows 0 and
 * n-1 are p - p_far(c), the load row is the trapezoid weights / load. */
#ifndef EHL_JACOBIAN_H
#define EHL_JACOBIAN_H

#include <stddef.h>

#include "solver_impl.h"

/* Local derivatives of flux row i at (p, h): Fp[k] = dF_i/dp_{i-1+k},
 * Fh[k] = dF_i/dh_{i-2+k} (Fh[0] = 0 for i = 1); dF_i/dc = -sum Fh. */
void ehl_row_derivatives(const ehl_solver *s, const double *p,
                         const double *h, size_t i, double Fp[3],
                         double Fh[4]);

/* dense.c: the full (n+1) x (n+1) Jacobian at u, row-major (row i is
 * J + i (n+1)), exact influence coefficients for every |i-j|.  Fills
 * s->deltaj, s->hj at u. */
void ehl_dense_jacobian(ehl_solver *s, const double *u, double *J);

/* dense.c: Newton-Raphson with the dense Jacobian and an LU solve, from
 * the state in s->u until ehl_residual_excess <= rtol (the stopping test
 * of solver.c); each step keeps the film positive.  Returns
 * EHL_SUCCESS, EHL_ENOMEM, EHL_ERESIDUAL (h <= 0 at the start),
 * EHL_ELINSOLVE (singular LU) or EHL_ENOCONV, with s->errmsg set on
 * failure; *steps and *resid are the Newton steps taken and the final
 * relative residual.  s->u is left at the last iterate (the caller
 * restores it on failure). */
int ehl_dense_newton(ehl_solver *s, long *steps, double *resid);

#endif /* EHL_JACOBIAN_H */
