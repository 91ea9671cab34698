/* t-coarse.c -- the two-level correction of the banded preconditioner
 * (coarse.c).
 *
 * 1. Galerkin property: after the coarse step, v - J Q v has no component
 *    left on the coarse space, R (v - J Q v) = 0, with J*v the FFT product
 *    of reynolds.c and R the hats built here from their nodes.  This checks
 *    the assembled R J P (row derivatives and K P, the latter a translate
 *    on the uniform grid and one deflection per hat on the clustered grid)
 *    against an independent path.
 * 2. The solution does not depend on the preconditioner: with and without
 *    the correction, c and B agree to the Newton tolerance.
 * 3. What it is for: a warm 5% step needs at most a third of the Krylov
 *    iterations of the band alone. */
#include <stdlib.h>
#include <string.h>

#include "solver_impl.h"
#include "tap.h"

static double randu(unsigned *seed)
{
  *seed = *seed * 1103515245u + 12345u;
  return (double)(*seed >> 8) / 16777216.0 - 0.5;
}

/* Hat a of the coarse space at node i, from its three nodes. */
static double hat_weight(const ehl_solver *s, int a, size_t i)
{
  const size_t *nd = s->coarse.node;
  double xl = s->x[nd[a]], xc = s->x[nd[a + 1]], xr = s->x[nd[a + 2]];
  double x = s->x[i];
  if (x <= xl || x >= xr)
    return 0.0;
  return x <= xc ? (x - xl) / (xc - xl) : (xr - x) / (xr - xc);
}

/* max |R v| over the hats and the c row. */
static double restricted_max(const ehl_solver *s, const double *v)
{
  double r = fabs(v[s->n]);
  for (int a = 0; a < s->coarse.m; a++) {
    double sum = 0.0;
    for (size_t i = 0; i < s->n; i++)
      sum += hat_weight(s, a, i) * v[i];
    r = fmax(r, fabs(sum));
  }
  return r;
}

static void galerkin(ehl_grid grid, size_t n, int hats, const char *what)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_result r;
  unsigned seed = 7u;
  ehl_options_default(&o);
  o.tuning.grid = grid;
  o.tuning.n = n;
  o.tuning.precond_coarse = hats;
  if (ehl_solver_create(&o, 1e-2, &s) != EHL_SUCCESS ||
      ehl_solve_continuation(s, 1e-2, 0.0, &r) != EHL_SUCCESS ||
      s->coarse.m < 2) {
    ok(0, "Galerkin %s: solve failed or no coarse space (m = %d)", what,
       s ? s->coarse.m : -1);
    ehl_solver_free(s);
    return;
  }
  size_t N = s->n + 1;
  double *u = ehl_solver_state(s), *v = malloc(N * sizeof(double));
  double rv = 0.0, rres = 0.0;
  s->hj_valid = 0;
  ehl_precond_setup(s, u);
  for (size_t i = 0; i < N; i++)
    v[i] = randu(&seed);
  rv = restricted_max(s, v);
  ehl_coarse_pre(s, u, v); /* v <- v - J Q v */
  rres = restricted_max(s, v);
  /* an identity up to round-off (measured: 3e-13 uniform, 1e-12 clustered) */
  ok(rres <= 1e-9 * rv,
     "Galerkin %s (%zu nodes, %d hats): |R (v - J Q v)| / |R v| = %.1e <= "
     "1e-9",
     what, s->n, s->coarse.m, rres / rv);
  free(v);
  ehl_solver_free(s);
}

static int solve_pair(size_t n, int hats, ehl_result *cold, ehl_result *warm)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = n;
  o.tuning.precond_coarse = hats;
  rc = ehl_solver_create(&o, 1e-2, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(s, 1e-2, 0.0, cold);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve(s, 1.05e-2, 0.0, warm);
  ehl_solver_free(s);
  return rc;
}

int main(void)
{
  ehl_result c0, w0, c1, w1;
  galerkin(EHL_GRID_UNIFORM, 4096, -1, "uniform grid, translates");
  galerkin(EHL_GRID_CLUSTERED, 8192, 32, "clustered grid, one hat each");

  if (solve_pair(32768, 0, &c0, &w0) != EHL_SUCCESS ||
      solve_pair(32768, -1, &c1, &w1) != EHL_SUCCESS) {
    ok(0, "band and two-level solves at n = 32768 converge");
    return tap_done();
  }
  ok(fabs(c1.c.value - c0.c.value) <= 1e-9 * fabs(c0.c.value) &&
         fabs(w1.B.value - w0.B.value) <= 1e-8 * fabs(w0.B.value),
     "same solution with and without the correction: c differs by %.1e, "
     "B (warm) by %.1e relative (Newton rtol 1e-10)",
     fabs(c1.c.value - c0.c.value) / fabs(c0.c.value),
     fabs(w1.B.value - w0.B.value) / fabs(w0.B.value));
  ok(3 * w1.krylov_iterations <= w0.krylov_iterations,
     "warm 5%% step at n = 32768: %d Krylov iterations with the correction, "
     "%d with the band alone (at most a third)",
     w1.krylov_iterations, w0.krylov_iterations);
  return tap_done();
}
