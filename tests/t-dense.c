/* t-dense.c -- the dense Newton baseline against the Newton-Krylov solver
 * on the same grid (two independent linear algebras, one discrete system),
 * its Jacobian against the exact J*v of reynolds.c, and its failure
 * semantics. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jacobian.h"
#include "solver_impl.h"
#include "jv_check.h"
#include "tap.h"

#define N 512
#define RTOL 1e-12

static const char *name(ehl_substrate sub)
{
  return sub == EHL_THICK ? "thick" : "thin";
}

static int solve(ehl_substrate sub, ehl_method method, double Lambda,
                 ehl_result *r)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.method = method;
  o.tuning.n = N;
  o.tuning.rtol = RTOL;
  rc = ehl_solver_create(&o, Lambda, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(s, Lambda, 0.0, r);
  ehl_solver_free(s);
  return rc;
}

/* Both solutions pass the same test, relative flux imbalance <= rtol in
 * every cell; the imbalances add up over at most n cells, so each is within
 * n rtol (relative) of the exact discrete solution and the two within
 * 2 n rtol, above the floor n eps of the n-term sums behind c, A and B. */
static void agree(ehl_substrate sub, double Lambda)
{
  ehl_result nk, dense;
  double tol = 2.0 * N * RTOL + N * DBL_EPSILON;
  int rk = solve(sub, EHL_NEWTON_KRYLOV, Lambda, &nk);
  int rd = solve(sub, EHL_DENSE, Lambda, &dense);
  ok(rk == EHL_SUCCESS && rd == EHL_SUCCESS && nk.converged &&
         dense.converged,
     "%s Lambda=%g n=%d: both methods converge (Newton steps: NK %d, "
     "dense %d)", name(sub), Lambda, N, nk.newton_iterations,
     dense.newton_iterations);
  is_rel(dense.c.value, nk.c.value, tol,
         "%s Lambda=%g: c dense vs NK (2 n rtol + n eps)", name(sub), Lambda);
  is_rel(dense.A.value, nk.A.value, tol,
         "%s Lambda=%g: A dense vs NK (2 n rtol + n eps)", name(sub), Lambda);
  is_rel(dense.B.value, nk.B.value, tol,
         "%s Lambda=%g: B dense vs NK (2 n rtol + n eps)", name(sub), Lambda);
}

static double randu(unsigned *state)
{
  *state = *state * 1103515245u + 12345u;
  return ((*state >> 8) & 0xffffff) / (double)0x1000000 - 0.5;
}

/* (J v)_i two ways: the dense matrix row times v, and ehl_jtimes (FFT).
 * Each is a sum of at most n + 1 products, so they differ by at most
 * 2 (n + 1) eps (|J| |v|)_i (the FFT's O(eps log n) error is far inside). */
static void jacobian_times_v(ehl_substrate sub, double Lambda)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_result r;
  size_t n = N, M = n + 1;
  unsigned seed = 2385;
  double *J = malloc(M * M * sizeof(double)), *v = malloc(M * sizeof(double));
  double *Jv = malloc(M * sizeof(double)), *u, worst;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = n;
  ehl_solver_create(&o, Lambda, &s);
  ehl_solve_continuation(s, Lambda, 0.0, &r);
  u = ehl_solver_state(s);
  for (size_t i = 0; i < M; i++)
    v[i] = randu(&seed);
  ehl_dense_jacobian(s, u, J);
  s->hj_valid = 0;
  ehl_jtimes(s, u, v, Jv);
  worst = jv_error_eps(M, J, v, Jv);
  ok(worst <= 2.0 * (double)M,
     "%s Lambda=%g n=%zu: dense J v = ehl_jtimes v to %.1f eps (|J||v|)_i "
     "<= 2 (n+1) eps (two sums of n+1 terms)", name(sub), Lambda, n, worst);
  free(J);
  free(v);
  free(Jv);
  ehl_solver_free(s);
}

/* A dense solve that runs out of Newton steps restores the previous state,
 * reports EHL_ENOCONV with a message, and the solver still solves. */
static void failure_restores(void)
{
  ehl_options o;
  ehl_solver *good = NULL, *s = NULL;
  ehl_result r;
  size_t n = 256;
  double *saved = malloc((n + 1) * sizeof(double));
  int rc;
  ehl_options_default(&o);
  o.tuning.n = n;
  ehl_solver_create(&o, 1.0, &good);
  ehl_solve_continuation(good, 1.0, 0.0, &r);
  o.tuning.method = EHL_DENSE;
  o.tuning.max_newton =
      1; /* a converged state needs none, a new Lambda several */
  ehl_solver_create(&o, 1.0, &s);
  memcpy(ehl_solver_state(s), ehl_solver_state(good), (n + 1) * sizeof(double));
  rc = ehl_solve(s, 1.0, 0.0, &r);
  ok(rc == EHL_SUCCESS && r.newton_iterations == 0,
     "dense: a converged starting state needs no step (rc %d, %d steps)", rc,
     r.newton_iterations);
  memcpy(saved, ehl_solver_state(s), (n + 1) * sizeof(double));
  rc = ehl_solve(s, 3.0, 0.0, &r);
  ok(rc == EHL_ENOCONV && !r.converged && strstr(r.message, "dense") != NULL,
     "dense, max_newton = 1, Lambda 1 -> 3: EHL_ENOCONV (rc %d) with a "
     "message: \"%s\"", rc, r.message);
  ok(memcmp(saved, ehl_solver_state(s), (n + 1) * sizeof(double)) == 0,
     "dense: the failed solve restored the previous state exactly");
  rc = ehl_solve(s, 1.0, 0.0, &r);
  ok(rc == EHL_SUCCESS && r.converged,
     "dense: the solver still solves after the failure (rc %d)", rc);
  free(saved);
  ehl_solver_free(good);
  ehl_solver_free(s);
}

int main(void)
{
  static const double lambdas[] = {0.01, 1.0, 100.0};
  for (int sub = EHL_THICK; sub <= EHL_THIN; sub++)
    for (int l = 0; l < 3; l++)
      agree((ehl_substrate)sub, lambdas[l]);
  jacobian_times_v(EHL_THICK, 0.01);
  jacobian_times_v(EHL_THICK, 1.0);
  jacobian_times_v(EHL_THIN, 1.0);
  failure_restores();
  return tap_done();
}
