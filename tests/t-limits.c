/* t-limits.c -- the known limits of doc/model.md sec. 4: dry Hertz contact
 * as Lambda -> 0 (c -> c_dry from below, film ~ Lambda^(3/5)), and the
 * small-deformation (Skotheim-Mahadevan) laws at large Lambda, approached
 * with relative corrections that shrink as Lambda grows.  Thin coating: dry
 * limit c -> 1, p -> 1 - x^2. */
#include <math.h>
#include <stdlib.h>

#include "solver_impl.h"
#include "tap.h"

static int run(ehl_substrate sub, double Lambda, size_t n, ehl_result *r,
               ehl_solver **keep)
{
  ehl_options o;
  ehl_solver *s;
  int rc;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = n;
  ehl_solver_create(&o, Lambda, &s);
  rc = ehl_solve_continuation(s, Lambda, 0.0, r);
  if (keep)
    *keep = s;
  else
    ehl_solver_free(s);
  return rc;
}

static void dry_limit_thick(void)
{
  double L[] = {1e-1, 1e-2, 1e-3}, c[3], h0[3], c_dry = 0.5 + M_LN2;
  for (int k = 0; k < 3; k++) {
    ehl_result r;
    ok(run(EHL_THICK, L[k], 32768, &r, NULL) == EHL_SUCCESS,
       "thick Lambda=%g converges", L[k]);
    c[k] = r.c.value;
    h0[k] = r.h0.value;
  }
  ok(c[0] < c[1] && c[1] < c[2] && c[2] < c_dry,
     "c rises toward c_dry = 1/2 + ln 2 from below: %.6f < %.6f < %.6f < %.6f",
     c[0], c[1], c[2], c_dry);
  double slope = log(h0[1] / h0[2]) / log(10.0);
  ok(slope > 0.5 && slope < 0.7,
     "central film h(0) ~ Lambda^%.3f between 1e-3 and 1e-2 (theory 3/5, "
     "window 0.5..0.7 for pre-asymptotic corrections)", slope);
  slope = log((c_dry - c[1]) / (c_dry - c[2])) / log(10.0);
  ok(slope > 0.5 && slope < 0.7,
     "c_dry - c ~ Lambda^%.3f (the flat film sets it: 3/5)", slope);
}

static void large_lambda_thick(void)
{
  double L[] = {1e2, 1e3, 1e4}, ec[3], eA[3], eB[3];
  double k6 = pow(48.0, 1.0 / 6);
  for (int k = 0; k < 3; k++) {
    ehl_result r;
    double L23 = pow(L[k], 2.0 / 3);
    ok(run(EHL_THICK, L[k], 8192, &r, NULL) == EHL_SUCCESS,
       "thick Lambda=%g converges", L[k]);
    ec[k] = fabs(r.c.value / (-pow(48.0, -1.0 / 3) * L23) - 1);
    eA[k] = fabs(r.A.value / (k6 / 3 * M_PI * L23) - 1);
    eB[k] = fabs(r.B.value / (k6 * M_PI * L23) - 1);
    diag("Lambda=%g: relative deviation from the asymptotes c %.3e A %.3e "
         "B %.3e", L[k], ec[k], eA[k], eB[k]);
  }
  /* c's correction changes sign near Lambda = 100 (the deviation passes
   * through zero there), so its decay is asserted from 1e3 on */
  ok(ec[2] < ec[1] && ec[2] < 0.02,
     "c -> -48^(-1/3) Lambda^(2/3): deviation shrinks %.3f > %.3f from 1e3 "
     "to 1e4 (%.3f at 1e2)", ec[1], ec[2], ec[0]);
  ok(eA[2] < eA[1] && eA[1] < eA[0] && eA[2] < 0.1,
     "A -> (48^(1/6)/3) pi Lambda^(2/3): deviation shrinks %.3f > %.3f > %.3f",
     eA[0], eA[1], eA[2]);
  ok(eB[2] < eB[1] && eB[1] < eB[0] && eB[2] < 0.1,
     "B -> 48^(1/6) pi Lambda^(2/3): deviation shrinks %.3f > %.3f > %.3f",
     eB[0], eB[1], eB[2]);
}

static void dry_limit_thin(void)
{
  ehl_result r;
  ehl_solver *s = NULL;
  double c_prev = 0.0;
  double L[] = {1e-1, 1e-2, 1e-3};
  for (int k = 0; k < 3; k++) {
    ok(run(EHL_THIN, L[k], 16384, &r, k == 2 ? &s : NULL) == EHL_SUCCESS,
       "thin Lambda=%g converges", L[k]);
    ok(r.c.value > c_prev && r.c.value < 1.0,
       "thin c=%.6f rises toward 1 from below", r.c.value);
    c_prev = r.c.value;
  }
  /* p -> 1 - x^2 away from the boundary layers (width ~ Lambda^(1/2)) */
  double *u = ehl_solver_state(s), worst = 0.0;
  for (size_t i = 0; i < s->n; i++)
    if (fabs(s->x[i]) < 0.8)
      worst = fmax(worst, fabs(u[i] - (1 - s->x2[i])));
  ok(worst < 0.01, "thin Lambda=1e-3: |p - (1 - x^2)| = %.2e < 0.01 on "
     "|x| < 0.8 (film ~ Lambda^(1/2) = 0.03 shifts p by less)", worst);
  ehl_solver_free(s);
}

int main(void)
{
  dry_limit_thick();
  large_lambda_thick();
  dry_limit_thin();
  return tap_done();
}
