/* bench-thin.c -- the thin coating (Winkler, banded exact Newton) next to
 * the thick substrate (FFT Newton-Krylov) on the same grid sizes in one run:
 * time versus error at Lambda = 1e-4, 1, 1e4.
 *
 *   bench-thin [--quick]
 *
 * Each row is one cold solve (ehl_solve_continuation from the built-in
 * guess) on the default domain of its substrate; the time is the minimum
 * over repeats (repeated until 0.2 s are spent or 5 runs, FFTW speed.c
 * style).  The error of c is against the Richardson value of the two finest
 * grids of the same substrate in the same run.  ratio = thick time / thin
 * time at the same Lambda and n. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "ehl.h"

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct {
  double create_s, solve_s, c;
  int newton, krylov, steps, rc;
} row_t;

static row_t run(ehl_substrate sub, double Lambda, size_t n)
{
  row_t out = {INFINITY, INFINITY, NAN, 0, 0, 0, 0};
  double spent = 0;
  for (int rep = 0; rep < 5 && spent < 0.2; rep++) {
    ehl_options o;
    ehl_solver *s = NULL;
    ehl_result r;
    double t0 = now_s(), t1;
    ehl_options_default(&o);
    o.problem.substrate = sub;
    o.tuning.n = n;
    out.rc = ehl_solver_create(&o, Lambda, &s);
    t1 = now_s();
    if (out.rc)
      return out;
    out.rc = ehl_solve_continuation(s, Lambda, 0.0, &r);
    out.create_s = fmin(out.create_s, t1 - t0);
    out.solve_s = fmin(out.solve_s, now_s() - t1);
    spent += now_s() - t0;
    out.c = r.c.value;
    out.newton = r.newton_iterations;
    out.krylov = r.krylov_iterations;
    out.steps = r.continuation_steps;
    ehl_solver_free(s);
    if (out.rc)
      break;
  }
  return out;
}

#define MAXN 8

int main(int argc, char **argv)
{
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  const double lambdas[] = {1e-4, 1.0, 1e4};
  int levels = quick ? 3 : 4;
  time_t now = time(NULL);
  printf("# bench-thin: thin (Winkler, banded exact Jacobian, no FFT) vs "
         "thick (FFT Newton-Krylov) at equal n\n");
  printf("# version = %s\n# date = %s", ehl_version(), ctime(&now));
  printf("# n = n0, 2 n0, .. (%d sizes), n0 = the larger of the two "
         "substrates' ehl_grid_size_hint (both resolve the edge layers)\n",
         levels);
  printf("# time = min over repeats of create + cold solve, seconds\n");
  printf("# rel_err_c = |c - c_ref| / |c_ref|, c_ref = Richardson of the two "
         "finest n of the same substrate\n");
  printf("# ratio = thick solve_s / thin solve_s at the same Lambda and n\n");
  printf("%-9s %8s %8s %10s %10s %10s %7s %7s %6s %9s\n", "substrate,",
         "Lambda,", "n,", "create_s,", "solve_s,", "rel_err_c,", "newton,",
         "krylov,", "steps,", "ratio");
  for (int l = 0; l < 3; l++) {
    row_t rows[2][MAXN];
    double ref[2];
    ehl_options o;
    size_t nmin, hint_thin;
    int m = 0;
    ehl_options_default(&o);
    o.problem.substrate = EHL_THIN;
    hint_thin = ehl_grid_size_hint(&o, lambdas[l]);
    o.problem.substrate = EHL_THICK;
    nmin = ehl_grid_size_hint(&o, lambdas[l]);
    if (hint_thin > nmin)
      nmin = hint_thin;
    for (size_t n = nmin; m < levels && m < MAXN; n *= 2, m++) {
      rows[0][m] = run(EHL_THIN, lambdas[l], n);
      rows[1][m] = run(EHL_THICK, lambdas[l], n);
    }
    for (int k = 0; k < 2; k++)
      ref[k] = rows[k][m - 1].c + (rows[k][m - 1].c - rows[k][m - 2].c) / 3;
    for (int k = 0; k < 2; k++)
      for (int j = 0; j < m; j++) {
        row_t *r = &rows[k][j];
        printf("%-9s %8g, %7zu, %9.5f, %9.5f, %9.2e, %6d, %6d, %5d, %9.2f%s\n",
               k == 0 ? "thin," : "thick,", lambdas[l], nmin << j, r->create_s,
               r->solve_s, fabs(r->c - ref[k]) / fabs(ref[k]), r->newton,
               r->krylov, r->steps, rows[1][j].solve_s / rows[0][j].solve_s,
               r->rc ? "  FAILED" : "");
      }
  }
  return 0;
}
