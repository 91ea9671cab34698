/* t-estimate.c -- the error bars of ehl_compute(): the four-grid rule of
 * estimate.c on sequences whose limit is known in closed form, then real
 * solves against grids 8x finer (their Richardson values and own bars). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "solver_impl.h"
#include "tap.h"

/* q on grids h, 2h, 4h, 8h of a + sum_k C[k] h^(k+1) (C[0] for h^1) */
static void sequence(double a, const double *C, int terms, double h,
                     double *q)
{
  for (int l = 0; l < 4; l++) {
    double hl = h * (1 << l);
    q[l] = a;
    for (int k = 0; k < terms; k++)
      q[l] += C[k] * pow(hl, k + 1);
  }
}

static void closed_forms(void)
{
  double q[4], a = 1.25, h = 1.0 / 256;
  ehl_estimate e;

  /* dx^2 + dx^3: Richardson leaves C3 dx^3 (1 - 7/3) behind, the
   * extrapolations converge at ratio 8 exactly, so the bar is 1.25 times
   * the true error */
  {
    double C[3] = {0.0, 0.7, -3.0};
    double truth;
    sequence(a, C, 3, h, q);
    ehl_richardson(q, 4, &e);
    truth = fabs(e.value - a);
    ok(fabs(e.error / truth - 1.25) < 1e-6,
       "dx^2 + dx^3: bar / true error = %.9f (1.25: the ratio-8 tail with "
       "the safety factor)", e.error / truth);
  }
  /* pure dx^2: the extrapolation is exact, the bar is round-off */
  {
    double C[2] = {0.0, 2.0};
    sequence(a, C, 2, h, q);
    ehl_richardson(q, 4, &e);
    ok(fabs(e.value - a) < 1e-14 && e.error <= 1e-12 &&
           e.error >= fabs(e.value - a),
       "pure dx^2: value - limit = %.1e, bar %.1e (round-off, covering)",
       e.value - a, e.error);
  }
  /* a chance cancellation: the dx^4 coefficient chosen so that R(n) =
   * R(n/2) (e1 = R(n) - R(n/2) is linear in it), while the true error is
   * not zero; the bar must still cover it */
  {
    double C[4] = {0.0, 1.0, 0.5, 0.0}, e0, e1, truth;
    sequence(a, C, 4, h, q);
    e0 = (4 * (q[0] - q[1]) - (q[1] - q[2])) / 3;
    C[3] = 1.0;
    sequence(a, C, 4, h, q);
    e1 = (4 * (q[0] - q[1]) - (q[1] - q[2])) / 3;
    C[3] = -e0 / (e1 - e0);
    sequence(a, C, 4, h, q);
    ehl_richardson(q, 4, &e);
    truth = fabs(e.value - a);
    ok(truth > 0 && e.error >= truth,
       "chance cancellation (R(n) - R(n/2) = %.0e): bar %.2e covers the "
       "true error %.2e (%.1fx)", (4 * (q[0] - q[1]) - (q[1] - q[2])) / 3,
       e.error, truth, e.error / truth);
  }
  /* first order (no asymptotic second-order pairs): the finest value with
   * the full difference as its bar */
  {
    double C[1] = {0.3};
    sequence(a, C, 1, h, q);
    ehl_richardson(q, 4, &e);
    ok(e.value == q[0] && e.error >= fabs(q[0] - a),
       "first order: finest value kept, bar %.2e >= true error %.2e",
       e.error, fabs(q[0] - a));
  }
}

/* ehl_compute at n against ehl_compute at 8n on the same domain: every
 * bar's discretization part covers the difference (with the reference's
 * own), the reference is the more accurate one, and those parts are not
 * far above the true errors.  (The domain part, the same for both, is
 * t-coverage's.) */
static double log_overstatement = 0.0;
static int overstatement_count = 0;

static void against_finer(ehl_substrate sub, double Lambda, size_t n)
{
  ehl_options o;
  ehl_result r, f;
  int rc_r, rc_f;
  const char *names[3] = {"c", "A", "B"};
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.grid = EHL_GRID_CLUSTERED;
  o.tuning.n = n;
  rc_r = ehl_compute(&o, Lambda, 0.0, &r);
  o.tuning.n = 8 * n;
  rc_f = ehl_compute(&o, Lambda, 0.0, &f);
  ok(rc_r == EHL_SUCCESS && rc_f == EHL_SUCCESS && r.error_levels == 4 &&
         f.error_levels == 4,
     "%s Lambda=%g: n = %zu and %zu solved, on %d and %d grids",
     sub == EHL_THIN ? "thin" : "thick", Lambda, n, 8 * n, r.error_levels,
     f.error_levels);
  if (rc_r != EHL_SUCCESS || rc_f != EHL_SUCCESS)
    return;
  for (int k = 0; k < 3; k++) {
    const ehl_estimate *a = k == 0 ? &r.c : k == 1 ? &r.A : &r.B;
    const ehl_estimate *b = k == 0 ? &f.c : k == 1 ? &f.A : &f.B;
    double diff = fabs(a->value - b->value);
    double ea = a->discretization + a->solver, eb = b->discretization + b->solver;
    ok(diff <= ea + eb && eb <= 0.25 * ea,
       "%s Lambda=%g n=%zu: %s bar %.2e covers |q - q(8n)| = %.2e (its "
       "bar %.1e, %.0fx smaller)", sub == EHL_THIN ? "thin" : "thick",
       Lambda, n, names[k], ea, diff, eb, ea / eb);
    log_overstatement += log(ea / (diff + eb));
    overstatement_count++;
  }
}

/* A refinement that does not converge (GMRES restricted to 2 vectors
 * stalls on the finer uniform grids with the band preconditioner alone)
 * leaves the estimate of the finest grid
 * that did, reported as EHL_EACCURACY, not as a failed call. */
static void refinement_fails(void)
{
  ehl_options o;
  ehl_result r, f;
  int rc;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_UNIFORM;
  o.tuning.krylov_dim = 2;
  o.tuning.precond_coarse = 0;
  o.driver.tol = 1e-10;
  rc = ehl_compute(&o, 1e-2, 0.0, &r);
  /* at tol 1e-10 the domain's truncation (8 L: 4.7e-7 on A) alone may
   * exceed tol, which ends the refinement as surely, with its own message */
  ok(rc == EHL_EACCURACY && r.converged && r.n < o.driver.max_n &&
         r.error_levels >= 3 &&
         (strstr(r.message, "did not converge") ||
          strstr(r.message, "whatever n")),
     "refinement failure: status %d, n = %zu < max_n, %d grids, \"%s\"", rc,
     r.n, r.error_levels, r.message);
  o.driver.tol = 1e-6; /* the same solver on the grids n to n/8 alone */
  o.tuning.n = r.n;
  rc = ehl_compute(&o, 1e-2, 0.0, &f);
  ok(rc == EHL_SUCCESS && fabs(r.c.value - f.c.value) <= 1e-9 &&
         fabs(r.B.value - f.B.value) <= 1e-9 * fabs(f.B.value),
     "refinement failure: c and B equal those of a fixed n = %zu "
     "(differences %.1e, %.1e)", r.n, r.c.value - f.c.value,
     r.B.value - f.B.value);
}

int main(void)
{
  closed_forms();
  against_finer(EHL_THICK, 100, 8192); /* A: a chance cancellation */
  against_finer(EHL_THICK, 1, 4096);
  against_finer(EHL_THICK, 1e-2, 8192);
  against_finer(EHL_THICK, 1e-3, 16384);
  against_finer(EHL_THIN, 1e-2, 16384);
  refinement_fails();
  {
    double g = exp(log_overstatement / overstatement_count);
    /* the three-grid rule alone was a median 8x above the true error */
    ok(g >= 1 && g <= 4,
       "bar / (|q - q(8n)| + its bar): geometric mean %.2f over %d "
       "(1 to 4)", g, overstatement_count);
  }
  return tap_done();
}
