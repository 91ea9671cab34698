/* t-coverage.c -- the error bars cover the truth (the error budget of
 * budget.c and estimate.c: discretization + domain + solver).
 *
 * At 16 (Lambda, substrate) points from 1e-8 to 1e6, among them the
 * truncation-sensitive Lambda = 10, 100 and 1e4, the thin coating's
 * 3.16e-6 (an E bias of 4.8e-5 once) and c's zero near 4.62, the default
 * solve (the command line's: graded grid, tol 1e-6) is compared with a
 * reference on a grid 4x finer AND a domain 4x longer, which sees the
 * discretization and the truncation the default's bar must cover.  Over
 * c, A, B, E, h_min, h0 and the places and extrema read between the nodes
 * (x_h_min, p_max, x_p_max, outlet_offset, inlet_width; where defined)
 * and those of the torque balance (Omega, lambda, D):
 *   - the bar covers |q - q_ref| (with the reference's own bar) in every
 *     value (h_min at 4.62 missed by 1.12x until its Richardson cap went
 *     from 8 to 4, estimate.c), and the worst miss ratio is printed;
 *   - the median bar of c, A, B, E, h_min and h0 is at most 10x the
 *     difference (or the reference's bar, where the difference is below
 *     it): bars are not inflated.  That of the places is printed.
 * The thick points stop at 1e-6: the 4x finer reference of a smaller
 * Lambda (default n >= 2400) exceeds EHL_GRADED_MAX_N. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ehl.h"
#include "tap.h"

#define NQ 14
#define NQ_TIGHT 6 /* c .. h0: their bars are asked not to be inflated */

static const struct {
  ehl_substrate sub;
  double Lambda;
} points[] = {
    {EHL_THICK, 1e-6}, {EHL_THICK, 1e-4}, {EHL_THICK, 1e-2},
    {EHL_THICK, 1},    {EHL_THICK, 4.62}, {EHL_THICK, 10},
    {EHL_THICK, 100},  {EHL_THICK, 1e4},  {EHL_THICK, 1e6},
    {EHL_THIN, 1e-8},  {EHL_THIN, 3.16e-6}, {EHL_THIN, 1e-4},
    {EHL_THIN, 1e-2},  {EHL_THIN, 4.62},  {EHL_THIN, 100},
    {EHL_THIN, 1e6},
};

static const char *names[NQ] = {"c",       "A",       "B",      "E",
                                "h_min",   "h0",      "x_h_min", "p_max",
                                "x_p_max", "outlet",  "inlet",
                                "Omega",   "lambda",  "D"};

static const ehl_estimate *quantity(const ehl_result *r, int k)
{
  const ehl_estimate *q[NQ] = {&r->c,       &r->A,       &r->B,
                               &r->E,       &r->h_min,   &r->h0,
                               &r->x_h_min, &r->p_max,   &r->x_p_max,
                               &r->outlet_offset, &r->inlet_width,
                               &r->Omega,   &r->lambda,  &r->D};
  return q[k];
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(void)
{
  enum { NP = sizeof points / sizeof points[0] };
  double ratio[NP * NQ], loose[NP * NQ], worst_miss = 0.0;
  int covered = 0, values = 0, tight = 0, nloose = 0, solved = 1;
  for (int i = 0; i < NP; i++) {
    ehl_options o;
    ehl_result r, f;
    int rc, rf;
    ehl_options_default(&o);
    o.problem.substrate = points[i].sub;
    o.tuning.grid = EHL_GRID_GRADED;
    rc = ehl_compute(&o, points[i].Lambda, 0.0, &r);
    o.tuning.n = 4 * r.n;
    o.problem.x_min = 4 * r.x_min;
    o.problem.x_max = 4 * r.x_max;
    rf = rc == EHL_SUCCESS ? ehl_compute(&o, points[i].Lambda, 0.0, &f)
                           : rc;
    solved = solved && rc == EHL_SUCCESS && rf == EHL_SUCCESS;
    if (rc != EHL_SUCCESS || rf != EHL_SUCCESS) {
      diag("%s Lambda=%g: status %d, reference %d (%s%s)",
           o.problem.substrate == EHL_THIN ? "thin" : "thick", points[i].Lambda,
           rc, rf, r.message, f.message);
      continue;
    }
    for (int k = 0; k < NQ; k++) {
      const ehl_estimate *a = quantity(&r, k), *b = quantity(&f, k);
      double diff = fabs(a->value - b->value);
      int cover;
      if (isnan(a->value) && isnan(b->value))
        continue; /* not defined here (no outlet constriction, no inlet
                     layer): both say so */
      cover = diff <= a->error + b->error;
      double miss = diff / (a->error + b->error);
      covered += cover;
      values++;
      if (k < NQ_TIGHT)
        ratio[tight++] = a->error / fmax(diff, b->error);
      else
        loose[nloose++] = a->error / fmax(diff, b->error);
      worst_miss = fmax(worst_miss, miss);
      diag("%s Lambda=%-8g n %5zu %-6s %+.12e bar %.1e (disc %.1e dom "
           "%.1e sol %.1e) |q - q_ref| %.1e (ref bar %.1e)%s",
           o.problem.substrate == EHL_THIN ? "thin" : "thick", points[i].Lambda,
           r.n, names[k], a->value, a->error, a->discretization, a->domain,
           a->solver, diff, b->error, cover ? "" : "  MISSED");
    }
  }
  ok(solved, "all %d default solves and their references succeed", NP);
  ok(values > 0 && covered == values,
     "bars cover |q - q_ref| in %d of %d values (all)", covered,
     values);
  ok(values > 0 && worst_miss <= 1,
     "no bar misses: worst |q - q_ref| / bars = %.2f (at most 1)",
     worst_miss);
  qsort(ratio, (size_t)tight, sizeof ratio[0], cmp);
  ok(tight > 0 && ratio[tight / 2] <= 10,
     "c, A, B, E, h_min, h0: median bar / max(|q - q_ref|, ref bar) = %.2f "
     "(at most 10)", tight ? ratio[tight / 2] : NAN);
  /* the places read between nodes converge at a steady ratio only from
   * n/8 = 400 or so: from the default's n/8 = 200 their bars are loose */
  qsort(loose, (size_t)nloose, sizeof loose[0], cmp);
  diag("x_h_min, p_max, x_p_max, outlet, inlet, Omega, lambda, D: median "
       "bar / max(|q - "
       "q_ref|, ref bar) = %.2f over %d values", nloose ? loose[nloose / 2]
       : NAN, nloose);
  return tap_done();
}
