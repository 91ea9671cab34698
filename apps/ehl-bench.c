/* ehl-bench.c -- "fast and accurate", shown side by side in one run:
 * work-precision of Newton-Krylov against the dense Newton baseline,
 * scaling with n, the cost of a solve in convolutions, and the parallel
 * sweep's speed-up.
 *
 *   ehl-bench [--quick] [--csv DIR] [--markdown FILE] [--plot FILE.png]
 *             [--gnuplot PROG]
 *
 * Prints a "# key = value" header and tables; --csv writes each table as
 * DIR/<name>.csv, --markdown the report (doc/performance.md in "make
 * bench"), --plot the time-versus-error plot through gnuplot.  Every solve
 * runs in a forked child with a time limit, which also gives its peak
 * memory.  Errors are against the Richardson value of the two finest grids
 * of the same run. */
#define _POSIX_C_SOURCE 200809L /* popen */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_table.h"
#include "blas_threads.h"
#include "bench_util.h"
#include "ehl.h"

#define DENSE_LIMIT_S 30.0 /* longest dense solve we run */
#define TARGET_ERR 1e-6    /* the equal-error point */
#define MAX_GRIDS 16

static struct {
  int quick;
  const char *csv, *markdown, *plot, *gnuplot;
  FILE *md;
} cfg;

/* ---- one cold solve per child: work-precision rows ---------------------- */

typedef struct {
  double Lambda;
  ehl_method method;
  size_t n;
  int rc, reps, newton, krylov, skipped, timed_out;
  double create_min, cold_min, cold_med, c, A, B, err, step_s;
  long conv, peak_kb;
} wp_row;

static void wp_child(void *arg, void *out)
{
  const wp_row *in = arg;
  wp_row *r = out;
  bench_samples cold = {{0}, 0}, create = {{0}, 0};
  int max_reps = cfg.quick ? 3 : 5;
  double total = 0.0, min_total = cfg.quick ? 0.3 : 1.0;
  *r = *in;
  while (cold.count < max_reps && (cold.count == 0 || total < min_total)) {
    ehl_options o;
    ehl_solver *s = NULL;
    ehl_result res;
    double t0 = bench_now(), t1;
    ehl_options_default(&o);
    o.tuning.n = in->n;
    o.tuning.method = in->method;
    r->rc = ehl_solver_create(&o, in->Lambda, &s);
    t1 = bench_now();
    if (r->rc == EHL_SUCCESS)
      r->rc = ehl_solve_continuation(s, in->Lambda, 0.0, &res);
    bench_add(&create, t1 - t0);
    bench_add(&cold, bench_now() - t1);
    total += bench_now() - t0;
    ehl_solver_free(s);
    if (r->rc != EHL_SUCCESS)
      return;
    r->c = res.c.value;
    r->A = res.A.value;
    r->B = res.B.value;
    r->newton = res.newton_iterations;
    r->krylov = res.krylov_iterations;
    r->conv = res.convolutions;
  }
  r->reps = cold.count;
  r->create_min = bench_min(&create);
  r->cold_min = bench_min(&cold);
  r->cold_med = bench_median(&cold);
  r->step_s = r->cold_min / r->newton;
}

static void run_wp(wp_row *r)
{
  long base;
  unsigned limit = cfg.quick ? 60 : 300;
  if (bench_in_child(wp_child, r, r, sizeof *r, limit, &r->peak_kb, &base,
                     &r->timed_out) != 0 && r->rc == EHL_SUCCESS)
    r->rc = EHL_EEXTERNAL;
}

/* the two finest converged NK grids give the reference (Richardson) */
static double reference_c(const wp_row *nk, int m)
{
  int f = m - 1;
  while (f > 0 && nk[f].rc != EHL_SUCCESS)
    f--;
  if (f < 1 || nk[f - 1].rc != EHL_SUCCESS)
    return NAN;
  return nk[f].c + (nk[f].c - nk[f - 1].c) / 3;
}

typedef struct {
  double Lambda;
  int m_nk, m_dense;
  wp_row nk[MAX_GRIDS], dense[MAX_GRIDS];
  double ref;
} wp_set;

static void work_precision(wp_set *sets, int nsets)
{
  for (int l = 0; l < nsets; l++) {
    wp_set *w = &sets[l];
    size_t n0 = w->Lambda < 1e-3 ? 16384 : 512;
    size_t n1 = w->Lambda < 1e-3 ? (cfg.quick ? 65536 : 131072)
                                 : (cfg.quick ? 16384 : 131072);
    double predicted = 0.0;
    w->m_nk = w->m_dense = 0;
    for (size_t n = n0; n <= n1 && w->m_nk < MAX_GRIDS; n *= 2) {
      wp_row *r = &w->nk[w->m_nk++];
      memset(r, 0, sizeof *r);
      r->Lambda = w->Lambda;
      r->method = EHL_NEWTON_KRYLOV;
      r->n = n;
      run_wp(r);
      fprintf(stderr, "ehl-bench: NK    Lambda %-6g n %-7zu %.3f s rc %d\n",
              w->Lambda, n, r->cold_min, r->rc);
      /* dense on the same grid while a solve stays under the limit: the
       * next n costs 8 times the last (n^3) */
      if (predicted > DENSE_LIMIT_S || n > 4096 || w->Lambda < 1e-3)
        continue;
      r = &w->dense[w->m_dense++];
      memset(r, 0, sizeof *r);
      r->Lambda = w->Lambda;
      r->method = EHL_DENSE;
      r->n = n;
      run_wp(r);
      fprintf(stderr, "ehl-bench: dense Lambda %-6g n %-7zu %.3f s rc %d\n",
              w->Lambda, n, r->cold_min, r->rc);
      predicted = r->rc == EHL_SUCCESS ? 8 * r->cold_min : INFINITY;
      if (cfg.quick && n >= 1024)
        predicted = INFINITY;
    }
    w->ref = reference_c(w->nk, w->m_nk);
    for (int k = 0; k < w->m_nk; k++)
      w->nk[k].err = fabs(w->nk[k].c - w->ref) / fabs(w->ref);
    for (int k = 0; k < w->m_dense; k++)
      w->dense[k].err = fabs(w->dense[k].c - w->ref) / fabs(w->ref);
  }
}

static void wp_table(const wp_set *sets, int nsets)
{
  static const char *const cols[] = {
      "Lambda", "method", "n", "create_s", "solve_min_s", "solve_med_s",
      "reps", "rel_err_c", "newton", "krylov", "s_per_newton", "peak_MB",
      "status"};
  bench_table t;
  table_begin(&t, cfg.csv, "work_precision", cfg.md, 13, cols);
  for (int l = 0; l < nsets; l++)
    for (int d = 0; d < 2; d++) {
      const wp_row *rows = d ? sets[l].dense : sets[l].nk;
      int m = d ? sets[l].m_dense : sets[l].m_nk;
      for (int k = 0; k < m; k++) {
        const wp_row *r = &rows[k];
        table_cell(&t, "%g", r->Lambda);
        table_cell(&t, "%s", d ? "dense" : "nk");
        table_cell(&t, "%zu", r->n);
        if (r->rc == EHL_SUCCESS) {
          table_cell(&t, "%.4f", r->create_min);
          table_cell(&t, "%.4f", r->cold_min);
          table_cell(&t, "%.4f", r->cold_med);
          table_cell(&t, "%d", r->reps);
          table_cell(&t, "%.2e", r->err);
          table_cell(&t, "%d", r->newton);
          table_cell(&t, "%d", r->krylov);
          table_cell(&t, "%.3e", r->step_s);
          table_cell(&t, "%.1f", r->peak_kb / 1024.0);
          table_cell(&t, "%s", k == m - 1 && !d ? "ok (reference grid)" : "ok");
        } else {
          for (int i = 0; i < 9; i++)
            table_cell(&t, "-");
          table_cell(&t, "%s", r->timed_out ? "time limit" : ehl_strerror(r->rc));
        }
        table_end_row(&t);
      }
    }
  table_close(&t);
}

/* ---- equal achieved error: NK vs dense at Lambda = 1e-2 ----------------- */

/* log-log interpolation of y at error e between consecutive rows */
static int at_error(const wp_row *r, int m, double e, double *n, double *t)
{
  for (int k = 0; k + 2 < m; k++) { /* the reference grid is not a point */
    const wp_row *a = &r[k], *b = &r[k + 1];
    if (a->rc || b->rc || !(a->err >= e && b->err <= e) || a->err == b->err)
      continue;
    double f = log(e / a->err) / log(b->err / a->err);
    *n = exp(log((double)a->n) + f * log((double)b->n / (double)a->n));
    *t = exp(log(a->cold_min) + f * log(b->cold_min / a->cold_min));
    return 0;
  }
  return -1;
}

static void equal_error(const wp_set *w)
{
  double n6, t_nk, k_fit, C_fit, x[MAX_GRIDS], y[MAX_GRIDS];
  int m = 0, last = -1;
  printf("# equal achieved error %.0e in c at Lambda = %g\n", TARGET_ERR,
         w->Lambda);
  if (cfg.md)
    fprintf(cfg.md, "## Equal achieved error %.0e in c at Lambda = %g\n\n",
            TARGET_ERR, w->Lambda);
  if (at_error(w->nk, w->m_nk, TARGET_ERR, &n6, &t_nk) != 0) {
    printf("# the NK grids of this run do not bracket the target error\n\n");
    if (cfg.md)
      fprintf(cfg.md, "The NK grids of this run do not bracket %.0e.\n\n",
              TARGET_ERR);
    return;
  }
  for (int k = 0; k < w->m_dense; k++)
    if (w->dense[k].rc == EHL_SUCCESS) {
      x[m] = (double)w->dense[k].n;
      y[m++] = w->dense[k].step_s;
      last = k;
    }
  bench_fit_power((size_t)m, x, y, &k_fit, &C_fit);
  if (last < 0) {
    printf("# no dense solve succeeded\n\n");
    return;
  }
  {
    const wp_row *d = &w->dense[last];
    /* the n^3 law of LU through the largest measured grid, and the dense
     * Newton count there (continuation makes it nearly n-independent) */
    double step = d->step_s * pow(n6 / (double)d->n, 3.0);
    double t_dense = step * d->newton, mem = (n6 + 1) * (n6 + 1) * 8 / 1e9;
    int extrapolated = n6 > (double)d->n;
    char line[4][300];
    snprintf(line[0], sizeof line[0],
             "Newton-Krylov reaches %.0e at n = %.0f (log-log interpolation "
             "between grids) in %.3g s (cold solve).", TARGET_ERR, n6, t_nk);
    snprintf(line[1], sizeof line[1],
             "Dense baseline per Newton step: fitted exponent %.2f over n = "
             "%.0f..%zu (measured); %s at n = %.0f: %.3g s per step x %d steps "
             "= %.3g s, and %.2g GB for the matrix.",
             k_fit, x[0], d->n,
             extrapolated ? "EXTRAPOLATED with the n^3 law from the largest "
                            "measured grid"
                          : "scaled with n^3 within the measured range",
             n6, step, d->newton, t_dense, mem);
    snprintf(line[2], sizeof line[2],
             "Ratio dense / Newton-Krylov at equal error: %.3g (target >= 50: "
             "%s)%s.", t_dense / t_nk, t_dense / t_nk >= 50 ? "met" : "NOT met",
             extrapolated ? ", from an extrapolated dense time" : "");
    for (int i = 0; i < 3; i++) {
      printf("# %s\n", line[i]);
      if (cfg.md)
        fprintf(cfg.md, "%s\n\n", line[i]);
    }
    printf("\n");
  }
}

/* ---- scaling with n (one child per n) ----------------------------------- */

typedef struct {
  double Lambda;
  size_t n;
  int coarse; /* options.precond_coarse: -1 default, 0 band alone */
  int coarse_on; /* the solver has the coarse correction (coarse.c) */
  int rc, timed_out, newton, krylov, warm_newton, warm_krylov;
  double create, res_min, res_med, conv_min, conv_med, jv_min, pset_min,
      psol_min, cold_min, cold_med, warm_min, warm_med, c;
  long cold_conv, warm_conv, res_evals, jv_evals, pc_setups, peak_kb, base_kb;
  char message[200]; /* why the cold solve failed */
} sc_row;

typedef struct {
  ehl_solver *s;
  double *u, *F, *v, *w;
} sc_work;

static void do_res(void *a)
{
  sc_work *w = a;
  ehl_solver_apply(w->s, EHL_OP_RESIDUAL, w->u, NULL, w->F);
}
static void do_conv(void *a)
{
  sc_work *w = a;
  ehl_solver_apply(w->s, EHL_OP_DEFLECTION, w->u, w->u, w->F);
}
static void do_jv(void *a)
{
  sc_work *w = a;
  ehl_solver_apply(w->s, EHL_OP_JTIMES, w->u, w->v, w->F);
}
static void do_pset(void *a)
{
  sc_work *w = a;
  ehl_solver_apply(w->s, EHL_OP_PRECOND_SETUP, w->u, NULL, NULL);
}
static void do_psol(void *a)
{
  sc_work *w = a;
  ehl_solver_apply(w->s, EHL_OP_PRECOND_SOLVE, w->u, w->v, w->w);
}

static void sc_child(void *arg, void *out)
{
  sc_row *r = out;
  ehl_options o;
  ehl_result res;
  sc_work w = {NULL, NULL, NULL, NULL, NULL};
  bench_samples cold = {{0}, 0}, warm = {{0}, 0}, b;
  int cold_reps = r->n <= 65536 ? 3 : 1;
  double t0, mt = cfg.quick ? 0.05 : 0.2;
  *r = *(const sc_row *)arg;
  ehl_options_default(&o);
  o.tuning.n = r->n;
  o.tuning.precond_coarse = r->coarse;
  for (int k = 0; k < cold_reps; k++) { /* cold: a fresh solver each time */
    ehl_solver_free(w.s);
    w.s = NULL;
    t0 = bench_now();
    r->rc = ehl_solver_create(&o, r->Lambda, &w.s);
    r->create = bench_now() - t0;
    if (r->rc)
      return;
    t0 = bench_now();
    r->rc = ehl_solve_continuation(w.s, r->Lambda, 0.0, &res);
    bench_add(&cold, bench_now() - t0);
    if (r->rc) {
      snprintf(r->message, sizeof r->message, "%.199s", res.message);
      break;
    }
  }
  if (r->rc) /* still time the pieces, at the built-in guess */
    goto pieces;
  r->newton = res.newton_iterations;
  r->krylov = res.krylov_iterations;
  r->c = res.c.value;
  {
    ehl_solver_stats st;
    ehl_solver_get_stats(w.s, &st);
    r->coarse_on = st.coarse_pc;
    r->cold_conv = st.residual_evals + st.jv_evals;
    r->res_evals = st.residual_evals;
    r->jv_evals = st.jv_evals;
    r->pc_setups = st.pc_setups;
  }
  for (int k = 0; k < (cfg.quick ? 2 : 4); k++) { /* warm: 5% steps */
    r->rc = ehl_solve(w.s, r->Lambda * (k % 2 ? 1.0 : 1.05), 0.0, &res);
    if (r->rc)
      return;
    bench_add(&warm, res.wall_s);
    r->warm_newton = res.newton_iterations;
    r->warm_krylov = res.krylov_iterations;
    r->warm_conv = res.convolutions;
  }
pieces: /* at the converged state (or the guess) */
  w.u = malloc((r->n + 1) * sizeof(double));
  w.F = malloc((r->n + 1) * sizeof(double));
  w.v = malloc((r->n + 1) * sizeof(double));
  w.w = malloc((r->n + 1) * sizeof(double));
  if (r->rc)
    ehl_solver_cold_state(w.s, r->Lambda, w.u);
  else
    ehl_solver_get_state(w.s, w.u);
  for (size_t i = 0; i <= r->n; i++)
    w.v[i] = sin(0.37 * (double)i);
  bench_repeat(do_res, &w, 3, mt, &b);
  r->res_min = bench_min(&b);
  r->res_med = bench_median(&b);
  bench_repeat(do_conv, &w, 3, mt, &b);
  r->conv_min = bench_min(&b);
  r->conv_med = bench_median(&b);
  bench_repeat(do_jv, &w, 3, mt, &b);
  r->jv_min = bench_min(&b);
  bench_repeat(do_pset, &w, 3, mt, &b);
  r->pset_min = bench_min(&b);
  bench_repeat(do_psol, &w, 3, mt, &b);
  r->psol_min = bench_min(&b);
  if (r->rc == EHL_SUCCESS) { /* a failed solve has no solve times */
    r->cold_min = bench_min(&cold);
    r->cold_med = bench_median(&cold);
    r->warm_min = bench_min(&warm);
    r->warm_med = bench_median(&warm);
  }
  ehl_solver_free(w.s);
  free(w.u);
  free(w.F);
  free(w.v);
  free(w.w);
}

static int scaling(double Lambda, sc_row *rows)
{
  int m = 0;
  size_t nmax = cfg.quick ? (size_t)1 << 16 : (size_t)1 << 20;
  for (size_t n = 1024; n <= nmax; n *= 2) {
    sc_row *r = &rows[m++];
    memset(r, 0, sizeof *r);
    r->Lambda = Lambda;
    r->n = n;
    r->coarse = -1;
    if (bench_in_child(sc_child, r, r, sizeof *r, cfg.quick ? 60 : 600,
                       &r->peak_kb, &r->base_kb, &r->timed_out) != 0 &&
        r->rc == EHL_SUCCESS)
      r->rc = EHL_EEXTERNAL;
    fprintf(stderr, "ehl-bench: scaling n %-8zu cold %.3f s rc %d\n", n,
            r->cold_min, r->rc);
  }
  return m;
}

static void fit_line(const char *what, const sc_row *rows, int m,
                     size_t offset)
{
  double x[32], y[32], k, C;
  int used = 0;
  for (int i = 0; i < m; i++)
    if (rows[i].n >= 4096 && rows[i].peak_kb > 0) {
      x[used] = (double)rows[i].n;
      y[used] = *(const double *)((const char *)&rows[i] + offset);
      used += y[used] > 0; /* a failed solve has no solve times */
    }
  bench_fit_power((size_t)used, x, y, &k, &C);
  printf("# fitted exponent of n, %-28s %.3f (n >= 4096, %d grids)\n", what, k,
         used);
  if (cfg.md)
    fprintf(cfg.md, "- %s: time ~ n^%.3f (gsl_fit_linear on log-log, n >= "
                    "4096, %d grids)\n", what, k, used);
}

static void scaling_tables(const sc_row *r, int m)
{
  static const char *const c1[] = {
      "n", "create_s", "residual_s", "conv_s", "conv_med_s", "newton_step_s",
      "cold_s", "cold_med_s", "warm_s", "newton", "krylov", "kry/newton",
      "peak_MB", "bytes/point"};
  static const char *const c2[] = {
      "n", "cold/conv", "cold_convs", "warm/conv", "warm_convs", "warm_newton",
      "conv_share", "pc_setup_share", "pc_solve_share", "kinsol_gmres_share"};
  bench_table t;
  table_begin(&t, cfg.csv, "scaling", cfg.md, 14, c1);
  for (int i = 0; i < m; i++) {
    table_cell(&t, "%zu", r[i].n);
    table_cell(&t, "%.4f", r[i].create);
    table_cell(&t, "%.3e", r[i].res_min);
    table_cell(&t, "%.3e", r[i].conv_min);
    table_cell(&t, "%.3e", r[i].conv_med);
    if (r[i].rc) {
      table_end_row(&t);
      continue;
    }
    table_cell(&t, "%.3e", r[i].cold_min / r[i].newton);
    table_cell(&t, "%.4f", r[i].cold_min);
    table_cell(&t, "%.4f", r[i].cold_med);
    table_cell(&t, "%.4f", r[i].warm_min);
    table_cell(&t, "%d", r[i].newton);
    table_cell(&t, "%d", r[i].krylov);
    table_cell(&t, "%.2f", (double)r[i].krylov / r[i].newton);
    table_cell(&t, "%.1f", r[i].peak_kb / 1024.0);
    table_cell(&t, "%.0f", (r[i].peak_kb - r[i].base_kb) * 1024.0 / r[i].n);
    table_end_row(&t);
  }
  table_close(&t);
  for (int i = 0; i < m; i++)
    if (r[i].rc) {
      printf("# n = %zu: cold solve failed (%s): %s\n", r[i].n,
             r[i].timed_out ? "time limit" : ehl_strerror(r[i].rc),
             r[i].message);
      if (cfg.md)
        fprintf(cfg.md, "- n = %zu: the cold solve failed (%s): %s; the "
                        "residual and convolution times are at the "
                        "built-in guess.\n", r[i].n,
                r[i].timed_out ? "time limit" : ehl_strerror(r[i].rc),
                r[i].message);
    }
  fit_line("residual evaluation", r, m, offsetof(sc_row, res_min));
  fit_line("convolution", r, m, offsetof(sc_row, conv_min));
  fit_line("full cold solve", r, m, offsetof(sc_row, cold_min));
  fit_line("warm solve", r, m, offsetof(sc_row, warm_min));
  printf("\n");
  if (cfg.md)
    fprintf(cfg.md,
            "\nFor reference, n log2 n between n = 4096 and 2^20 fits "
            "n^%.3f.\n\n### Cost in convolutions and where the time goes\n\n"
            "Shares of the cold solve, from the counts of the solve times "
            "the time of one call of each piece at the solution: "
            "convolutions (residuals + J*v products), preconditioner setups "
            "(assembly + dgbtrf), preconditioner solves (one per J*v, "
            "dgbtrs), and the rest (KINSOL, GMRES orthogonalization, "
            "line search). The pieces are timed apart from the solve, so on "
            "a loaded machine the shares need not add up to 1 (the rest then "
            "comes out negative).\n\n",
            1.0 + log(log2(1 << 20) / log2(4096)) / log(256.0));
  table_begin(&t, cfg.csv, "convolution_cost", cfg.md, 10, c2);
  for (int i = 0; i < m; i++) {
    double conv, pset, psol;
    table_cell(&t, "%zu", r[i].n);
    if (r[i].rc) {
      table_end_row(&t);
      continue;
    }
    conv = (r[i].res_evals * r[i].res_min + r[i].jv_evals * r[i].jv_min) /
           r[i].cold_min;
    pset = r[i].pc_setups * r[i].pset_min / r[i].cold_min;
    /* one preconditioner solve per GMRES iteration and one per linear
     * solve (right preconditioning); with the coarse correction each
     * also holds a J*v, counted in conv already */
    psol = (r[i].krylov + r[i].newton) *
           (r[i].psol_min - (r[i].coarse_on ? r[i].jv_min : 0.0)) /
           r[i].cold_min;
    table_cell(&t, "%.0f", r[i].cold_min / r[i].conv_min);
    table_cell(&t, "%ld", r[i].cold_conv);
    table_cell(&t, "%.0f", r[i].warm_min / r[i].conv_min);
    table_cell(&t, "%ld", r[i].warm_conv);
    table_cell(&t, "%d", r[i].warm_newton);
    table_cell(&t, "%.2f", conv);
    table_cell(&t, "%.2f", pset);
    table_cell(&t, "%.2f", psol);
    table_cell(&t, "%.2f", 1 - conv - pset - psol);
    table_end_row(&t);
  }
  table_close(&t);
  { /* the target: a warm solve within 200 convolutions */
    int used = 0, count_ok = 0, time_ok = 0;
    char list[256] = "";
    for (int i = 0; i < m; i++) {
      if (r[i].rc)
        continue;
      used++;
      count_ok += r[i].warm_conv <= 200;
      if (r[i].warm_min <= 200 * r[i].conv_min) {
        size_t len = strlen(list);
        snprintf(list + len, sizeof list - len, "%s%zu", time_ok ? ", " : "",
                 r[i].n);
        time_ok++;
      }
    }
    printf("# warm solve within 200 convolutions: in count on %d of %d "
           "grids, in time on %d (n = %s)\n\n", count_ok, used, time_ok,
           time_ok ? list : "none");
    if (cfg.md)
      fprintf(cfg.md, "\nWarm solve within 200 convolutions (target): in "
                      "count (warm_convs) on %d of %d grids; in time "
                      "(warm/conv) on %d: n = %s.\n\n", count_ok, used,
              time_ok, time_ok ? list : "none");
  }
}

/* ---- band against band + coarse correction ------------------------------ */

static void precond_compare(double Lambda)
{
  static const char *const cols[] = {
      "n", "preconditioner", "cold_s", "cold_krylov", "warm_s",
      "warm_krylov", "warm_convs", "warm/conv", "warm_speedup",
      "cold_speedup", "max_rel_diff_c"};
  size_t n0 = cfg.quick ? 4096 : 16384, n1 = cfg.quick ? 16384 : 262144;
  bench_table t;
  table_begin(&t, cfg.csv, "preconditioner", cfg.md, 11, cols);
  for (size_t n = n0; n <= n1; n *= 4) {
    sc_row r[2];
    for (int k = 0; k < 2; k++) {
      memset(&r[k], 0, sizeof r[k]);
      r[k].Lambda = Lambda;
      r[k].n = n;
      r[k].coarse = k ? -1 : 0;
      if (bench_in_child(sc_child, &r[k], &r[k], sizeof r[k],
                         cfg.quick ? 60 : 600, &r[k].peak_kb, &r[k].base_kb,
                         &r[k].timed_out) != 0 &&
          r[k].rc == EHL_SUCCESS)
        r[k].rc = EHL_EEXTERNAL;
    }
    for (int k = 0; k < 2; k++) {
      table_cell(&t, "%zu", n);
      table_cell(&t, "%s", k ? "band+coarse" : "band");
      if (r[k].rc) {
        table_end_row(&t);
        continue;
      }
      table_cell(&t, "%.4f", r[k].cold_min);
      table_cell(&t, "%d", r[k].krylov);
      table_cell(&t, "%.4f", r[k].warm_min);
      table_cell(&t, "%d", r[k].warm_krylov);
      table_cell(&t, "%ld", r[k].warm_conv);
      table_cell(&t, "%.0f", r[k].warm_min / r[k].conv_min);
      table_cell(&t, "%.2f", r[0].warm_min / r[k].warm_min);
      table_cell(&t, "%.2f", r[0].cold_min / r[k].cold_min);
      table_cell(&t, "%.1e", r[0].rc ? 0.0
                                     : fabs(r[k].c - r[0].c) / fabs(r[0].c));
      table_end_row(&t);
    }
    fprintf(stderr, "ehl-bench: preconditioners n %-8zu warm %.3f / %.3f s\n",
            n, r[0].warm_min, r[1].warm_min);
  }
  table_close(&t);
  printf("\n");
}

/* ---- parallel sweep ----------------------------------------------------- */

static void sweep_speedup(void)
{
  enum { COUNT = 16 };
  static const char *const cols[] = {"threads", "n", "points", "wall_s",
                                     "speedup", "max_rel_diff", "status"};
  ehl_options o;
  ehl_result *res[2];
  double Lambda[COUNT], wall[2], diff = 0.0;
  int rc[2], threads[2] = {1, 2};
  bench_table t;
  ehl_options_default(&o);
  o.tuning.n = cfg.quick ? 4096 : 16384;
  o.problem.x_min = -8; /* resolves the whole range on this grid */
  o.problem.x_max = 8;
  for (int i = 0; i < COUNT; i++)
    Lambda[i] = pow(10.0, -2.0 + 3.0 * i / (COUNT - 1));
  for (int k = 0; k < 2; k++) {
    double t0 = bench_now();
    res[k] = calloc(COUNT, sizeof(ehl_result));
    rc[k] = ehl_sweep(&o, Lambda, COUNT, 0.0, threads[k], res[k]);
    wall[k] = bench_now() - t0;
  }
  for (int i = 0; i < COUNT; i++)
    diff = fmax(diff, fabs(res[1][i].c.value - res[0][i].c.value) /
                          fabs(res[0][i].c.value));
  table_begin(&t, cfg.csv, "sweep", cfg.md, 7, cols);
  for (int k = 0; k < 2; k++) {
    table_cell(&t, "%d", threads[k]);
    table_cell(&t, "%zu", o.tuning.n);
    table_cell(&t, "%d", COUNT);
    table_cell(&t, "%.3f", wall[k]);
    table_cell(&t, "%.2f", wall[0] / wall[k]);
    table_cell(&t, "%.1e", k ? diff : 0.0);
    table_cell(&t, "%s", ehl_strerror(rc[k]));
    table_end_row(&t);
  }
  table_close(&t);
  free(res[0]);
  free(res[1]);
}

/* ---- report ------------------------------------------------------------- */

static void plot(const wp_set *sets, int nsets)
{
  FILE *g;
  char cmd[1200];
  if (!cfg.plot || !cfg.gnuplot || !cfg.csv)
    return;
  snprintf(cmd, sizeof cmd, "%s", cfg.gnuplot);
  g = popen(cmd, "w");
  if (!g)
    return;
  fprintf(g, "set terminal pngcairo size 900,600 noenhanced\n"
             "set output '%s'\nset logscale xy\nset format x '%%.0e'\n"
             "set xlabel 'achieved relative error of c'\n"
             "set ylabel 'cold solve wall time [s]'\nset grid\n"
             "set key outside right\nset datafile separator ','\n"
             "set title 'work-precision: Newton-Krylov (lines) vs dense "
             "Newton (points)'\nplot ",
          cfg.plot);
  for (int l = 0; l < nsets; l++)
    for (int d = 0; d < 2; d++)
      fprintf(g,
              "%s'%s/work_precision.csv' using ($1==%g && strcol(2) eq '%s' "
              "&& strcol(13) ne 'ok (reference grid)' ? $8 : 1/0):5 with %s "
              "lc %d title '%s Lambda=%g'",
              l || d ? ", " : "", cfg.csv, sets[l].Lambda, d ? "dense" : "nk",
              d ? "points pt 7 ps 1.5" : "linespoints pt 6", l + 1,
              d ? "dense" : "NK", sets[l].Lambda);
  fprintf(g, "\n");
  if (pclose(g) == 0 && cfg.md) {
    const char *base = strrchr(cfg.plot, '/');
    fprintf(cfg.md, "![time versus error](%s)\n\n", base ? base + 1 : cfg.plot);
  }
}

/* ---- clustered against uniform grid (issue 3) -------------------------- */

/* The reference of a grid table: cold ehl_compute on the clustered grid of
 * n intervals; 0, or -1 after a line saying why. */
static int clustered_reference(double Lambda, size_t n, ehl_result *ref)
{
  ehl_options o;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_CLUSTERED;
  o.tuning.n = n;
  if (ehl_compute(&o, Lambda, 0.0, ref) == EHL_SUCCESS)
    return 0;
  printf("# Lambda = %g: the reference grid n = %zu failed: %s\n", Lambda, n,
         ref->message);
  return -1;
}

/* Cold ehl_compute (levels n to n/8) on each grid kind and n, errors of
 * c and B against a clustered Richardson value of a grid 2x finer than any
 * row; the first n of each kind reaching TARGET_ERR in c gives the ratio. */
static void grid_comparison(void)
{
  static const char *const cols[] = {
      "Lambda", "grid", "n", "nodes", "wall_s", "err_c", "err_B",
      "est_c", "newton", "krylov", "conv", "s_per_newton", "s_per_conv"};
  const double lambdas[3] = {1e-2, 1e-3, 1e-4};
  bench_table t;
  table_begin(&t, cfg.csv, "grids", cfg.md, 13, cols);
  for (int l = 0; l < 3; l++) {
    double L = lambdas[l], first[2] = {0, 0};
    size_t n_lo = 8192, n_hi = L < 5e-4 ? 262144 : L < 5e-3 ? 131072 : 65536;
    ehl_options o;
    ehl_result ref;
    if (cfg.quick)
      n_hi /= 4;
    if (clustered_reference(L, 2 * n_hi, &ref) != 0)
      continue;
    ehl_options_default(&o);
    o.tuning.grid = EHL_GRID_CLUSTERED;
    for (int g = 0; g < 2; g++)
      for (size_t n = n_lo; n <= n_hi; n *= 2) {
        ehl_result r;
        double t0 = bench_now(), wall, ec, eB;
        o.tuning.grid = g ? EHL_GRID_CLUSTERED : EHL_GRID_UNIFORM;
        o.tuning.n = n;
        int rc = ehl_compute(&o, L, 0.0, &r);
        wall = bench_now() - t0;
        ec = fabs(r.c.value - ref.c.value) / fabs(ref.c.value);
        eB = fabs(r.B.value - ref.B.value) / fabs(ref.B.value);
        table_cell(&t, "%g", L);
        table_cell(&t, "%s", g ? "clustered" : "uniform");
        table_cell(&t, "%zu", n);
        table_cell(&t, "%zu", r.nodes);
        table_cell(&t, "%.3f", wall);
        if (rc != EHL_SUCCESS) {
          for (int k = 0; k < 8; k++)
            table_cell(&t, "%s", k ? "-" : "failed");
          table_end_row(&t);
          continue;
        }
        table_cell(&t, "%.2e", ec);
        table_cell(&t, "%.2e", eB);
        table_cell(&t, "%.2e", r.c.error / fabs(r.c.value));
        table_cell(&t, "%d", r.newton_iterations);
        table_cell(&t, "%d", r.krylov_iterations);
        table_cell(&t, "%ld", r.convolutions);
        table_cell(&t, "%.2e", r.wall_s / fmax(1, r.newton_iterations));
        table_cell(&t, "%.2e", r.wall_s / fmax(1, (double)r.convolutions));
        table_end_row(&t);
        if (first[g] == 0 && ec <= TARGET_ERR)
          first[g] = wall;
      }
    printf("# Lambda = %g: first grid with error <= %.0e in c: uniform %.3f "
           "s, clustered %.3f s (ratio %.2f; 0 = not reached)\n", L,
           TARGET_ERR, first[0], first[1],
           first[1] > 0 ? first[0] / first[1] : 0.0);
    if (cfg.md)
      fprintf(cfg.md, "- Lambda = %g: first grid with error <= %.0e in c: "
              "uniform %.3f s, clustered %.3f s (ratio %.2f; 0 = not "
              "reached).\n", L, TARGET_ERR, first[0], first[1],
              first[1] > 0 ? first[0] / first[1] : 0.0);
  }
  if (cfg.md)
    fputs("\n", cfg.md);
  table_close(&t);
}

/* ---- near dry: the issue-3 targets ------------------------------------- */

/* Cold ehl_compute on the clustered grid at fixed n (levels n to n/8),
 * errors of c against the Richardson value of 2x the largest n.  Below
 * Lambda ~ 1e-5 these grids take the coarse contact with the dense
 * preconditioner (ehl.h, grid).  Targets (issue 3): error <= 1e-6 in c in
 * 1 s at 1e-4, 5 s at 1e-6, 30 s at 1e-8. */
static void near_dry(void)
{
  static const char *const cols[] = {
      "Lambda", "n", "nodes", "coarse_contact", "wall_s", "err_c", "est_c",
      "newton", "krylov", "total_conv", "status"};
  const double lambdas[3] = {1e-4, 1e-6, 1e-8}, targets[3] = {1, 5, 30};
  const size_t lo[3] = {16384, 65536, 262144}, hi[3] = {131072, 262144, 524288};
  size_t nodes_at[3] = {0, 0, 0};
  char notes[3][320] = {"", "", ""}; /* after the table, in the markdown */
  bench_table t;
  table_begin(&t, cfg.csv, "near_dry", cfg.md, 11, cols);
  for (int l = 0; l < 3; l++) {
    double L = lambdas[l], first = 0;
    ehl_options o;
    ehl_result ref;
    size_t n_hi = cfg.quick ? lo[l] : hi[l];
    if (clustered_reference(L, 2 * n_hi, &ref) != 0)
      continue;
    ehl_options_default(&o);
    o.tuning.grid = EHL_GRID_CLUSTERED;
    for (size_t n = lo[l]; n <= n_hi; n *= 2) {
      ehl_result r;
      ehl_family *f = NULL;
      ehl_solver_stats st = {0, 0, 0, 0, 0};
      double t0 = bench_now(), wall, ec;
      o.tuning.n = n;
      int rc = ehl_family_create(&o, &f);
      rc = rc ? rc : ehl_family_compute(f, L, 0.0, &r);
      ehl_solver_get_stats(ehl_family_finest(f), &st);
      wall = bench_now() - t0;
      ec = fabs(r.c.value - ref.c.value) / fabs(ref.c.value);
      table_cell(&t, "%g", L);
      table_cell(&t, "%zu", n);
      table_cell(&t, "%zu", r.nodes);
      table_cell(&t, "%s", st.dense_pc ? "yes" : "no");
      table_cell(&t, "%.3f", wall);
      table_cell(&t, "%.2e", rc == EHL_SUCCESS ? ec : NAN);
      table_cell(&t, "%.2e", r.c.error / fabs(r.c.value));
      table_cell(&t, "%d", r.newton_iterations);
      table_cell(&t, "%d", r.krylov_iterations);
      table_cell(&t, "%ld", r.total_convolutions);
      table_cell(&t, "%s", rc == EHL_SUCCESS ? "success" : ehl_strerror(rc));
      table_end_row(&t);
      ehl_family_free(f);
      if (rc == EHL_SUCCESS && first == 0 && ec <= TARGET_ERR) {
        first = wall;
        nodes_at[l] = r.nodes;
      }
    }
    printf("# Lambda = %g: first grid with error <= %.0e in c (against n = "
           "%zu, its own estimate %.1e): %.3f s, %zu nodes (target %.0f s; "
           "0 = not reached)\n", L, TARGET_ERR, 2 * n_hi,
           ref.c.error / fabs(ref.c.value), first, nodes_at[l], targets[l]);
    snprintf(notes[l], sizeof notes[l], "- Lambda = %g: first grid with "
             "error <= %.0e in c (against n = %zu, whose own estimate is "
             "%.1e): %.3f s, %zu nodes (target %.0f s; 0 = not reached).\n",
             L, TARGET_ERR, 2 * n_hi, ref.c.error / fabs(ref.c.value), first,
             nodes_at[l], targets[l]);
  }
  table_close(&t);
  if (cfg.md) {
    for (int l = 0; l < 3; l++)
      fputs(notes[l], cfg.md);
    fprintf(cfg.md, "- Nodes at 1e-8 / nodes at 1e-4 (those grids): %.2f\n\n",
            nodes_at[0] ? (double)nodes_at[2] / (double)nodes_at[0] : 0.0);
  }
}

static void header(const bench_machine *m)
{
  ehl_options o;
  const char *keys[] = {"program", "version", "date", "nproc", "cpu",
                        "load_average", "OPENBLAS_NUM_THREADS", "rtol",
                        "fftw_flags", "mode"};
  char vals[10][160];
  ehl_options_default(&o);
  snprintf(vals[0], 160, "ehl-bench");
  snprintf(vals[1], 160, "%s", ehl_version());
  snprintf(vals[2], 160, "%s", m->date);
  snprintf(vals[3], 160, "%ld", m->nproc);
  snprintf(vals[4], 160, "%s", m->cpu);
  snprintf(vals[5], 160, "%s (at the start: other jobs share the cores)",
           m->loadavg);
  snprintf(vals[6], 160, "%s", m->openblas_threads);
  snprintf(vals[7], 160, "%g", o.tuning.rtol);
  snprintf(vals[8], 160, "FFTW_ESTIMATE");
  snprintf(vals[9], 160, "%s", cfg.quick ? "quick" : "full");
  for (int i = 0; i < 10; i++)
    printf("# %s = %s\n", keys[i], vals[i]);
  printf("\n");
  if (cfg.md) {
    fprintf(cfg.md,
            "# Performance of ehl-spectral\n\nGenerated by `make bench` "
            "(apps/ehl-bench.c); every number below comes from that run. "
            "Do not edit by hand. The graded grid, the CLI's default for "
            "one Lambda, is measured by apps/bench-graded.c in "
            "[performance-graded.md](performance-graded.md), with the "
            "elastic layer against the half-space at equal nodes and "
            "cavitation against Sommerfeld; the sections below are the "
            "uniform and clustered grids.\n\n| key | value "
            "|\n|---|---|\n");
    for (int i = 0; i < 10; i++)
      fprintf(cfg.md, "| %s | %s |\n", keys[i], vals[i]);
    fprintf(cfg.md, "\n");
  }
}

static int parse(int argc, char **argv)
{
  for (int i = 1; i < argc; i++) {
    const char **dst = !strcmp(argv[i], "--csv")        ? &cfg.csv
                       : !strcmp(argv[i], "--markdown") ? &cfg.markdown
                       : !strcmp(argv[i], "--plot")     ? &cfg.plot
                       : !strcmp(argv[i], "--gnuplot")  ? &cfg.gnuplot
                                                        : NULL;
    if (!strcmp(argv[i], "--quick")) {
      cfg.quick = 1;
    } else if (dst && i + 1 < argc) {
      *dst = argv[++i];
    } else {
      fprintf(stderr, "usage: ehl-bench [--quick] [--csv DIR] [--markdown "
                      "FILE] [--plot FILE.png] [--gnuplot PROG]\n");
      return -1;
    }
  }
  return 0;
}

int main(int argc, char **argv)
{
  static wp_set sets[4];
  static sc_row rows[32];
  const double lambdas[4] = {1e-4, 1e-2, 1.0, 100.0};
  bench_machine m;
  int nrows;
  ehl_app_one_blas_thread(); /* as the command line: blas_threads.h */
  if (parse(argc, argv))
    return 2;
  if (cfg.markdown && !(cfg.md = fopen(cfg.markdown, "w"))) {
    fprintf(stderr, "ehl-bench: cannot write %s\n", cfg.markdown);
    return 4;
  }
  bench_machine_get(&m);
  header(&m);

  printf("# work-precision: cold solve (continuation from the built-in "
         "guess), each in a fresh process\n");
  if (cfg.md)
    fprintf(cfg.md,
            "## Work-precision\n\nCold solve (continuation from the built-in "
            "guess) on each grid, Newton-Krylov (nk) and the dense Newton "
            "baseline (dense, full Jacobian, LAPACKE dgetrf/dgetrs with the "
            "BLAS above) on the same grids; dense only while one solve "
            "stays under %.0f s (not at all at Lambda = 1e-4, whose "
            "boundary layers need n >= 16384: a 2 GB matrix). Error: "
            "against the Richardson value of the two finest NK grids.\n\n",
            DENSE_LIMIT_S);
  for (int l = 0; l < 4; l++)
    sets[l].Lambda = lambdas[l];
  work_precision(sets, 4);
  wp_table(sets, 4);
  plot(sets, 4);
  equal_error(&sets[1]);

  printf("# clustered against uniform grid: ehl_compute (n to n/8) from a "
         "cold start, one process\n");
  if (cfg.md)
    fprintf(cfg.md,
            "## Clustered against uniform grid\n\n`ehl_compute` on grids "
            "n, n/2, n/4, n/8 from a cold start (wall = the whole call, all "
            "levels; Newton, Krylov, convolutions, s per Newton step and "
            "per convolution of the finest level). Errors of c and B are "
            "relative, against the clustered Richardson value on 2x the "
            "largest n; est_c is the call's own estimate.\n\n");
  grid_comparison();

  printf("# near dry: clustered grid at 1e-4, 1e-6, 1e-8 against the "
         "issue-3 targets\n");
  if (cfg.md)
    fprintf(cfg.md,
            "## Near dry (Lambda = 1e-4, 1e-6, 1e-8)\n\nCold `ehl_compute` "
            "on the clustered grid at fixed n (levels n to n/8; wall = "
            "the whole call). err_c: relative, against the Richardson value "
            "of 2x the largest n; est_c: the call's own estimate; "
            "coarse_contact: the spacing grows into the contact and the "
            "preconditioner is the dense Jacobian.\n\n");
  near_dry();

  printf("# scaling with n at Lambda = 1e-2 (cold = continuation from the "
         "guess; warm = a 5%% step)\n");
  if (cfg.md)
    fprintf(cfg.md,
            "## Scaling with n (Newton-Krylov, Lambda = 1e-2)\n\nEach n in "
            "a forked child (peak memory: its ru_maxrss; bytes/point: above "
            "the child's starting size). Times are minima over repeats (the "
            "medians beside them); cold = continuation from the built-in "
            "guess, warm = one 5%% step in Lambda.\n\n");
  nrows = scaling(1e-2, rows);
  scaling_tables(rows, nrows);

  printf("# preconditioners at Lambda = 1e-2, uniform grid: the band alone "
         "against band + coarse correction\n");
  if (cfg.md)
    fprintf(cfg.md,
            "## Preconditioners (Lambda = 1e-2)\n\nThe same solves with "
            "the near-field band alone (`precond_coarse = 0`) and with the "
            "two-level correction (64 hats on the contact, the default on "
            "the uniform grid). Speed-ups are band time over each row's "
            "time; max_rel_diff_c: the difference in c of the cold "
            "solves.\n\n");
  precond_compare(1e-2);

  printf("# parallel sweep (ehl_sweep), 16 Lambda in [1e-2, 10]\n");
  if (cfg.md)
    fprintf(cfg.md, "## Parallel sweep\n\n`ehl_sweep` over 16 Lambda in "
                    "[1e-2, 10] on %ld cores: contiguous continuation "
                    "segments on threads.\n\n", m.nproc);
  sweep_speedup();
  if (cfg.md)
    fclose(cfg.md);
  return 0;
}
