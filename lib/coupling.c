/* coupling.c -- rotation-translation coupling (doc/model.md section 3):
 * the inverse question "at sliding speed lambda_s under torque T, which
 * entrainment speeds Lambda (and so which rotation rates) are possible?".
 *
 * A solve at Lambda gives A and B, hence for any torque
 *   Omega(Lambda; T)  = (Lambda/2)(1 - (3A - k_T T)/B),
 *   lambda(Lambda; T) = Lambda - Omega = (Lambda/2)(1 + (3A - k_T T)/B).
 * The states at lambda_s are the roots of g(Lambda) = lambda(Lambda; T) -
 * lambda_s.  g is scanned on a log-spaced table for sign changes, table
 * extrema of lambda are refined so that a fold between two table points
 * still gives both of its roots, and each bracket is refined by GSL's
 * Brent method on warm-started solves on one fixed grid.  The root is then
 * solved with ehl_compute() (Richardson values with error bars) and
 * corrected by one Newton step with the fixed grid's slope; the error bar
 * of Lambda is the error of lambda at fixed Lambda over |d lambda/d Lambda|.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>

#include "ehl.h"
#include "model.h"

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

double ehl_torque_factor(ehl_substrate substrate)
{
  const ehl_model *m = ehl_model_of(substrate);
  return m ? m->k_T : NAN;
}

double ehl_sliding_speed(ehl_substrate substrate, double Lambda, double A,
                         double B, double T)
{
  return 0.5 * Lambda * (1 + (3 * A - ehl_torque_factor(substrate) * T) / B);
}

void ehl_sliding_options_default(ehl_sliding_options *so)
{
  so->Lambda_min = 1e-3;
  so->Lambda_max = 1e4;
  so->points = 36;
  so->xtol = 1e-10;
  so->max_iter = 100;
}

static void fill_options(const ehl_options *opts, ehl_options *o)
{
  if (opts)
    *o = *opts;
  else
    ehl_options_default(o);
}

int ehl_scan_table(const ehl_options *opts, const double *Lambda,
                   size_t count, ehl_result *rows)
{
  ehl_options o;
  int first_rc = EHL_SUCCESS;
  if (!Lambda || !rows || count == 0)
    return EHL_EINVAL;
  fill_options(opts, &o);
  for (size_t i = 0; i < count; i++)
    if (!(Lambda[i] > 0) || !isfinite(Lambda[i]))
      return EHL_EINVAL;
  for (size_t i = 0; i < count; i++) {
    ehl_options q = o;
    ehl_solver *s = NULL;
    size_t n = 2 * ehl_grid_size_hint(&o, Lambda[i]);
    double t0 = now_s();
    int rc;
    q.tuning.n =
        o.tuning.n ? o.tuning.n : n; /* the domain: opts', or this Lambda's */
    memset(&rows[i], 0, sizeof rows[i]);
    rc = ehl_solver_create(&q, Lambda[i], &s);
    if (rc == EHL_SUCCESS)
      rc = ehl_solve_continuation(s, Lambda[i], 0.0, &rows[i]);
    if (rc != EHL_SUCCESS) {
      rows[i].converged = 0;
      if (!rows[i].message[0])
        snprintf(rows[i].message, sizeof rows[i].message, "%s",
                 ehl_strerror(rc));
      if (first_rc == EHL_SUCCESS)
        first_rc = rc;
    }
    rows[i].Lambda = Lambda[i];
    rows[i].substrate = o.problem.substrate;
    rows[i].wall_s = now_s() - t0;
    ehl_solver_free(s);
  }
  return first_rc;
}

/* ---------------------------------------------------- fixed-grid g */

typedef struct {
  ehl_solver *s;
  double T, lambda_s;
  int status;            /* first failure, or EHL_SUCCESS */
  ehl_result r;          /* the last solve */
} fixed_grid;

static int fixed_solve(fixed_grid *f, double Lambda)
{
  int rc = ehl_solve(f->s, Lambda, f->T, &f->r);
  if (rc != EHL_SUCCESS)      /* too far from the warm start: continue */
    rc = ehl_solve_continuation(f->s, Lambda, f->T, &f->r);
  if (rc != EHL_SUCCESS && f->status == EHL_SUCCESS)
    f->status = rc;
  return rc;
}

/* g in the variable u = ln Lambda; NAN on failure (GSL stops) */
static double g_of_u(double u, void *p)
{
  fixed_grid *f = p;
  if (fixed_solve(f, exp(u)) != EHL_SUCCESS)
    return NAN;
  return f->r.lambda.value - f->lambda_s;
}

/* +-lambda in u, for the extremum search */
typedef struct {
  fixed_grid *f;
  double sign;
} extremum_fn;

static double signed_lambda(double u, void *p)
{
  extremum_fn *e = p;
  double g = g_of_u(u, e->f);
  return isfinite(g) ? e->sign * (g + e->f->lambda_s) : INFINITY;
}

static int fixed_create(const ehl_options *o, double Lambda_lo,
                        double Lambda_hi, fixed_grid *f)
{
  ehl_options q = *o;
  size_t n_lo = ehl_grid_size_hint(o, Lambda_lo);
  size_t n_hi = ehl_grid_size_hint(o, Lambda_hi);
  size_t n = 4 * (n_lo > n_hi ? n_lo : n_hi);
  int rc;
  q.tuning.n = o->tuning.n           ? o->tuning.n
               : n < o->driver.max_n ? n
                                     : o->driver.max_n;
  f->s = NULL;
  f->status = EHL_SUCCESS;
  rc = ehl_solver_create(&q, Lambda_hi, &f->s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(f->s, Lambda_lo, f->T, &f->r);
  return rc;
}

/* ------------------------------------------------------------ roots */

typedef struct {
  double lo, hi;         /* Lambda */
} bracket;

static int refine_extremum(const ehl_options *o, double lambda_s, double T,
                           double lo, double mid, double hi, double sign,
                           double *at, double *value)
{
  fixed_grid f = {NULL, T, lambda_s, EHL_SUCCESS, {0}};
  extremum_fn e = {&f, sign};
  gsl_function F = {signed_lambda, &e};
  gsl_min_fminimizer *m = NULL;
  double fm, fa, fb;
  int rc = fixed_create(o, lo, hi, &f), iter = 0, status;
  if (rc != EHL_SUCCESS)
    goto done;
  fa = signed_lambda(log(lo), &e);
  fb = signed_lambda(log(hi), &e);
  fm = signed_lambda(log(mid), &e);
  if (!(fm < fa && fm < fb)) { /* not an extremum on this grid */
    *at = mid;
    *value = sign * fm;
    goto done;
  }
  m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!m || gsl_min_fminimizer_set_with_values(m, &F, log(mid), fm, log(lo),
                                               fa, log(hi), fb) != 0) {
    rc = EHL_ENOMEM;
    goto done;
  }
  do {
    status = gsl_min_fminimizer_iterate(m);
    if (status != GSL_SUCCESS)
      break;
    status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(m),
                                   gsl_min_fminimizer_x_upper(m), 1e-7, 0);
  } while (status == GSL_CONTINUE && ++iter < 100);
  *at = exp(gsl_min_fminimizer_x_minimum(m));
  *value = sign * gsl_min_fminimizer_f_minimum(m);
  rc = f.status;
done:
  gsl_min_fminimizer_free(m);
  ehl_solver_free(f.s);
  return rc;
}

/* The estimates that move with Lambda along a branch. */
static const size_t moving[] = {
  offsetof(ehl_result, c), offsetof(ehl_result, A), offsetof(ehl_result, B),
  offsetof(ehl_result, E), offsetof(ehl_result, h_min),
  offsetof(ehl_result, x_h_min), offsetof(ehl_result, h0),
  offsetof(ehl_result, p_max), offsetof(ehl_result, x_p_max),
  offsetof(ehl_result, outlet_offset), offsetof(ehl_result, inlet_width),
  offsetof(ehl_result, x_rupture), offsetof(ehl_result, cavitated_length),
};

static ehl_estimate *field(ehl_result *r, size_t off)
{
  return (ehl_estimate *)((char *)r + off);
}

static int solve_root(const ehl_options *o, const ehl_sliding_options *so,
                      double lambda_s, double T, bracket b, ehl_state *st,
                      char *msg, size_t msglen)
{
  fixed_grid f = {NULL, T, lambda_s, EHL_SUCCESS, {0}};
  gsl_function F = {g_of_u, &f};
  gsl_root_fsolver *rs = NULL;
  ehl_result r0, r1, rc_res;
  double ulo = log(b.lo), uhi = log(b.hi), glo, ghi, u = 0, L, h = 1e-5;
  double slope, dL, Lstar, sigma;
  int rc = fixed_create(o, b.lo, b.hi, &f), iter = 0, status = GSL_CONTINUE;
  if (rc != EHL_SUCCESS)
    goto fail;
  /* the fixed grid's g is the table's to discretization error: a root
   * near a bracket end may sit just outside; widen a little */
  glo = g_of_u(ulo, &f);
  ghi = g_of_u(uhi, &f);
  for (int k = 0; k < 4 && isfinite(glo) && isfinite(ghi) && glo * ghi > 0;
       k++) {
    if (fabs(glo) < fabs(ghi))
      glo = g_of_u(ulo -= 0.02, &f);
    else
      ghi = g_of_u(uhi += 0.02, &f);
  }
  if (!isfinite(glo) || !isfinite(ghi)) {
    rc = f.status ? f.status : EHL_ENOCONV;
    goto fail;
  }
  if (glo * ghi > 0) {
    snprintf(msg, msglen, "the bracket [%.6g, %.6g] of the scan holds no "
             "sign change on the fixed grid", b.lo, b.hi);
    rc = EHL_ENOCONV;
    goto fail;
  }
  rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs || gsl_root_fsolver_set(rs, &F, ulo, uhi) != GSL_SUCCESS) {
    rc = rs ? f.status ? f.status : EHL_ENOCONV : EHL_ENOMEM;
    goto fail;
  }
  while (status == GSL_CONTINUE && iter++ < so->max_iter) {
    if (gsl_root_fsolver_iterate(rs) != GSL_SUCCESS)
      break;
    u = gsl_root_fsolver_root(rs);
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(rs),
                                    gsl_root_fsolver_x_upper(rs), so->xtol, 0);
  }
  if (status != GSL_SUCCESS) {
    rc = f.status ? f.status : EHL_ENOCONV;
    snprintf(msg, msglen, "Brent did not converge in [%.6g, %.6g] after %d "
             "iterations", b.lo, b.hi, iter);
    goto fail;
  }
  /* slopes of every quantity on the fixed grid, forward difference */
  L = exp(u);
  if (fixed_solve(&f, L) != EHL_SUCCESS)
    goto fail_solve;
  r0 = f.r;
  if (fixed_solve(&f, L * (1 + h)) != EHL_SUCCESS)
    goto fail_solve;
  r1 = f.r;
  slope = (r1.lambda.value - r0.lambda.value) / (L * h);
  /* the root with error bars, then one Newton step */
  rc = ehl_compute(o, L, T, &rc_res);
  if (rc != EHL_SUCCESS) {
    snprintf(msg, msglen, "ehl_compute at Lambda = %.9g: %.150s", L,
             rc_res.message[0] ? rc_res.message : ehl_strerror(rc));
    goto fail;
  }
  dL = -(rc_res.lambda.value - lambda_s) / slope;
  Lstar = L + dL;
  /* the error of lambda at fixed Lambda moves the root by err / |slope|;
   * the step itself used the fixed grid's slope, allow 1% of it */
  sigma = rc_res.lambda.error / fabs(slope) + 0.01 * fabs(dL) +
          1e-13 * Lstar;
  st->Lambda.value = Lstar;
  st->Lambda.error = sigma;
  st->slope = slope;
  st->iterations = iter;
  st->result = rc_res;
  for (size_t k = 0; k < sizeof moving / sizeof moving[0]; k++) {
    ehl_estimate *q = field(&st->result, moving[k]);
    double d = (field(&r1, moving[k])->value - field(&r0, moving[k])->value) /
               (L * h);
    if (!isfinite(q->value) || !isfinite(d))
      continue;
    q->value += d * dL;
    q->error += fabs(d) * sigma;
  }
  st->result.Lambda = Lstar;
  st->result.T = T;
  st->result.Omega.value = Lstar - lambda_s;
  st->result.Omega.error = sigma;
  st->result.lambda.value = lambda_s;
  st->result.lambda.error = 0;
  {
    double kE = ehl_model_of(o->problem.substrate)->k_E;
    st->result.D.value = kE * st->result.E.value + T;
    st->result.D.error = kE * st->result.E.error;
  }
  gsl_root_fsolver_free(rs);
  ehl_solver_free(f.s);
  return EHL_SUCCESS;
fail_solve:
  rc = f.status;
  snprintf(msg, msglen, "%.150s", f.r.message[0] ? f.r.message : ehl_strerror(rc));
fail:
  if (!msg[0])
    snprintf(msg, msglen, "root in [%.6g, %.6g]: %s", b.lo, b.hi,
             f.s && ehl_solver_last_error(f.s)[0] ? ehl_solver_last_error(f.s)
                                                  : ehl_strerror(rc));
  gsl_root_fsolver_free(rs);
  ehl_solver_free(f.s);
  return rc ? rc : EHL_ENOCONV;
}

/* The most reversed sliding in the range, with an error bar: the table's
 * smallest lambda, refined by Brent's minimizer when it is interior and
 * then solved by ehl_compute at that Lambda.  At the minimum d lambda /
 * d Lambda = 0, so the location's error does not enter: the error bar is
 * lambda's own.  Without an interior minimum it stays the scan's value
 * (error NAN). */
static void most_reversed(const ehl_options *opts, const ehl_options *fixed,
                          double T, size_t m, const double *Ls,
                          const double *lam, ehl_states *out)
{
  size_t imin = 0;
  double at, ext;
  ehl_result r;
  out->lambda_extremum_error = NAN;
  if (!(T > 0)) /* the reversed translation needs T > 0 */
    return;
  for (size_t i = 1; i < m; i++)
    if (lam[i] < lam[imin])
      imin = i;
  if (imin == 0 || imin + 1 >= m)
    return;
  if (refine_extremum(fixed, 0.0, T, Ls[imin - 1], Ls[imin], Ls[imin + 1],
                      1.0, &at, &ext) != EHL_SUCCESS)
    return;
  if (ehl_compute(opts, at, T, &r) != EHL_SUCCESS)
    return;
  out->lambda_extremum = r.lambda.value;
  out->lambda_extremum_error = r.lambda.error;
  out->Lambda_extremum = at;
}

/* The converged rows of tab inside [Lambda_min, Lambda_max], in order:
 * their Lambda into Ls, their sliding speed at T into lam; their number,
 * or (size_t)-1 if the table is not sorted (message in out). */
static size_t usable_rows(const ehl_options *o, const ehl_sliding_options *so,
                          double T, const ehl_result *tab, size_t count,
                          double *Ls, double *lam, ehl_states *out)
{
  size_t m = 0;
  for (size_t i = 0; i < count; i++) {
    const ehl_result *r = &tab[i];
    if (!r->converged || !isfinite(r->A.value) || !(r->B.value > 0) ||
        r->Lambda < so->Lambda_min * (1 - 1e-12) ||
        r->Lambda > so->Lambda_max * (1 + 1e-12))
      continue;
    if (m > 0 && !(r->Lambda > Ls[m - 1])) {
      snprintf(out->message, sizeof out->message,
               "the table is not sorted by Lambda");
      return (size_t)-1;
    }
    Ls[m] = r->Lambda;
    lam[m++] = ehl_sliding_speed(o->problem.substrate, r->Lambda, r->A.value,
                                 r->B.value, T);
  }
  return m;
}

/* Brackets of the roots of lam(Lambda) = lambda_s over the m scan points:
 * sign changes, and the folds between table points, each refined
 * (refine_extremum) where g keeps one sign on both sides of a table
 * extremum and may hide two roots; their number (at most max). */
static size_t find_brackets(const ehl_options *o, double lambda_s, double T,
                            size_t m, const double *Ls, const double *lam,
                            bracket *br, size_t max, ehl_states *out)
{
  size_t nb = 0;
  for (size_t i = 0; i + 1 < m && nb + 2 <= max; i++) {
    double g0 = lam[i] - lambda_s, g1 = lam[i + 1] - lambda_s;
    if ((g0 < 0) != (g1 < 0)) {
      br[nb++] = (bracket){Ls[i], Ls[i + 1]};
      continue;
    }
    if (i + 2 < m) {
      double g2 = lam[i + 2] - lambda_s;
      int is_min = lam[i + 1] < lam[i] && lam[i + 1] < lam[i + 2];
      int is_max = lam[i + 1] > lam[i] && lam[i + 1] > lam[i + 2];
      if ((is_min && g1 > 0 && g2 > 0) || (is_max && g1 < 0 && g2 < 0)) {
        double at, ext, sign = is_min ? 1.0 : -1.0;
        int erc = refine_extremum(o, lambda_s, T, Ls[i], Ls[i + 1],
                                  Ls[i + 2], sign, &at, &ext);
        if (erc == EHL_SUCCESS && is_min)
          out->lambda_extremum = fmin(out->lambda_extremum, ext);
        if (erc == EHL_SUCCESS && (ext - lambda_s) * g1 < 0) {
          br[nb++] = (bracket){Ls[i], at};
          br[nb++] = (bracket){at, Ls[i + 2]};
          i++;               /* both intervals are done */
        }
      }
    }
  }
  return nb;
}

/* The scan of so->points log-spaced Lambda (failed rows are skipped by
 * usable_rows); NULL if out of memory. */
static ehl_result *scan(const ehl_options *o, const ehl_sliding_options *so)
{
  size_t count = (size_t)so->points;
  ehl_result *own = calloc(count, sizeof *own);
  double *Ls = malloc(count * sizeof *Ls);
  if (own && Ls) {
    for (size_t i = 0; i < count; i++)
      Ls[i] = so->Lambda_min * pow(so->Lambda_max / so->Lambda_min,
                                   (double)i / (double)(count - 1));
    Ls[count - 1] = so->Lambda_max;
    ehl_scan_table(o, Ls, count, own);
  } else {
    free(own);
    own = NULL;
  }
  free(Ls);
  return own;
}

int ehl_sliding_states(const ehl_options *opts, const ehl_sliding_options *so_in,
                       double lambda_s, double T, const ehl_result *table,
                       size_t count, ehl_states *out)
{
  ehl_options o;
  ehl_sliding_options so;
  ehl_result *own = NULL;
  const ehl_result *tab = table;
  double *Ls = NULL, *lam = NULL, t0 = now_s();
  bracket br[2 * EHL_STATES_MAX + 4];
  size_t nb, m;
  int rc = EHL_SUCCESS;

  if (!out)
    return EHL_EINVAL;
  memset(out, 0, sizeof *out);
  fill_options(opts, &o);
  if (so_in)
    so = *so_in;
  else
    ehl_sliding_options_default(&so);
  if (!isfinite(lambda_s) || !isfinite(T) || !(so.Lambda_min > 0) ||
      !(so.Lambda_max > so.Lambda_min) || !isfinite(so.Lambda_max) ||
      (!table && so.points < 2) || (table && count < 2) ||
      !(so.xtol > 0) || so.max_iter < 1) {
    snprintf(out->message, sizeof out->message, "invalid argument");
    return EHL_EINVAL;
  }
  if (!table) {
    count = so.points;
    tab = own = scan(&o, &so);
  }
  Ls = malloc(count * sizeof *Ls);
  lam = malloc(count * sizeof *lam);
  if (!tab || !Ls || !lam) {
    rc = EHL_ENOMEM;
    goto done;
  }
  m = usable_rows(&o, &so, T, tab, count, Ls, lam, out);
  if (m == (size_t)-1) {
    rc = EHL_EINVAL;
    goto done;
  }
  out->scan_points = m;
  if (m < 2) {
    snprintf(out->message, sizeof out->message,
             "fewer than 2 converged scan points in [%g, %g]",
             so.Lambda_min, so.Lambda_max);
    rc = EHL_ENOCONV;
    goto done;
  }
  out->lambda_at_min = lam[0];
  out->lambda_at_max = lam[m - 1];
  out->lambda_extremum = lam[0];
  for (size_t i = 1; i < m; i++)
    out->lambda_extremum = fmin(out->lambda_extremum, lam[i]);
  out->below = (lam[0] > 0 && lambda_s > 0 && lambda_s < lam[0]) ||
               (lam[0] < 0 && lambda_s < 0 && lambda_s > lam[0]);
  out->above = lambda_s > lam[m - 1];
  nb = find_brackets(&o, lambda_s, T, m, Ls, lam, br,
                     sizeof br / sizeof br[0], out);
  for (size_t k = 0; k < nb && out->count < EHL_STATES_MAX; k++) {
    char msg[200] = "";
    int src = solve_root(&o, &so, lambda_s, T, br[k],
                         &out->state[out->count], msg, sizeof msg);
    if (src == EHL_SUCCESS) {
      out->count++;
    } else if (rc == EHL_SUCCESS) {
      rc = src;
      snprintf(out->message, sizeof out->message, "%s", msg);
    }
  }
  if (nb > EHL_STATES_MAX && rc == EHL_SUCCESS)
    snprintf(out->message, sizeof out->message,
             "more than %d states; only the first are reported",
             EHL_STATES_MAX);
  most_reversed(opts, &o, T, m, Ls, lam, out);
done:
  if (rc == EHL_ENOMEM)
    snprintf(out->message, sizeof out->message, "out of memory");
  free(own);
  free(Ls);
  free(lam);
  out->wall_s = now_s() - t0;
  return rc;
}

/* ---------------------------------------------------- interpolation */

#include <gsl/gsl_interp.h>

/* interpolated columns: value (log or not) and error */
enum { IC_C, IC_A, IC_B, IC_E, IC_HMIN, IC_H0, IC_PMAX, IC_COUNT };
static const int ic_log[IC_COUNT] = {0, 1, 1, 0, 1, 1, 1};
static const size_t ic_off[IC_COUNT] = {
  offsetof(ehl_result, c), offsetof(ehl_result, A), offsetof(ehl_result, B),
  offsetof(ehl_result, E), offsetof(ehl_result, h_min),
  offsetof(ehl_result, h0), offsetof(ehl_result, p_max),
};

struct ehl_table_interp {
  ehl_substrate substrate;
  size_t m;
  double *u;                   /* ln Lambda */
  double *y[IC_COUNT], *e[IC_COUNT];
  double *loo[IC_COUNT];       /* interpolation error at each row: see
                                  leave_one_out() */
  gsl_interp *ip[IC_COUNT];
  gsl_interp_accel *acc;       /* not thread-safe: one table per thread */
};

void ehl_table_interp_free(ehl_table_interp *t)
{
  if (!t)
    return;
  for (int k = 0; k < IC_COUNT; k++) {
    gsl_interp_free(t->ip[k]);
    free(t->y[k]);
    free(t->e[k]);
    free(t->loo[k]);
  }
  gsl_interp_accel_free(t->acc);
  free(t->u);
  free(t);
}

/* The interpolation error of column y at each row j: |y_j - I_j(u_j)|,
 * I_j the same interpolant through the other rows (Akima; the natural
 * cubic spline where 4 rows are left).  That is the error of a table
 * twice as coarse at the middle of its interval, where it is largest, so
 * it bounds the error of the whole table around row j (by 2^p for an
 * interpolant of order p).  An end row, whose removal would extrapolate,
 * takes its neighbour's.  One such error can vanish by chance (the coarse
 * table's error changes sign between rows): ehl_table_interp_eval takes
 * the largest of the four rows nearest its interval (with two, analytic
 * tables had errors 9x their bars; with four, at most 0.45x).  Without this term the bars of --torque-curves
 * were the rows' own, 20 to 2000 times below the interpolation error
 * between the rows (thick, 2 and 5 rows per decade, doc/audit.md). */
static int leave_one_out(const double *u, const double *y, size_t m,
                         double *loo)
{
  double *uu = malloc((m - 1) * sizeof *uu), *yy = malloc((m - 1) * sizeof *yy);
  const gsl_interp_type *type = m - 1 >= 5 ? gsl_interp_akima : gsl_interp_cspline;
  gsl_interp *ip = gsl_interp_alloc(type, m - 1);
  int rc = EHL_SUCCESS;
  if (!uu || !yy || !ip) {
    rc = EHL_ENOMEM;
    goto done;
  }
  for (size_t j = 1; j + 1 < m; j++) {
    for (size_t i = 0, k = 0; i < m; i++)
      if (i != j) {
        uu[k] = u[i];
        yy[k++] = y[i];
      }
    if (gsl_interp_init(ip, uu, yy, m - 1) != 0) {
      rc = EHL_ENOMEM;
      goto done;
    }
    loo[j] = fabs(y[j] - gsl_interp_eval(ip, uu, yy, u[j], NULL));
  }
  loo[0] = loo[1];
  loo[m - 1] = loo[m - 2];
done:
  gsl_interp_free(ip);
  free(uu);
  free(yy);
  return rc;
}

int ehl_table_interp_create(const ehl_result *rows, size_t count,
                            ehl_table_interp **out)
{
  ehl_table_interp *t;
  size_t m = 0;
  if (!rows || !out)
    return EHL_EINVAL;
  *out = NULL;
  t = calloc(1, sizeof *t);
  if (!t)
    return EHL_ENOMEM;
  t->u = malloc(count * sizeof *t->u);
  for (int k = 0; k < IC_COUNT; k++) {
    t->y[k] = malloc(count * sizeof(double));
    t->e[k] = malloc(count * sizeof(double));
  }
  t->acc = gsl_interp_accel_alloc();
  for (int k = 0; k < IC_COUNT; k++)
    if (!t->y[k] || !t->e[k]) {
      ehl_table_interp_free(t);
      return EHL_ENOMEM;
    }
  if (!t->u || !t->acc) {
    ehl_table_interp_free(t);
    return EHL_ENOMEM;
  }
  for (size_t i = 0; i < count; i++) {
    const ehl_result *r = &rows[i];
    int ok = r->converged && r->Lambda > 0 && isfinite(r->Lambda);
    for (int k = 0; k < IC_COUNT && ok; k++) {
      const ehl_estimate *q =
          (const ehl_estimate *)((const char *)r + ic_off[k]);
      ok = isfinite(q->value) && (!ic_log[k] || q->value > 0);
    }
    if (!ok)
      continue;
    if (m > 0 && !(log(r->Lambda) > t->u[m - 1])) {
      ehl_table_interp_free(t);
      return EHL_EINVAL;
    }
    t->substrate = r->substrate;
    t->u[m] = log(r->Lambda);
    for (int k = 0; k < IC_COUNT; k++) {
      const ehl_estimate *q =
          (const ehl_estimate *)((const char *)r + ic_off[k]);
      t->y[k][m] = ic_log[k] ? log(q->value) : q->value;
      t->e[k][m] = isfinite(q->error) ? q->error : 0;
    }
    m++;
  }
  t->m = m;
  if (m < 5) {                 /* Akima needs 5 points */
    ehl_table_interp_free(t);
    return EHL_EINVAL;
  }
  for (int k = 0; k < IC_COUNT; k++) {
    t->ip[k] = gsl_interp_alloc(gsl_interp_akima, m);
    t->loo[k] = malloc(m * sizeof(double));
    if (!t->ip[k] || !t->loo[k] ||
        gsl_interp_init(t->ip[k], t->u, t->y[k], m) != 0 ||
        leave_one_out(t->u, t->y[k], m, t->loo[k]) != EHL_SUCCESS) {
      ehl_table_interp_free(t);
      return EHL_ENOMEM;
    }
  }
  *out = t;
  return EHL_SUCCESS;
}

void ehl_table_interp_range(const ehl_table_interp *t, double *Lambda_min,
                            double *Lambda_max)
{
  if (Lambda_min)
    *Lambda_min = t ? exp(t->u[0]) : NAN;
  if (Lambda_max)
    *Lambda_max = t ? exp(t->u[t->m - 1]) : NAN;
}

int ehl_table_interp_eval(const ehl_table_interp *t, double Lambda, double T,
                          ehl_result *r)
{
  double u;
  size_t i;
  double w;
  if (!t || !r || !(Lambda > 0) || !isfinite(T))
    return EHL_EINVAL;
  u = log(Lambda);
  /* the ends exactly, despite exp/log round-off */
  if (u < t->u[0] && u > t->u[0] - 1e-12)
    u = t->u[0];
  if (u > t->u[t->m - 1] && u < t->u[t->m - 1] + 1e-12)
    u = t->u[t->m - 1];
  if (u < t->u[0] || u > t->u[t->m - 1])
    return EHL_EINVAL;
  memset(r, 0, sizeof *r);
  i = gsl_interp_accel_find(t->acc, t->u, t->m, u);
  if (i >= t->m - 1)
    i = t->m - 2;
  w = (u - t->u[i]) / (t->u[i + 1] - t->u[i]);
  for (int k = 0; k < IC_COUNT; k++) {
    ehl_estimate *q = (ehl_estimate *)((char *)r + ic_off[k]);
    double y = gsl_interp_eval(t->ip[k], t->u, t->y[k], u, t->acc);
    /* the interpolation error: zero at the rows, at most the larger of
     * its two rows' leave-one-out errors (above) inside */
    double dy = 4 * w * (1 - w) * fmax(fmax(t->loo[k][i], t->loo[k][i + 1]),
                                       fmax(t->loo[k][i > 0 ? i - 1 : 0],
                                            t->loo[k][i + 2 < t->m ? i + 2 : i + 1]));
    q->value = ic_log[k] ? exp(y) : y;
    q->error = (1 - w) * t->e[k][i] + w * t->e[k][i + 1];
    q->error += ic_log[k] ? q->value * expm1(dy) : dy;
  }
  r->substrate = t->substrate;
  r->Lambda = Lambda;
  r->converged = 1;
  r->x_h_min.value = r->x_p_max.value = NAN;
  r->outlet_offset.value = r->inlet_width.value = NAN;
  r->x_rupture.value = r->cavitated_length.value = NAN;
  ehl_apply_torque(r, T);
  return EHL_SUCCESS;
}
