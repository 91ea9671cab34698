/* constants.c -- the numerical tools behind ehl-spectral --constants and
 * --boundary-layer: extrapolation of a sequence to a limit with an honest
 * error bar, the boundary layers' prefactors and their small-Lambda fits,
 * the zero of c(Lambda) by GSL's Brent method on ehl_compute() solves, the
 * back-spin torque bound of the torque balance (doc/model.md sec. 3), and
 * the closed forms of the rigid film with the Reynolds outlet (sec. 8).
 * Nothing here is a typed-in constant: every number comes from solves or,
 * for the rigid film, from its antiderivatives and a root. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_roots.h>

#include "ehl.h"

/* Term t of a fit at s: s^power (ln s)^log_power; integer powers without
 * logs by repeated products (as the polynomial fits always were) */
static double term_at(const ehl_limit_term *t, double s)
{
  double v = 1;
  if (t->log_power == 0 && t->power == floor(t->power) && t->power >= 0 &&
      t->power <= 16)
    for (int k = 0; k < (int)t->power; k++)
      v *= s;
  else
    v = pow(s, t->power);
  for (int k = 0; k < t->log_power; k++)
    v *= log(s);
  return v;
}

/* Least-squares fit of y_i by the first p terms at s_i, i < m: its value
 * at s = 0 (the coefficient of terms[0] = 1) and the linear functional's
 * weights w (value = sum w_i y_i), so that data errors propagate as
 * sum |w_i| yerr_i (errors of neighbouring solves are correlated: no
 * root-sum-square).  Returns 0 or -1. */
static int fit_at_zero(size_t m, const double *s, const double *y, size_t p,
                       const ehl_limit_term *terms, double *value, double *w)
{
  gsl_matrix *X = NULL, *cov = NULL;
  gsl_vector *Y = NULL, *c = NULL;
  gsl_multifit_linear_workspace *ws = NULL;
  double chisq;
  int rc = -1;
  if (m < p || p < 1)
    return -1;
  X = gsl_matrix_alloc(m, p);
  cov = gsl_matrix_alloc(p, p);
  Y = gsl_vector_alloc(m);
  c = gsl_vector_alloc(p);
  ws = gsl_multifit_linear_alloc(m, p);
  if (!X || !cov || !Y || !c || !ws)
    goto done;
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < p; j++)
      gsl_matrix_set(X, i, j, term_at(&terms[j], s[i]));
  for (size_t i = 0; i < m; i++)
    gsl_vector_set(Y, i, y[i]);
  if (gsl_multifit_linear(X, Y, c, cov, &chisq, ws) != GSL_SUCCESS)
    goto done;
  *value = gsl_vector_get(c, 0);
  if (w)                      /* the weights: fit each unit vector */
    for (size_t k = 0; k < m; k++) {
      gsl_vector_set_basis(Y, k);
      if (gsl_multifit_linear(X, Y, c, cov, &chisq, ws) != GSL_SUCCESS)
        goto done;
      w[k] = gsl_vector_get(c, 0);
    }
  rc = isfinite(*value) ? 0 : -1;
done:
  gsl_multifit_linear_free(ws);
  gsl_vector_free(c);
  gsl_vector_free(Y);
  gsl_matrix_free(cov);
  gsl_matrix_free(X);
  return rc;
}

/* The limit of y(s) as s -> 0 from samples: the least-squares fit by all
 * nterms terms against the one without the last term (the same points,
 * one correction fewer).  The first is the value; the error bar is their
 * difference (the size of the last correction kept, which bounds the one
 * left out when the series converges) plus the data errors propagated
 * through the full fit.  A spread that is not small against the value
 * (> 10 %) marks the limit not converged. */
int ehl_extrapolate_limit_terms(size_t m, const double *s, const double *y,
                                const double *yerr, size_t nterms,
                                const ehl_limit_term *terms, ehl_limit *out)
{
  double w[64], hi, lo;
  if (!s || !y || !out || !terms || nterms < 2 || nterms > 16 || m > 64 ||
      m < nterms + 1 || terms[0].power != 0 || terms[0].log_power != 0)
    return EHL_EINVAL;
  for (size_t j = 1; j < nterms; j++)
    if (!(terms[j].power > 0) || terms[j].log_power < 0 ||
        terms[j].log_power > 4)
      return EHL_EINVAL; /* every correction must vanish at s = 0 */
  for (size_t i = 0; i < m; i++)
    if (!isfinite(s[i]) || !(s[i] > 0) || !isfinite(y[i]) ||
        (yerr && !(yerr[i] >= 0)))
      return EHL_EINVAL;
  memset(out, 0, sizeof *out);
  if (fit_at_zero(m, s, y, nterms, terms, &hi, w) != 0 ||
      fit_at_zero(m, s, y, nterms - 1, terms, &lo, NULL) != 0)
    return EHL_EINVAL;
  out->high = hi;
  out->low = lo;
  out->data_error = 0;
  if (yerr)
    for (size_t i = 0; i < m; i++)
      out->data_error += fabs(w[i]) * yerr[i];
  out->limit.value = hi;
  out->limit.error = fabs(hi - lo) + out->data_error;
  out->converged = out->limit.error <= 0.1 * fabs(hi);
  return EHL_SUCCESS;
}

int ehl_extrapolate_limit(size_t m, const double *s, const double *y,
                          const double *yerr, int degree, ehl_limit *out)
{
  ehl_limit_term poly[7];
  if (degree < 1 || degree > 6 || m < (size_t)degree + 2)
    return EHL_EINVAL;
  for (int j = 0; j <= degree; j++) {
    poly[j].power = j;
    poly[j].log_power = 0;
  }
  return ehl_extrapolate_limit_terms(m, s, y, yerr, (size_t)degree + 1, poly,
                                     out);
}

void ehl_boundary_layer_prefactors(const ehl_result *r, ehl_estimate *C_A,
                          ehl_estimate *K_B)
{
  /* 2 L^(2/5) / H with H = h0 / L^(3/5) is 2 L / h0 */
  double L = r->Lambda, s = pow(L, 0.8), h0 = r->h0.value;
  memset(C_A, 0, sizeof *C_A);
  memset(K_B, 0, sizeof *K_B);
  C_A->value = r->A.value / s;
  C_A->error = r->A.error / s;
  K_B->value = (r->B.value - 2 * L / h0) / s;
  K_B->error = (r->B.error + 2 * L / (h0 * h0) * r->h0.error) / s;
}

static double limit_basis(ehl_limit_model model, int k, double L)
{
  double s = pow(L, 0.2);
  if (k == 0)
    return 1.0;
  if (model == EHL_LIMIT_POWER)
    return k == 1 ? s : s * s;
  return k == 1 ? log(1 / L) : s;
}

int ehl_fit_prefactor(ehl_limit_model model, size_t m, const double *Lambda,
                      const double *q, ehl_limit_fit *f)
{
  gsl_matrix *X, *cov;
  gsl_vector *y, *c;
  gsl_multifit_linear_workspace *w;
  double chisq, t;
  int ok;
  if (m < 5 || !Lambda || !q || !f ||
      (model != EHL_LIMIT_POWER && model != EHL_LIMIT_LOG))
    return EHL_EINVAL;
  for (size_t i = 0; i < m; i++)
    if (!(Lambda[i] > 0) || !isfinite(Lambda[i]) || !isfinite(q[i]))
      return EHL_EINVAL;
  X = gsl_matrix_alloc(m, 3);
  cov = gsl_matrix_alloc(3, 3);
  y = gsl_vector_alloc(m);
  c = gsl_vector_alloc(3);
  w = gsl_multifit_linear_alloc(m, 3);
  ok = X && cov && y && c && w;
  if (ok) {
    for (size_t i = 0; i < m; i++) {
      for (int k = 0; k < 3; k++)
        gsl_matrix_set(X, i, (size_t)k, limit_basis(model, k, Lambda[i]));
      gsl_vector_set(y, i, q[i]);
    }
    ok = gsl_multifit_linear(X, y, c, cov, &chisq, w) == 0;
  }
  if (ok) {
    /* cov is sigma^2 (X^T X)^-1 with sigma^2 = chisq / (m - 3) */
    t = gsl_cdf_tdist_Pinv(0.975, (double)(m - 3));
    f->model = model;
    for (int k = 0; k < 3; k++) {
      f->coef[k] = gsl_vector_get(c, (size_t)k);
      f->ci[k] = t * sqrt(gsl_matrix_get(cov, (size_t)k, (size_t)k));
    }
    f->max_residual = 0.0;
    for (size_t i = 0; i < m; i++) {
      double model_q = 0.0;
      for (int k = 0; k < 3; k++)
        model_q += f->coef[k] * limit_basis(model, k, Lambda[i]);
      f->max_residual = fmax(f->max_residual, fabs(q[i] - model_q));
    }
    f->points = m;
  }
  gsl_matrix_free(X);
  gsl_matrix_free(cov);
  gsl_vector_free(y);
  gsl_vector_free(c);
  gsl_multifit_linear_free(w);
  return ok ? EHL_SUCCESS : EHL_ENOMEM;
}

const char *ehl_limit_form(ehl_limit_model model)
{
  return model == EHL_LIMIT_POWER ? "q0 + q1 Lambda^(1/5) + q2 Lambda^(2/5)"
                                  : "q0 + qL ln(1/Lambda) + q1 Lambda^(1/5)";
}

double ehl_omega_form_at(const ehl_omega_form *f, double l)
{
  double p = f->p;
  double a = pow(f->lc, 2.0 / 3 - p) / (2 * f->K_third);
  double s = a * pow(l, p) * pow(1 + pow(l / f->lc, f->w), (2.0 / 3 - p) / f->w);
  return l / (1 + 2 * s);
}

typedef struct {
  size_t m;
  const double *lam, *Om;
  double K;
} omega_data;

/* the simplex's variables: p, ln w, ln lc (w and lc stay positive) */
static double omega_misfit(const gsl_vector *v, void *data)
{
  const omega_data *d = data;
  ehl_omega_form f = {gsl_vector_get(v, 0), exp(gsl_vector_get(v, 1)),
                      exp(gsl_vector_get(v, 2)), d->K, 0, 0, 0};
  double sum = 0;
  for (size_t i = 0; i < d->m; i++) {
    double e = log(ehl_omega_form_at(&f, d->lam[i]) / d->Om[i]);
    sum += isfinite(e) ? e * e : 1e30;
  }
  return sum;
}

int ehl_fit_omega_form(size_t m, const double *lambda, const double *Omega,
                       double K_third, ehl_omega_form *f)
{
  omega_data d = {m, lambda, Omega, K_third};
  gsl_multimin_fminimizer *mz;
  gsl_multimin_function F = {omega_misfit, 3, &d};
  gsl_vector *x, *step;
  int iter = 0, rc = EHL_ENOMEM;
  if (!lambda || !Omega || !f || m < 6 || !(K_third > 0) || !isfinite(K_third))
    return EHL_EINVAL;
  for (size_t i = 0; i < m; i++)
    if (!(lambda[i] > 0) || !(Omega[i] > 0) || !isfinite(lambda[i]) ||
        !isfinite(Omega[i]))
      return EHL_EINVAL;
  mz = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3);
  x = gsl_vector_alloc(3);
  step = gsl_vector_alloc(3);
  if (mz && x && step) {
    /* start: p between the two limits' powers, w = 1, lc = 1 */
    gsl_vector_set(x, 0, 0.5);
    gsl_vector_set(x, 1, 0.0);
    gsl_vector_set(x, 2, 0.0);
    gsl_vector_set_all(step, 0.2);
    gsl_multimin_fminimizer_set(mz, &F, x, step);
    while (iter++ < 5000 &&
           gsl_multimin_fminimizer_iterate(mz) == GSL_SUCCESS &&
           gsl_multimin_test_size(gsl_multimin_fminimizer_size(mz), 1e-10) ==
               GSL_CONTINUE)
      ;
    f->p = gsl_vector_get(gsl_multimin_fminimizer_x(mz), 0);
    f->w = exp(gsl_vector_get(gsl_multimin_fminimizer_x(mz), 1));
    f->lc = exp(gsl_vector_get(gsl_multimin_fminimizer_x(mz), 2));
    f->K_third = K_third;
    f->iterations = iter;
    f->points = m;
    f->max_rel_error = 0.0;
    for (size_t i = 0; i < m; i++)
      f->max_rel_error = fmax(f->max_rel_error,
                              fabs(ehl_omega_form_at(f, lambda[i]) / Omega[i] - 1));
    rc = EHL_SUCCESS;
  }
  gsl_multimin_fminimizer_free(mz);
  gsl_vector_free(x);
  gsl_vector_free(step);
  return rc;
}

double ehl_back_spin_torque(ehl_substrate substrate, double A, double B)
{
  /* Omega = (Lambda/2)(1 - (3A - k_T T)/B) < 0  <=>  3A - k_T T > B
   * <=>  T < (3A - B)/k_T  (B > 0, k_T > 0). */
  return (3 * A - B) / ehl_torque_factor(substrate);
}

/* ---- the rigid film with the Reynolds outlet ---------------------------- */

/* J_n(X) = Int_-inf^X dt / (1 + t^2)^n, n = 1, 2, 3, by the reduction
 * J_n = X / (2 (n-1) u^(n-1)) + (2n - 3)/(2n - 2) J_(n-1), u = 1 + X^2 */
static void rigid_J(double X, double J[4])
{
  double u = 1 + X * X;
  J[1] = atan(X) + M_PI / 2;
  J[2] = X / (2 * u) + 0.5 * J[1];
  J[3] = X / (4 * u * u) + 0.75 * J[2];
}

/* The pressure's value at X with rupture Xr (t^2 = u - 1):
 * Int (t^2 - Xr^2) / (1 + t^2)^3 = J_2 - (1 + Xr^2) J_3 */
static double rigid_pressure(double Xr, void *data)
{
  double J[4];
  (void)data;
  rigid_J(Xr, J);
  return J[2] - (1 + Xr * Xr) * J[3];
}

int ehl_rigid_cavity_constants(ehl_rigid_cavity *out)
{
  gsl_root_fsolver *rs;
  gsl_function F = {rigid_pressure, NULL};
  double Xr = NAN, J[4], u;
  int status = GSL_CONTINUE;
  if (!out)
    return EHL_EINVAL;
  /* P(0.1) < 0 < P(1): the pressure rises from the inlet and falls back
   * to zero past the film's minimum */
  rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return EHL_ENOMEM;
  if (gsl_root_fsolver_set(rs, &F, 0.1, 1.0) == GSL_SUCCESS)
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
      if (gsl_root_fsolver_iterate(rs) != GSL_SUCCESS)
        break;
      Xr = gsl_root_fsolver_root(rs);
      status = gsl_root_test_interval(gsl_root_fsolver_x_lower(rs),
                                      gsl_root_fsolver_x_upper(rs), 0, 1e-15);
    }
  gsl_root_fsolver_free(rs);
  if (status != GSL_SUCCESS)
    return EHL_ENOCONV;
  rigid_J(Xr, J);
  u = 1 + Xr * Xr;
  out->X_r = Xr;
  /* K = Int_-inf^Xr t (Xr^2 - t^2) / u(t)^3: t/u^3 -> -1/(4 u^2),
   * t^3/u^3 = t/u^2 - t/u^3 -> -1/(2u) + 1/(4u^2) */
  out->K = -Xr * Xr / (4 * u * u) + 1 / (2 * u) - 1 / (4 * u * u);
  /* A: h p' = Lambda (1/h - h_s/h^2) up to Xr; B: Lambda/h on the line */
  out->a = J[1] - u * J[2];
  out->b = M_PI;
  {
    double r = 3 * out->a / out->b;
    out->rolling_ratio = (1 - r) / (1 + r);
  }
  return EHL_SUCCESS;
}

/* ---- zero of c(Lambda) -------------------------------------------------- */

typedef struct {
  const ehl_options *opts;
  int status;                 /* first failure, or 0 */
  int solves;
  ehl_result last;
} c_zero_ctx;

/* c at Lambda = exp(u) (Brent in ln Lambda), from ehl_compute(). */
static double c_of_u(double u, void *p)
{
  c_zero_ctx *ctx = p;
  int rc = ehl_compute(ctx->opts, exp(u), 0.0, &ctx->last);
  ctx->solves++;
  if (rc != EHL_SUCCESS) {
    if (!ctx->status)
      ctx->status = rc;
    return GSL_NAN;
  }
  return ctx->last.c.value;
}

/* The Lambda in [lo, hi] where c crosses zero (c(lo), c(hi) of opposite
 * sign): GSL's Brent method in ln Lambda on ehl_compute() solves until the
 * bracket is 1e-9 relative, then the slope dc/dLambda from one more solve
 * at Lambda (1 + 1e-4).  Error bar: c's grid-refinement error bar at the
 * root over |dc/dLambda|, plus the final bracket's half-width. */
int ehl_c_zero(const ehl_options *opts, double lo, double hi,
               ehl_estimate *root, double *slope, int *solves)
{
  gsl_function F;
  gsl_root_fsolver *rs;
  c_zero_ctx ctx;
  double flo, fhi, r = NAN, xl = NAN, xu = NAN, c0, cerr, c1;
  int status = GSL_CONTINUE, iter;
  if (!root || !(lo > 0) || !(hi > lo) || hi > EHL_LAMBDA_MAX)
    return EHL_EINVAL;
  memset(&ctx, 0, sizeof ctx);
  ctx.opts = opts;
  F.function = c_of_u;
  F.params = &ctx;
  flo = c_of_u(log(lo), &ctx);
  fhi = c_of_u(log(hi), &ctx);
  if (ctx.status)
    return ctx.status;
  if (!(flo * fhi < 0))
    return EHL_EINVAL;        /* no sign change: not a bracket */
  rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return EHL_ENOMEM;
  if (gsl_root_fsolver_set(rs, &F, log(lo), log(hi)) != GSL_SUCCESS) {
    gsl_root_fsolver_free(rs);
    return ctx.status ? ctx.status : EHL_EEXTERNAL;
  }
  for (iter = 0; iter < 60 && status == GSL_CONTINUE; iter++) {
    if (gsl_root_fsolver_iterate(rs) != GSL_SUCCESS)
      break;
    r = gsl_root_fsolver_root(rs);
    xl = gsl_root_fsolver_x_lower(rs);
    xu = gsl_root_fsolver_x_upper(rs);
    status = gsl_root_test_interval(xl, xu, 0, 1e-9);
  }
  gsl_root_fsolver_free(rs);
  if (ctx.status)
    return ctx.status;
  if (status != GSL_SUCCESS)
    return EHL_ENOCONV;
  /* c and its error bar at the root, and the local slope */
  c0 = c_of_u(r, &ctx);
  cerr = ctx.last.c.error;
  c1 = c_of_u(r + 1e-4, &ctx);
  if (ctx.status)
    return ctx.status;
  {
    double L = exp(r), d = (c1 - c0) / (L * (exp(1e-4) - 1));
    if (slope)
      *slope = d;
    root->value = L;
    root->error = (cerr + fabs(c0)) / fabs(d) + 0.5 * (exp(xu) - exp(xl));
  }
  if (solves)
    *solves = ctx.solves;
  return EHL_SUCCESS;
}
