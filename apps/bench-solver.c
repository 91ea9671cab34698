/* bench-solver.c -- the Newton-Krylov solver: time, error, iterations and
 * grid size side by side, and the preconditioner's effect, in one run.
 *
 *   bench-solver [--quick]
 *
 * Prints a "# key = value" header and tables.  Error is against the
 * Richardson value of the two finest grids of the same run. */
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
  double create_s, cold_s, warm_s, c;
  int newton, krylov, warm_newton, warm_krylov, rc;
} run_t;

static run_t run(double Lambda, size_t n, int band)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_result r;
  run_t out = {0, 0, 0, NAN, 0, 0, 0, 0, 0};
  double t0 = now_s();
  ehl_options_default(&o);
  o.tuning.n = n;
  o.tuning.precond_band = band;
  out.rc = ehl_solver_create(&o, Lambda, &s);
  out.create_s = now_s() - t0;
  if (out.rc)
    return out;
  t0 = now_s();
  out.rc = ehl_solve_continuation(s, Lambda, 0.0, &r);
  out.cold_s = now_s() - t0;
  out.c = r.c.value;
  out.newton = r.newton_iterations;
  out.krylov = r.krylov_iterations;
  if (out.rc == 0) { /* a warm step of 5% in Lambda, as in a sweep */
    t0 = now_s();
    ehl_solve(s, Lambda * 1.05, 0.0, &r);
    out.warm_s = now_s() - t0;
    out.warm_newton = r.newton_iterations;
    out.warm_krylov = r.krylov_iterations;
  }
  ehl_solver_free(s);
  return out;
}

int main(int argc, char **argv)
{
  int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
  double lambdas[] = {0.01, 1.0, 100.0};
  size_t nmax = quick ? 16384 : 131072;
  time_t now = time(NULL);
  printf("# bench-solver: Newton-Krylov (KINSOL SPGMR + banded preconditioner)\n");
  printf("# version = %s\n# date = %s", ehl_version(), ctime(&now));
  printf("# cold = continuation from the built-in guess; warm = one 5%% step\n\n");
  for (int l = 0; l < 3; l++) {
    double L = lambdas[l];
    run_t rows[16];
    int m = 0;
    for (size_t n = 2048; n <= nmax; n *= 2)
      rows[m++] = run(L, n, 8);
    double ref = rows[m - 1].c + (rows[m - 1].c - rows[m - 2].c) / 3;
    printf("# Lambda = %g  (reference c = %.12g, Richardson of n = %zu, %zu)\n",
           L, ref, nmax / 2, nmax);
    printf("%8s %10s %10s %10s %6s %7s %8s %10s %6s %7s %10s\n", "n", "create_s",
           "cold_s", "rel_err_c", "newton", "krylov", "kry/newt", "warm_s",
           "w_newt", "w_kryl", "warm/cold");
    for (int k = 0; k < m; k++) {
      run_t *r = &rows[k];
      printf("%8zu %10.4f %10.4f %10.2e %6d %7d %8.2f %10.4f %6d %7d %10.3f%s\n",
             (size_t)2048 << k, r->create_s, r->cold_s, fabs(r->c - ref) / fabs(ref),
             r->newton, r->krylov, (double)r->krylov / r->newton, r->warm_s,
             r->warm_newton, r->warm_krylov, r->warm_s / r->cold_s,
             r->rc ? "  FAILED" : "");
    }
    printf("\n");
  }
  /* the preconditioner, side by side on one grid */
  printf("# preconditioner comparison, n = 8192 (band -1 = none)\n");
  printf("%8s %6s %10s %6s %7s %8s %10s\n", "Lambda", "band", "cold_s", "newton",
         "krylov", "kry/newt", "ratio");
  for (int l = 0; l < 3; l++) {
    int bands[] = {8, 32, 2, -1};
    double base = 0;
    for (int b = 0; b < 4; b++) {
      run_t r = run(lambdas[l], 8192, bands[b]);
      if (b == 0)
        base = r.cold_s;
      printf("%8g %6d %10.4f %6d %7d %8.2f %10.2f%s\n", lambdas[l], bands[b],
             r.cold_s, r.newton, r.krylov, (double)r.krylov / r.newton,
             r.cold_s / base, r.rc ? "  FAILED" : "");
    }
  }
  return 0;
}
