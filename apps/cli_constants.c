/* cli_constants.c -- ehl-spectral --constants [--substrate S] [--format F].
 *
 * Every constant is computed here from ehl_compute() solves (values with
 * grid-refinement error bars) and, for limits, an extrapolation in Lambda
 * with the correction terms of the asymptotic structure
 * (ehl_extrapolate_limit(): degree-d against degree-(d-1) polynomial in
 * the correction variable s; their spread, plus the data errors, is the
 * error bar).  Nothing is typed in; the closed forms of doc/model.md are
 * printed beside two of them as a check, never instead of them.
 *
 * Solves and their cost (2 cores, -O2; about 18 s in all on the graded
 * grid): thick small Lambda 1e-3..1e-12 (10, at tol max(--tol, 1e-5),
 * those whose h_min bar exceeds 1e-5 relative again on twice their n:
 * H_star 0.3881185 +- 2.2e-6, H_min 0.2941974 +- 4.2e-6, outlet_offset
 * 0.23039 +- 1.7e-4; at tol 1e-6 the 1e-12 solve fails its tol), thin
 * small Lambda 1e-3..1e-12 (10; thin_H_star 0.2721621 +- 6.8e-6 against
 * the closed form 0.2721655, thin_rolling_ratio 0.9433020 +- 1.8e-5 on the
 * terms of ehl_extrapolate_limit_terms(), where the cubic in s gave
 * 0.94358 +- 5.4e-4); the small-Lambda limits of h0 and h_min are
 * degree-3 fits checked against degree 2 and 4 (over 1e-2..1e-4, the reach
 * of the clustered grid, degree 2 against 1 left H_star at 0.388 +-
 * 0.0036), large Lambda 1e2..1e5 (4 per substrate, each solved with the
 * default domain and with one twice as long: their difference is the
 * domain truncation error, which the grid-refinement bar does not see),
 * about 12 solves per Brent root of c, and the Reynolds outlet's thick
 * small Lambda 1e-3..1e-10 (6 on the graded n = 3200, 3.0 s of the thick
 * run's 18.6 s on an idle machine: H_min_cavitating 0.309017 +- 2.6e-5,
 * outlet_offset_cavitating -0.0979 +- 9.6e-4, and their h0 limit 0.3881178
 * +- 2.8e-6, H_star within the bars; the rupture pinned on a node), the
 * Reynolds outlet's rigid limits (4 thick solves 1e2..1e5 on n = 1600
 * and 4 thin on n = 6400, each twice for the domain: rigid_h0_cavitating
 * 0.12984306 +- 8e-6 against 2K/pi = 0.12984307, and the rupture and rolling ratio beside X_r and
 * (1 - r)/(1 + r)) and the thin coating's small Lambda with it (10 solves
 * on n = 6400: thin_H_star_cavitating, thin_rolling_ratio_cavitating). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>


#include "ehl.h"
#include "cli_constants.h"
#include "cli_output.h"

#define MAXPTS 16

typedef struct {
  const char *name;
  int have;
  ehl_estimate e;
  int has_closed;
  double closed;
  char method[1024];
  /* the same fit on two disjoint halves of the points: the real spread of
   * the extrapolation, against which the bar is judged (no more than 10x
   * it) */
  int has_halves;
  ehl_estimate half[2];
} constant;

typedef struct {
  size_t m;
  double Lambda[MAXPTS];
  ehl_result r[MAXPTS];
  int ok;
} series;

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* m log-spaced Lambda from lo to hi, each an ehl_compute() solve with o
 * (torque-free).  With domain_check, each is solved again on a domain
 * twice as long (domain_factor 64, graded 256): that value is kept, and the change of
 * every quantity is added to its error bar.  With sharpen_hmin, a solve
 * whose h_min bar exceeds 1e-5 relative (tol bounds c, A and B, not
 * h_min) is solved again on twice its n, within EHL_GRADED_MAX_N, and the
 * smaller bar kept: from n/8 = 200 to 300 the Richardson levels of h_min
 * are not all asymptotic, and its bars were 5e-5 to 1.5e-4 at 1e-6 and
 * 1e-9 to 1e-11 (H_min's data error 3e-5, 1e-4 relative).  0, or -1
 * after a failure (reported on stderr). */
static int solve_series(const ehl_options *o, double lo, double hi, size_t m,
                        int domain_check, int sharpen_hmin, series *sr,
                        int verbose)
{
  sr->m = m;
  sr->ok = 0;
  for (size_t i = 0; i < m; i++) {
    double L = lo * pow(hi / lo, (double)i / (double)(m - 1));
    ehl_result *r = &sr->r[i];
    int rc;
    sr->Lambda[i] = L;
    rc = ehl_compute(o, L, 0.0, r);
    if (rc == EHL_SUCCESS && domain_check) {
      ehl_options o2 = *o;
      ehl_result r2;
      /* twice the default domain of these large-Lambda solves (32 L; the
       * graded grid's 128 L) */
      o2.problem.domain_factor = o->tuning.grid == EHL_GRID_GRADED ? 256 : 64;
      rc = ehl_compute(&o2, L, 0.0, &r2);
      if (rc == EHL_SUCCESS) {
#define DOM(q) r2.q.error += fabs(r2.q.value - r->q.value)
        DOM(c); DOM(A); DOM(B); DOM(h0); DOM(h_min); DOM(Omega); DOM(lambda);
        if (isfinite(r2.x_rupture.value)) /* a cavitating solve */
          DOM(x_rupture);
#undef DOM
        *r = r2;
      }
    }
    if (rc == EHL_SUCCESS && sharpen_hmin &&
        r->h_min.error > 1e-5 * fabs(r->h_min.value) &&
        2 * r->n <= EHL_GRADED_MAX_N) {
      ehl_options o2 = *o;
      ehl_result r2;
      o2.tuning.n = 2 * r->n;
      if (ehl_compute(&o2, L, 0.0, &r2) == EHL_SUCCESS &&
          r2.converged && r2.h_min.error < r->h_min.error)
        *r = r2;
    }
    if (rc != EHL_SUCCESS || !r->converged) {
      cli_error("--constants: the solve at Lambda = %g (%s) failed: %s", L,
                ehl_substrate_name(o->problem.substrate),
                r->message);
      return -1;
    }
    if (verbose)
      fprintf(stderr,
              "constants: %s Lambda=%.6g c=%.10g h0=%.10g "
              "h_min=%.10g off=%.8g A=%.10g B=%.10g Omega=%.10g+-%.2g "
              "(%.2fs)\n",
              ehl_substrate_name(o->problem.substrate), L,
              r->c.value, r->h0.value, r->h_min.value, r->outlet_offset.value,
              r->A.value, r->B.value, r->Omega.value, r->Omega.error,
              r->wall_s);
  }
  sr->ok = 1;
  return 0;
}

/* The text a limit's method ends with: its fits' spread against its value */
static const char *convergence_note(double err, double value)
{
  return err > 0.1 * fabs(value)    ? "; NOT CONVERGED"
         : err > 0.01 * fabs(value) ? "; converges slowly: the fits differ by "
                                      "more than 1 %"
                                    : "";
}

/* c's value and bar; its method text so far into head */
static void set_limit(constant *c, double value, double err, char *head)
{
  c->have = 1;
  c->e.value = value;
  c->e.error = err;
  memcpy(head, c->method, sizeof c->method);
}

/* The fit of the first nterms of terms on each half of the m points
 * (the larger s first), where each half has enough points: c->half[]. */
static void disjoint_halves(constant *c, size_t m, const double *s,
                            const double *y, const double *yerr,
                            size_t nterms, const ehl_limit_term *terms)
{
  size_t h = m / 2;
  ehl_limit a, b;
  c->has_halves = 0;
  if (h < nterms + 1 || m - h < nterms + 1)
    return;
  if (ehl_extrapolate_limit_terms(h, s, y, yerr, nterms, terms, &a) !=
          EHL_SUCCESS ||
      ehl_extrapolate_limit_terms(m - h, s + h, y + h, yerr ? yerr + h : NULL,
                                  nterms, terms, &b) != EHL_SUCCESS)
    return;
  c->has_halves = 1;
  c->half[0] = a.limit;
  c->half[1] = b.limit;
}

static void append_halves(constant *c, const double *Lambda, size_t m)
{
  size_t len = strlen(c->method), h = m / 2;
  double spread;
  if (!c->has_halves || len + 1 >= sizeof c->method)
    return;
  spread = fabs(c->half[0].value - c->half[1].value);
  snprintf(c->method + len, sizeof c->method - len,
           "; the same fit on disjoint halves, Lambda = %.3g..%.3g: %.7g +- "
           "%.2g, %.3g..%.3g: %.7g +- %.2g (their spread %.2g, the bar %.2g "
           "times it)", Lambda[0], Lambda[h - 1], c->half[0].value,
           c->half[0].error, Lambda[h], Lambda[m - 1], c->half[1].value,
           c->half[1].error, spread, spread > 0 ? c->e.error / spread : INFINITY);
}

/* The limit of y_i as s_i -> 0 by ehl_extrapolate_limit() of `degree`,
 * with the error bar widened, if need be, to reach the fits of degree
 * degree+1 .. maxdeg too (a check that the next terms do not move it
 * further).  Writes the value, the error and the fits into c. */
static int limit_of(constant *c, size_t m, const double *s, const double *y,
                    const double *yerr, int degree, int maxdeg,
                    const char *what)
{
  ehl_limit lim, more;
  double err;
  char fits[256] = "";
  size_t used = 0;
  if (ehl_extrapolate_limit(m, s, y, yerr, degree, &lim) != EHL_SUCCESS)
    return -1;
  err = lim.limit.error;
  used += (size_t)snprintf(fits, sizeof fits, "degree %d: %.7g, %d: %.7g",
                           degree - 1, lim.low, degree, lim.high);
  for (int d = degree + 1; d <= maxdeg && (size_t)d + 2 <= m; d++)
    if (ehl_extrapolate_limit(m, s, y, yerr, d, &more) == EHL_SUCCESS) {
      double e = fabs(more.high - lim.high) + lim.data_error;
      if (e > err)
        err = e;
      if (used < sizeof fits)
        used += (size_t)snprintf(fits + used, sizeof fits - used,
                                 ", %d: %.7g", d, more.high);
    }
  char head[sizeof c->method];
  set_limit(c, lim.limit.value, err, head);
  snprintf(c->method, sizeof c->method,
           "%.400s; least squares in %s over %zu points, value of the degree-%d "
           "fit at 0 (fits %s), error = spread of the fits + data errors "
           "%.2g%s", head, what, m, degree, fits, lim.data_error,
           convergence_note(err, lim.limit.value));
  return 0;
}

/* limit_of() with the terms of ehl_extrapolate_limit_terms(): the value
 * of the fit by the first nterms of terms (nterms + 1 given: the bar is
 * widened to reach the fit with one more), named in names. */
static int limit_of_terms(constant *c, size_t m, const double *s,
                          const double *y, const double *yerr, size_t nterms,
                          const ehl_limit_term *terms, const char *names,
                          const char *what)
{
  ehl_limit lim, more;
  double err;
  char head[sizeof c->method];
  if (ehl_extrapolate_limit_terms(m, s, y, yerr, nterms, terms, &lim) !=
      EHL_SUCCESS)
    return -1;
  err = lim.limit.error;
  if (m >= nterms + 2 && ehl_extrapolate_limit_terms(m, s, y, yerr,
                                                     nterms + 1, terms,
                                                     &more) == EHL_SUCCESS)
    err = fmax(err, fabs(more.high - lim.high) + lim.data_error);
  else
    more.high = NAN;
  set_limit(c, lim.limit.value, err, head);
  snprintf(c->method, sizeof c->method,
           "%.400s; least squares in %s over %zu points on the terms %s, "
           "value of the %zu-term fit at 0 (fits of %zu, %zu, %zu terms: "
           "%.7g, %.7g, %.7g), error = spread of the fits + data errors "
           "%.2g%s", head, what, m, names, nterms, nterms - 1, nterms,
           nterms + 1, lim.low, lim.high, more.high, lim.data_error,
           convergence_note(err, lim.limit.value));
  return 0;
}

/* Lambda_c0: the zero of c(Lambda), torque-free.  A bracket from a scan
 * (Lambda = 0.5 * 2^k, cheap solves at tol 1e-3), then ehl_c_zero(): GSL
 * Brent in ln Lambda on ehl_compute() solves at the requested tol; error =
 * (c's error bar + |c|) / |dc/dLambda| + half the final bracket. */
static void c_zero(constant *c, const ehl_options *o)
{
  ehl_options cheap = *o;
  ehl_result r;
  double lo = 0.5, clo = NAN, slope;
  int solves;
  cheap.driver.tol = 1e-3;
  for (int k = 0; k < 14; k++) {
    double L = 0.5 * pow(2, k);
    if (ehl_compute(&cheap, L, 0, &r) != EHL_SUCCESS)
      return;
    if (k > 0 && clo * r.c.value < 0) {
      char how[64];
      if (ehl_c_zero(o, lo, L, &c->e, &slope, &solves) != EHL_SUCCESS)
        return;
      c->have = 1;
      /* on a fixed grid the tolerance does not choose the grid */
      if (o->tuning.n > 0)
        snprintf(how, sizeof how, "each on the fixed grid n = %zu",
                 o->tuning.n);
      else
        snprintf(how, sizeof how, "tol %g", o->driver.tol);
      snprintf(c->method, sizeof c->method,
               "zero of c(Lambda), T = 0: bracket [%g, %g] from a scan, GSL "
               "Brent in ln Lambda on %d ehl_compute solves (%s); error "
               "= c's error bar / |dc/dLambda| (dc/dLambda = %.6g) + root "
               "tolerance",
               lo, L, solves, how, slope);
      return;
    }
    lo = L;
    clo = r.c.value;
  }
}

/* disjoint_halves() and its text for c's fit: terms (nterms = degree) or
 * the polynomial of degree */
static void halves_of(constant *c, const series *sr, const double *s,
                      const double *y, const double *ye, int degree,
                      const ehl_limit_term *terms)
{
  ehl_limit_term poly[8];
  size_t nterms = terms ? (size_t)degree : (size_t)degree + 1;
  if (!c->have || nterms > 8)
    return;
  if (!terms) {
    for (int k = 0; k <= degree; k++)
      poly[k] = (ehl_limit_term){k, 0};
    terms = poly;
  }
  disjoint_halves(c, sr->m, s, y, ye, nterms, terms);
  append_halves(c, sr->Lambda, sr->m);
}

/* H = q / Lambda^p as Lambda -> 0 from the small-Lambda series, in
 * s = Lambda^sp.  which: 0 h0, 1 h_min, 2 outlet_offset (x_hmin - 1). */
static void small_limit(constant *c, const series *sr, int which, double p,
                        double sp, const char *sname, int degree, int maxdeg)
{
  double s[MAXPTS], y[MAXPTS], ye[MAXPTS];
  for (size_t i = 0; i < sr->m; i++) {
    const ehl_result *r = &sr->r[i];
    const ehl_estimate *q = which == 0 ? &r->h0 : which == 1 ? &r->h_min
                                                              : &r->outlet_offset;
    double scale = pow(sr->Lambda[i], p);
    s[i] = pow(sr->Lambda[i], sp);
    y[i] = q->value / scale;
    ye[i] = q->error / scale;
  }
  snprintf(c->method, sizeof c->method, "limit of %s/Lambda^%.4g, Lambda = "
           "%.3g..%.3g (ehl_compute each)",
           which == 0 ? "h0" : which == 1 ? "h_min" : "(x_hmin - 1)", p,
           sr->Lambda[0], sr->Lambda[sr->m - 1]);
  limit_of(c, sr->m, s, y, ye, degree, maxdeg, sname);
  halves_of(c, sr, s, y, ye, degree, NULL);
}

/* Torque-free Omega/lambda^k (k = 0 for Omega/lambda: kind 0; kind 1:
 * Omega/lambda^k) in s = Lambda^sp, from series sr. */
static void omega_limit(constant *c, const series *sr, double k, double sp,
                        const char *sname, const char *what, int degree,
                        int maxdeg, const ehl_limit_term *terms,
                        const char *names)
{
  double s[MAXPTS], y[MAXPTS], ye[MAXPTS];
  for (size_t i = 0; i < sr->m; i++) {
    const ehl_result *r = &sr->r[i];
    double l = r->lambda.value, O = r->Omega.value;
    s[i] = pow(sr->Lambda[i], sp);
    y[i] = O / pow(l, k);
    /* d(O l^-k) = l^-k dO - k O l^-k-1 dl; dl = dO (lambda = Lambda - O) */
    ye[i] = fabs(pow(l, -k) + k * O * pow(l, -k - 1)) * r->Omega.error;
  }
  snprintf(c->method, sizeof c->method, "%s, T = 0, Lambda = %.3g..%.3g",
           what, sr->Lambda[0], sr->Lambda[sr->m - 1]);
  if (terms)
    limit_of_terms(c, sr->m, s, y, ye, (size_t)degree, terms, names, sname);
  else
    limit_of(c, sr->m, s, y, ye, degree, maxdeg, sname);
  halves_of(c, sr, s, y, ye, degree, terms);
}

/* T_back_min (thick).  Omega(Lambda; T) = (Lambda/2)(1 - (3A - 6 pi T)/B)
 * < 0 exactly when T < f(Lambda) = (3A - B)/(6 pi) (B > 0).  For T < 0 the
 * sliding speed lambda = (Lambda/2)(1 + (3A - 6 pi T)/B) is > 0 for every
 * Lambda, so every state with lambda > 0 is some Lambda in (0, inf), and
 * "Omega < 0 for every lambda > 0" means T < f(Lambda) for all Lambda:
 * T_back_min = inf over Lambda of f.  f < 0 (torque-free rolling has
 * Omega > 0), f -> 0 as Lambda -> 0 (B ~ Lambda^(2/5) >> A ~ Lambda^(4/5))
 * and f decreases with Lambda over all the solves made here (checked
 * below; an interior minimum would be reported instead), so the infimum
 * is the limit Lambda -> inf, not attained: extrapolated in
 * s = Lambda^(-2/3) like K_third (3A - B = -2 Omega B / Lambda, the same
 * correction structure).  Every torque below it (strictly) back-spins the
 * cylinder at every sliding speed. */
static void back_spin(constant *c, const series *small, const series *mid,
                      const series *large)
{
  const series *all[3] = {small, mid, large};
  double prevL = 0, prevf = 0, s[MAXPTS], y[MAXPTS], ye[MAXPTS];
  int monotone = 1;
  for (int k = 0; k < 3; k++)
    if (all[k] && all[k]->ok)
      for (size_t i = 0; i < all[k]->m; i++) {
        /* small: decreasing Lambda; walk each series by increasing Lambda */
        size_t j = k == 0 ? all[k]->m - 1 - i : i;
        const ehl_result *r = &all[k]->r[j];
        double f = ehl_back_spin_torque(EHL_THICK, r->A.value, r->B.value);
        if (prevL > 0 && all[k]->Lambda[j] > prevL && f > prevf)
          monotone = 0;
        prevL = all[k]->Lambda[j];
        prevf = f;
      }
  for (size_t i = 0; i < large->m; i++) {
    const ehl_result *r = &large->r[i];
    s[i] = pow(large->Lambda[i], -2.0 / 3);
    y[i] = ehl_back_spin_torque(EHL_THICK, r->A.value, r->B.value);
    ye[i] = (3 * r->A.error + r->B.error) / ehl_torque_factor(EHL_THICK);
  }
  snprintf(c->method, sizeof c->method, "inf over Lambda of (3A - B)/(6 pi) "
           "(below it Omega < 0 for every lambda > 0); (3A - B)/(6 pi) %s "
           "over the Lambda solved, so the infimum is its limit Lambda "
           "-> inf, from Lambda = %.3g..%.3g",
           monotone ? "decreases monotonically"
                    : "is NOT monotone (error set to |value|)",
           large->Lambda[0],
           large->Lambda[large->m - 1]);
  if (limit_of(c, large->m, s, y, ye, 2, 3, "s = Lambda^(-2/3)") == 0 &&
      !monotone)
    c->e.error = fabs(c->e.value);   /* not a limit we can vouch for */
}

/* A closed form of the torque-free Omega(lambda) (thick) over the whole
 * range.  With r = 3A/B, Omega/lambda = (1 - r)/(1 + r) = 1/(1 + 2 s):
 *   Omega = lambda / (1 + 2 s),  s = a lambda^p (1 + (lambda/lc)^w)^((2/3 - p)/w),
 *   a = lc^(2/3 - p) / (2 K_third),
 * which has both limits for any parameters: Omega/lambda -> 1 as
 * lambda -> 0 and Omega -> K_third lambda^(1/3) as lambda -> inf.  p, w,
 * lc are fitted (GSL Nelder-Mead, least squares in ln Omega) to the
 * program's own torque-free solves; the constant's value is the maximum
 * relative error of the fit over them, its error the largest relative
 * error bar of the data. */
static void omega_closed_form(constant *c, double K, const series **all,
                              int nall)
{
  double lam[3 * MAXPTS], Om[3 * MAXPTS], data_err = 0;
  size_t m = 0;
  ehl_omega_form f;
  for (int k = 0; k < nall; k++)
    for (size_t i = 0; all[k] && all[k]->ok && i < all[k]->m; i++) {
      const ehl_result *r = &all[k]->r[i];
      if (r->Omega.value > 0 && r->lambda.value > 0) {
        lam[m] = r->lambda.value;
        Om[m++] = r->Omega.value;
        data_err = fmax(data_err, r->Omega.error / r->Omega.value);
      }
    }
  if (ehl_fit_omega_form(m, lam, Om, K, &f) != EHL_SUCCESS)
    return;
  c->have = 1;
  c->e.value = f.max_rel_error;
  c->e.error = data_err;
  snprintf(c->method, sizeof c->method,
           "maximum relative error of the closed form Omega = lambda / "
           "(1 + 2 s), s = a lambda^p (1 + (lambda/lc)^w)^((2/3 - p)/w), "
           "a = lc^(2/3 - p) / (2 K_third), with p = %.6f, w = %.6f, "
           "lc = %.6f, K_third = %.7f, fitted (least squares in ln Omega, "
           "GSL Nelder-Mead, %d iterations) to %zu torque-free solves, "
           "lambda = %.3g..%.3g; both limits hold for any p, w, lc",
           f.p, f.w, f.lc, K, f.iterations, m, lam[0], lam[m - 1]);
}

static void print_json(const constant *c, size_t n)
{
  int first = 1;
  printf("{\n");
  for (size_t i = 0; i < n; i++) {
    if (!c[i].have)
      continue;
    printf("%s  ", first ? "" : ",\n");
    cli_json_string(stdout, c[i].name);
    printf(": {");
    cli_json_num(stdout, "value", c[i].e.value, 1);
    cli_json_num(stdout, "error", c[i].e.error, 1);
    if (c[i].has_closed)
      cli_json_num(stdout, "closed_form", c[i].closed, 1);
    if (c[i].has_halves) {
      printf("\"halves\": [{");
      cli_json_num(stdout, "value", c[i].half[0].value, 1);
      cli_json_num(stdout, "error", c[i].half[0].error, 0);
      printf("}, {");
      cli_json_num(stdout, "value", c[i].half[1].value, 1);
      cli_json_num(stdout, "error", c[i].half[1].error, 0);
      printf("}], ");
    }
    cli_json_text(stdout, "method", c[i].method, 0);
    printf("}");
    first = 0;
  }
  printf("\n}\n");
}

static void print_text(const constant *c, size_t n, double wall)
{
  int width = 20;       /* the longest name sets the column */
  for (size_t i = 0; i < n; i++)
    if ((int)strlen(c[i].name) > width)
      width = (int)strlen(c[i].name);
  for (size_t i = 0; i < n; i++) {
    if (!c[i].have) {
      printf("%-*s (not computed)\n", width, c[i].name);
      continue;
    }
    printf("%-*s %.10g ± %.2g", width, c[i].name, c[i].e.value,
           c[i].e.error);
    if (c[i].has_closed)
      printf("   (closed form %.10g)", c[i].closed);
    printf("\n    %s\n", c[i].method);
  }
  printf("wall time %.1f s\n", wall);
}

/* H_min_cavitating (thick): h_min / Lambda^(3/5) as Lambda -> 0 with the
 * Reynolds outlet at P = 0 (doc/model.md sec. 8), from CAV_POINTS solves
 * Lambda = 1e-3..1e-10 on the fixed graded grid n = CAV_N (chosen when
 * cavitating bars did not extrapolate; with the rupture pinned on a node
 * of every level they do (doc/model.md sec. 8), and the fit's bar fell
 * from 1.7e-4 to 2.6e-5).  The same solves' h0 limit is printed beside it:
 * it is H_star within the bars (the inlet sets h0), so there is no
 * H_star_cavitating. */
#define CAV_POINTS 6
#define CAV_N 3200

/* The cavitating series' h0 limit and its distance from H_star, appended
 * to c's method */
static void append_h0_check(constant *c, const series *sr,
                            const constant *hstar)
{
  constant h0c;
  size_t len = strlen(c->method);
  memset(&h0c, 0, sizeof h0c);
  small_limit(&h0c, sr, 0, 0.6, 0.2, "s = Lambda^(1/5)", 3, 4);
  if (!h0c.have || len + 1 >= sizeof c->method)
    return;
  snprintf(c->method + len, sizeof c->method - len,
           "; h0/Lambda^0.6 of the same solves -> %.7g +- %.2g%s%s",
           h0c.e.value, h0c.e.error,
           !hstar->have ? ""
           : fabs(h0c.e.value - hstar->e.value) <=
                   h0c.e.error + hstar->e.error
               ? ", H_star within the bars (the inlet sets h0)"
               : ", NOT H_star within the bars",
           "");
}

/* The rigid limit with the Reynolds outlet (doc/model.md sec. 8): from
 * CAV_LARGE solves Lambda = 1e2..1e5 on the fixed graded grid of n
 * intervals (thick 1600, 0.5 s a solve, bars 1.3e-4 relative on h0 /
 * Lambda and 1.5e-4 on Omega / lambda; thin 6400, 0.2 s, 1.5e-5), each
 * again on the doubled domain (solve_series), the limits as Lambda -> inf
 * of h0 / Lambda, x_rupture / sqrt(h0) and the torque-free Omega / lambda,
 * extrapolated in s = Lambda^-q, the deformation's relative size (thick
 * q = 1, thin 3/2; the deviations fall 10.1-10.4x per decade thick), with
 * the closed forms of ehl_rigid_cavity_constants beside them. */
#define CAV_LARGE 4
#define CAV_THICK_LARGE_N 1600
#define CAV_THIN_N 6400

static void rigid_cav_limits(constant *h0c, constant *xr, constant *roll,
                             const series *sr, double q, const char *sname,
                             const ehl_rigid_cavity *rc, double load_over_K,
                             size_t n)
{
  double s[MAXPTS], y[MAXPTS], ye[MAXPTS], x[MAXPTS], xe[MAXPTS];
  for (size_t i = 0; i < sr->m; i++) {
    const ehl_result *r = &sr->r[i];
    double L = sr->Lambda[i], sq = sqrt(r->h0.value);
    s[i] = pow(L, -q);
    y[i] = r->h0.value / L;
    ye[i] = r->h0.error / L;
    x[i] = r->x_rupture.value / sq;
    xe[i] = r->x_rupture.error / sq + 0.5 * x[i] * r->h0.error / r->h0.value;
  }
  snprintf(h0c->method, sizeof h0c->method, "Reynolds outlet, P = 0, graded "
           "n = %zu, each Lambda also on the doubled domain: limit of "
           "h0/Lambda as Lambda -> inf, Lambda = %.3g..%.3g (ehl_compute "
           "each); the rigid film carries the load pi/2 or 4/3 by its "
           "rupture alone", n, sr->Lambda[0], sr->Lambda[sr->m - 1]);
  limit_of(h0c, sr->m, s, y, ye, 2, 3, sname);
  h0c->has_closed = 1;
  h0c->closed = rc->K / load_over_K;
  snprintf(xr->method, sizeof xr->method, "Reynolds outlet, P = 0, graded "
           "n = %zu, each Lambda also on the doubled domain: limit of "
           "x_rupture/sqrt(h0) as Lambda -> inf, Lambda = %.3g..%.3g "
           "(ehl_compute each)", n, sr->Lambda[0], sr->Lambda[sr->m - 1]);
  limit_of(xr, sr->m, s, x, xe, 2, 3, sname);
  xr->has_closed = 1;
  xr->closed = rc->X_r;
  {
    char what[256];
    snprintf(what, sizeof what, "Reynolds outlet, P = 0, graded n = %zu, "
             "each Lambda also on the doubled domain: limit of the "
             "torque-free Omega/lambda as lambda -> inf (the rigid film's "
             "3A/B < 1: it rolls forward at a fixed fraction of the sliding "
             "speed)", n);
    omega_limit(roll, sr, 1.0, -q, sname, what, 2, 3, NULL, NULL);
  }
  roll->has_closed = 1;
  roll->closed = rc->rolling_ratio;
  for (constant *c = h0c; c; c = c == h0c ? xr : c == xr ? roll : NULL) {
    size_t len = strlen(c->method);
    if (c->have && len + 1 < sizeof c->method)
      snprintf(c->method + len, sizeof c->method - len,
               "; closed form %s of the rigid film (ehl_rigid_cavity_"
               "constants), %.2g from the limit",
               c == h0c ? (load_over_K > 1.5 ? "2K/pi" : "3K/4")
               : c == xr ? "X_r" : "(1 - r)/(1 + r), r = 3a/b",
               c->e.value - c->closed);
  }
}

/* thin_H_star's closed form, from the inlet's fold (doc/model.md), with
 * or without the outlet */
#define THIN_H_STAR (sqrt(6.0) / 9)

/* The terms of the thin coating's Omega/lambda as Lambda -> 0, in s =
 * Lambda^(1/3): the inlet fold's corrections, and B's (A's) share outside
 * the contact, Lambda Int dx / h with h ~ 2 (|x| - 1) there, cut off at
 * the layer's width Lambda^(1/2): relative to B ~ Lambda^(1/2), Lambda^(1/2)
 * ln Lambda = 3 s^(3/2) ln s.  On all 28 solves from 1e-3 to 1e-12 these
 * terms fit Omega/lambda to 5.9e-6 (A/B to 9.8e-8), the polynomial of
 * degree 4 in s to 3.2e-5 (6.6e-6); the cubic in s left the fits of
 * degree 2, 3, 4 apart by 5.4e-4.  The same with the Reynolds outlet. */
static const ehl_limit_term thin_roll_terms[6] = {
    {0, 0}, {1, 0}, {1.5, 1}, {1.5, 0}, {2, 0}, {3, 0}};
#define THIN_ROLL_NAMES "1, s, s^(3/2) ln s, s^(3/2), s^2, s^3"

enum { LC0, HSTAR, HMIN, OFFSET, K3, TBACK, OFIT, HMINCAV, OFFCAV, RH0CAV,
       RXRCAV, RROLLCAV, TLC0, THSTAR, TROLL, TK7, THSTARCAV, TROLLCAV,
       TRH0CAV, TRXRCAV, TRROLLCAV, TLC0CAV, NC };

int cli_run_constants(const cli_args *a, const ehl_options *o)
{
  constant c[NC] = {
    [LC0] = {"Lambda_c0", 0, {0, 0}, 0, 0, ""},
    [HSTAR] = {"H_star", 0, {0, 0}, 0, 0, ""},
    [HMIN] = {"H_min", 0, {0, 0}, 0, 0, ""},
    [OFFSET] = {"outlet_offset", 0, {0, 0}, 0, 0, ""},
    [K3] = {"K_third", 0, {0, 0}, 0, 0, ""},
    [TBACK] = {"T_back_min", 0, {0, 0}, 0, 0, ""},
    [OFIT] = {"omega_closed_form_max_error", 0, {0, 0}, 0, 0, ""},
    [HMINCAV] = {"H_min_cavitating", 0, {0, 0}, 0, 0, ""},
    [OFFCAV] = {"outlet_offset_cavitating", 0, {0, 0}, 0, 0, ""},
    [TLC0] = {"thin_Lambda_c0", 0, {0, 0}, 0, 0, ""},
    [THSTAR] = {"thin_H_star", 0, {0, 0}, 1, 0, ""},
    [TROLL] = {"thin_rolling_ratio", 0, {0, 0}, 0, 0, ""},
    [TK7] = {"thin_K_seventh", 0, {0, 0}, 1, 0, ""},
    [RH0CAV] = {"rigid_h0_cavitating", 0, {0, 0}, 0, 0, ""},
    [RXRCAV] = {"rigid_rupture_cavitating", 0, {0, 0}, 0, 0, ""},
    [RROLLCAV] = {"rigid_rolling_ratio_cavitating", 0, {0, 0}, 0, 0, ""},
    [THSTARCAV] = {"thin_H_star_cavitating", 0, {0, 0}, 1, 0, ""},
    [TROLLCAV] = {"thin_rolling_ratio_cavitating", 0, {0, 0}, 0, 0, ""},
    [TRH0CAV] = {"thin_rigid_h0_cavitating", 0, {0, 0}, 0, 0, ""},
    [TRXRCAV] = {"thin_rigid_rupture_cavitating", 0, {0, 0}, 0, 0, ""},
    [TRROLLCAV] = {"thin_rigid_rolling_ratio_cavitating", 0, {0, 0}, 0, 0,
                   ""},
    [TLC0CAV] = {"thin_Lambda_c0_cavitating", 0, {0, 0}, 0, 0, ""},
  };
  static series small, mid, large, tsmall, tlarge, csmall, clarge, tcsmall,
      tclarge;
  ehl_rigid_cavity rcav;
  int have_rcav = ehl_rigid_cavity_constants(&rcav) == EHL_SUCCESS;
  int thick = !a->substrate_given || a->substrate == EHL_THICK;
  int thin = !a->substrate_given || a->substrate == EHL_THIN;
  int failed = 0, v = a->verbose;
  double t0 = now_s();
  ehl_options ot = *o, on = *o, os = *o;
  ot.problem.substrate = EHL_THICK;
  on.problem.substrate = EHL_THIN;
  c[THSTAR].closed = THIN_H_STAR;
  c[TK7].closed = 7 / (3 * pow(M_PI, 10.0 / 7));
  if (thick) {
    c_zero(&c[LC0], &ot);
    os = ot;
    if (os.driver.tol < 1e-5)
      os.driver.tol = 1e-5;
    if (solve_series(&os, 1e-3, 1e-12, 10, 0, 1, &small, v) == 0) {
      /* boundary-layer pressure scale Lambda^(1/5): corrections in s */
      small_limit(&c[HSTAR], &small, 0, 0.6, 0.2, "s = Lambda^(1/5)", 3, 4);
      small_limit(&c[HMIN], &small, 1, 0.6, 0.2, "s = Lambda^(1/5)", 3, 4);
      small_limit(&c[OFFSET], &small, 2, 0.4, 0.2, "s = Lambda^(1/5)", 3, 4);
    }
    {
      ehl_options oc = os;
      oc.problem.cavitation = EHL_CAVITATION_REYNOLDS;
      oc.problem.cavity_pressure = 0;
      oc.tuning.grid = EHL_GRID_GRADED;
      oc.tuning.n = CAV_N;
      if (solve_series(&oc, 1e-3, 1e-10, CAV_POINTS, 0, 0, &csmall, v) == 0) {
        char head[sizeof c[HMINCAV].method];
        small_limit(&c[HMINCAV], &csmall, 1, 0.6, 0.2, "s = Lambda^(1/5)",
                    3, 4);
        small_limit(&c[OFFCAV], &csmall, 2, 0.4, 0.2, "s = Lambda^(1/5)",
                    3, 4);
        for (int k = HMINCAV; k <= OFFCAV; k++) {
          memcpy(head, c[k].method, sizeof head);
          snprintf(c[k].method, sizeof c[k].method,
                   "Reynolds outlet, P = 0, graded n = %d: %.900s", CAV_N,
                   head);
        }
        append_h0_check(&c[HMINCAV], &csmall, &c[HSTAR]);
      }
      oc.tuning.n = CAV_THICK_LARGE_N;
      oc.driver.tol = o->driver.tol;
      if (have_rcav &&
          solve_series(&oc, 1e2, 1e5, CAV_LARGE, 1, 0, &clarge, v) == 0)
        rigid_cav_limits(&c[RH0CAV], &c[RXRCAV], &c[RROLLCAV], &clarge, 1.0,
                         "s = 1/Lambda", &rcav, M_PI / 2,
                         CAV_THICK_LARGE_N);
    }
    if (solve_series(&ot, 1e2, 1e5, 4, 1, 0, &large, v) == 0) {
      /* Omega ~ K lambda^(1/3) is the first deformation correction to the
       * rigid 3A = B; the next one is smaller by 1/h0 ~ Lambda^(-2/3)
       * (the data: increments shrink 4.5-4.7x per decade = 10^(2/3)) */
      omega_limit(&c[K3], &large, 1.0 / 3, -2.0 / 3, "s = Lambda^(-2/3)",
                  "limit of Omega/lambda^(1/3) as lambda -> inf", 2, 3, NULL,
                  NULL);
      back_spin(&c[TBACK], &small, NULL, &large);
      if (c[K3].have && solve_series(&os, 1e-2, 1e2, 9, 0, 0, &mid, v) == 0) {
        const series *all[3] = {&small, &mid, &large};
        omega_closed_form(&c[OFIT], c[K3].e.value, all, 3);
      }
    }
  }
  if (thin) {
    c_zero(&c[TLC0], &on);
    if (solve_series(&on, 1e-3, 1e-12, 10, 0, 0, &tsmall, v) == 0) {
      /* the fold of -2x H^3 = H - H_s at x = -1: corrections ~ Lambda^(1/3) */
      small_limit(&c[THSTAR], &tsmall, 0, 0.5, 1.0 / 3, "s = Lambda^(1/3)", 3,
                  4);
      snprintf(c[THSTAR].method + strlen(c[THSTAR].method),
               sizeof c[THSTAR].method - strlen(c[THSTAR].method),
               "; closed form sqrt(6)/9 from the fold of -2x H^3 = H - H_s");
      /* the terms of thin_roll_terms (above) */
      omega_limit(&c[TROLL], &tsmall, 1.0, 1.0 / 3, "s = Lambda^(1/3)",
                  "limit of Omega/lambda as lambda -> 0", 5, 0,
                  thin_roll_terms, THIN_ROLL_NAMES);
    }
    if (solve_series(&on, 1e2, 1e5, 4, 1, 0, &tlarge, v) == 0)
      /* first deformation correction to the rigid solution: relative size
       * Lambda^(-6/7) (p ~ Lambda^(-2/7) over h0 ~ Lambda^(4/7); data:
       * 7x per decade) */
      omega_limit(&c[TK7], &tlarge, 1.0 / 7, -6.0 / 7, "s = Lambda^(-6/7)",
                  "limit of Omega/lambda^(1/7) as lambda -> inf", 2, 2, NULL,
                  NULL);
    {
      /* the Reynolds outlet on the thin coating, fixed graded n =
       * CAV_THIN_N (0.1-0.3 s a solve; bars 2e-6 relative on h0 and
       * 7e-7 on Omega/lambda at small Lambda) */
      ehl_options oc = on;
      oc.problem.cavitation = EHL_CAVITATION_REYNOLDS;
      oc.problem.cavity_pressure = 0;
      oc.tuning.grid = EHL_GRID_GRADED;
      oc.tuning.n = CAV_THIN_N;
      if (solve_series(&oc, 1e-3, 1e-12, 10, 0, 0, &tcsmall, v) == 0) {
        char head[sizeof c[0].method];
        /* the inlet's fold sets h0 whatever the outlet: sqrt(6)/9 */
        small_limit(&c[THSTARCAV], &tcsmall, 0, 0.5, 1.0 / 3,
                    "s = Lambda^(1/3)", 3, 4);
        c[THSTARCAV].closed = THIN_H_STAR;
        omega_limit(&c[TROLLCAV], &tcsmall, 1.0, 1.0 / 3, "s = Lambda^(1/3)",
                    "limit of Omega/lambda as lambda -> 0", 5, 0,
                    thin_roll_terms, THIN_ROLL_NAMES);
        for (int k = THSTARCAV; k <= TROLLCAV; k++) {
          memcpy(head, c[k].method, sizeof head);
          snprintf(c[k].method, sizeof c[k].method,
                   "Reynolds outlet, P = 0, graded n = %d: %.900s",
                   CAV_THIN_N, head);
        }
        if (c[TROLL].have && c[TROLLCAV].have) {
          size_t len = strlen(c[TROLLCAV].method);
          double d = c[TROLLCAV].e.value - c[TROLL].e.value;
          if (len + 1 < sizeof c[TROLLCAV].method)
            snprintf(c[TROLLCAV].method + len,
                     sizeof c[TROLLCAV].method - len,
                     "; thin_rolling_ratio (Sommerfeld) %.7g, %.2g from it "
                     "(%s the bars)", c[TROLL].e.value, d,
                     fabs(d) <= c[TROLL].e.error + c[TROLLCAV].e.error
                         ? "within" : "NOT within");
        }
      }
      oc.driver.tol = o->driver.tol;
      if (have_rcav &&
          solve_series(&oc, 1e2, 1e5, CAV_LARGE, 1, 0, &tclarge, v) == 0)
        rigid_cav_limits(&c[TRH0CAV], &c[TRXRCAV], &c[TRROLLCAV], &tclarge,
                         1.5, "s = Lambda^(-3/2)", &rcav, 4.0 / 3,
                         CAV_THIN_N);
      /* the zero of c with the outlet, on the same fixed grid (c's bar is
       * its grid levels'; about 20 solves of 0.1 s) */
      c_zero(&c[TLC0CAV], &oc);
      if (c[TLC0CAV].have) {
        char head[sizeof c[0].method];
        size_t len;
        memcpy(head, c[TLC0CAV].method, sizeof head);
        snprintf(c[TLC0CAV].method, sizeof c[TLC0CAV].method,
                 "Reynolds outlet, P = 0, graded n = %d: %.900s", CAV_THIN_N,
                 head);
        len = strlen(c[TLC0CAV].method);
        if (c[TLC0].have && len + 1 < sizeof c[TLC0CAV].method)
          snprintf(c[TLC0CAV].method + len, sizeof c[TLC0CAV].method - len,
                   "; thin_Lambda_c0 (Sommerfeld) %.7g", c[TLC0].e.value);
      }
    }
  }
  for (int i = 0; i < NC; i++) {
    int wanted = (i < TLC0) ? thick : thin;
    if (wanted && !c[i].have) {
      failed = 1;
      cli_error("--constants: %s could not be computed", c[i].name);
    }
    if (!wanted)
      c[i].have = -1;
  }
  {
    constant out[NC];
    size_t n = 0;
    for (int i = 0; i < NC; i++)
      if (c[i].have >= 0)
        out[n++] = c[i];
    if (a->format == CLI_FORMAT_JSON)
      print_json(out, n);
    else
      print_text(out, n, now_s() - t0);
  }
  return failed ? CLI_EXIT_NOCONV : CLI_EXIT_OK;
}
