/* t-constants.c -- the tools of ehl-spectral --constants (lib/constants.c):
 * the extrapolation helper on synthetic data with a known limit, the zero
 * of c(Lambda) on a fixed grid against an independent sign check, the
 * back-spin torque bound against direct Omega evaluations, and the rigid
 * film's cavitating constants against GSL quadrature. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "ehl.h"
#include "tap.h"

static void test_extrapolate(void)
{
  double s[7], y[7], q[7];
  ehl_limit lim;
  for (int i = 0; i < 7; i++) {
    s[i] = 0.1 + 0.05 * i;
    q[i] = 0.5 + 0.3 * s[i] - 0.2 * s[i] * s[i];      /* exact quadratic */
    y[i] = q[i] + 0.05 * pow(s[i], 3);                 /* one more term */
  }
  int rc = ehl_extrapolate_limit(7, s, q, NULL, 2, &lim);
  ok(rc == EHL_SUCCESS && fabs(lim.limit.value - 0.5) < 1e-12,
     "quadratic data: degree-2 limit %.15g = 0.5", lim.limit.value);
  ok(ehl_extrapolate_limit(7, s, y, NULL, 2, &lim) == EHL_SUCCESS &&
         fabs(lim.limit.value - 0.5) <= lim.limit.error && lim.converged,
     "cubic data: limit %.8g +- %.2g covers 0.5", lim.limit.value,
     lim.limit.error);
  ok(ehl_extrapolate_limit(7, s, y, NULL, 1, &lim) == EHL_SUCCESS &&
         fabs(lim.limit.value - 0.5) <= lim.limit.error,
     "cubic data, degree 1: limit %.8g +- %.2g covers 0.5", lim.limit.value,
     lim.limit.error);
  {
    double e[7] = {1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3};
    ehl_limit l2;
    ehl_extrapolate_limit(7, s, q, e, 2, &l2);
    ok(l2.data_error > 1e-3, "data errors propagate: %.3g > 1e-3",
       l2.data_error);
  }
  ok(ehl_extrapolate_limit(3, s, y, NULL, 2, &lim) == EHL_EINVAL,
     "too few points refused");
}

/* ehl_extrapolate_limit_terms: an expansion with a log term is recovered
 * to rounding by its own terms, a polynomial in s of the same degree
 * misses it, and the polynomial terms give ehl_extrapolate_limit's numbers
 * bit for bit */
static void test_extrapolate_terms(void)
{
  static const ehl_limit_term logs[6] = {{0, 0},   {1, 0}, {1.5, 1},
                                         {1.5, 0}, {2, 0}, {3, 0}};
  static const ehl_limit_term poly[4] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  double s[10], y[10], q[10], e[10];
  ehl_limit a, b, p;
  int rc;
  for (int i = 0; i < 10; i++) {
    s[i] = pow(10.0, -(1 + i) / 3.0); /* Lambda^(1/3), Lambda 0.1 .. 1e-10 */
    /* 0.9433 + s - 2 s^1.5 ln s + 0.5 s^1.5 - 3 s^2, and a 1e-3 s^3 the
     * five-term fit leaves out */
    y[i] = 0.9433 + s[i] - 2 * pow(s[i], 1.5) * log(s[i]) +
           0.5 * pow(s[i], 1.5) - 3 * s[i] * s[i];
    q[i] = 1 + 2 * s[i] - s[i] * s[i] + 0.25 * s[i] * s[i] * s[i];
    e[i] = 1e-9;
  }
  rc = ehl_extrapolate_limit_terms(10, s, y, NULL, 5, logs, &a);
  ok(rc == EHL_SUCCESS && fabs(a.limit.value - 0.9433) < 1e-12 &&
         fabs(a.high - a.low) == a.limit.error,
     "terms 1, s, s^1.5 ln s, s^1.5, s^2 recover 0.9433 from their own sum: "
     "%.15g (error %.1e); the bar %.1e is the 4-term fit's distance",
     a.limit.value, fabs(a.limit.value - 0.9433), a.limit.error);
  for (int i = 0; i < 10; i++)
    y[i] += 1e-3 * s[i] * s[i] * s[i];
  rc = ehl_extrapolate_limit_terms(10, s, y, e, 5, logs, &a);
  ok(rc == EHL_SUCCESS &&
         fabs(a.limit.value - 0.9433) <= a.limit.error,
     "with an s^3 term left out: %.12g, error %.1e within the bar %.1e "
     "(data errors %.1e)", a.limit.value, fabs(a.limit.value - 0.9433),
     a.limit.error, a.data_error);
  rc = ehl_extrapolate_limit(10, s, y, NULL, 4, &p);
  ok(rc == EHL_SUCCESS && fabs(p.limit.value - 0.9433) >
                              100 * fabs(a.limit.value - 0.9433),
     "the degree-4 polynomial in s misses the log term: error %.1e, >100x "
     "the terms' %.1e", fabs(p.limit.value - 0.9433),
     fabs(a.limit.value - 0.9433));
  rc = ehl_extrapolate_limit(10, s, q, e, 3, &p) |
       ehl_extrapolate_limit_terms(10, s, q, e, 4, poly, &b);
  ok(rc == EHL_SUCCESS && p.limit.value == b.limit.value &&
         p.limit.error == b.limit.error && p.low == b.low,
     "polynomial terms: ehl_extrapolate_limit's value, bar and lower fit "
     "bit for bit (%.17g, %.3g)", b.limit.value, b.limit.error);
  ok(ehl_extrapolate_limit_terms(10, s, y, NULL, 5, logs + 1, &a) ==
             EHL_EINVAL &&
         ehl_extrapolate_limit_terms(5, s, y, NULL, 5, logs, &a) ==
             EHL_EINVAL &&
         ehl_extrapolate_limit_terms(10, s, y, NULL, 1, logs, &a) ==
             EHL_EINVAL,
     "EHL_EINVAL without the constant first, with m < nterms + 1, or one "
     "term");
}

static void test_c_zero(void)
{
  ehl_options o;
  ehl_estimate root;
  ehl_result a, b;
  double slope;
  int solves, rc;
  ehl_options_default(&o);
  o.tuning.n = 1024; /* fixed grids n, n/2, n/4: fast */
  o.problem.x_min = -40;
  o.problem.x_max = 40;
  rc = ehl_c_zero(&o, 3, 8, &root, &slope, &solves);
  ok(rc == EHL_SUCCESS && fabs(root.value - 5) < 0.5,
     "thick zero of c: %.8g +- %.2g (%d solves, status %d)", root.value,
     root.error, solves, rc);
  /* n = 1024 on [-40, 40]: c's grid error ~ 4e-3, so root.error ~ 0.03 */
  ok(root.error > 0 && root.error < 0.1, "its error bar %.2g is < 0.1",
     root.error);
  /* independent check: c changes sign across the root */
  ehl_compute(&o, root.value * (1 - 1e-3), 0, &a);
  ehl_compute(&o, root.value * (1 + 1e-3), 0, &b);
  ok(a.c.value > 0 && b.c.value < 0, "c(root - 0.1%%) = %.3g > 0 > "
     "c(root + 0.1%%) = %.3g", a.c.value, b.c.value);
  ok(slope < 0 && fabs((b.c.value - a.c.value) / (2e-3 * root.value) - slope)
                      < 0.05 * fabs(slope),
     "slope %.5g agrees with the secant", slope);
  ok(ehl_c_zero(&o, 6, 8, &root, NULL, NULL) == EHL_EINVAL,
     "no sign change: EHL_EINVAL");
}

static void test_back_spin(void)
{
  ehl_options o;
  ehl_result r, t;
  const double L[3] = {0.1, 5, 200};
  ehl_options_default(&o);
  o.tuning.n = 2048;
  for (int i = 0; i < 3; i++) {
    double f;
    ehl_compute(&o, L[i], 0, &r);
    f = ehl_back_spin_torque(EHL_THICK, r.A.value, r.B.value);
    t = r;
    ehl_apply_torque(&t, f - 1e-6);
    ok(t.Omega.value < 0 && t.lambda.value > 0,
       "Lambda %g: T = f - 1e-6 back-spins (Omega %.3g, f %.6g)", L[i],
       t.Omega.value, f);
    t = r;
    ehl_apply_torque(&t, f + 1e-6);
    ok(t.Omega.value > 0, "Lambda %g: T = f + 1e-6 does not (Omega %.3g)",
       L[i], t.Omega.value);
  }
}

/* The boundary layers' prefactors: C_A and K_B of a made-up result
 * against their closed forms; the prefactor fits recover the coefficients
 * of exact model data, and their 95% intervals cover them under noise */
static void test_prefactors(void)
{
  ehl_result r;
  ehl_estimate C, K;
  double L = 1e-5, s8 = pow(L, 0.8);
  memset(&r, 0, sizeof r);
  r.Lambda = L;
  r.A.value = 2e-4;
  r.A.error = 1e-10;
  r.B.value = 3e-2;
  r.B.error = 2e-9;
  r.h0.value = 5e-4;
  r.h0.error = 1e-11;
  ehl_boundary_layer_prefactors(&r, &C, &K);
  ok(fabs(C.value - 2e-4 / s8) <= 1e-15 * fabs(C.value) &&
         fabs(C.error - 1e-10 / s8) <= 1e-15 * C.error &&
         fabs(K.value - (3e-2 - 2 * L / 5e-4) / s8) <= 1e-14 * fabs(K.value) &&
         fabs(K.error - (2e-9 + 2 * L / 25e-8 * 1e-11) / s8) <= 1e-14 * K.error,
     "C_A = A / Lambda^(4/5) = %.10g +- %.3g, K_B = (B - 2 Lambda / h0) / "
     "Lambda^(4/5) = %.10g +- %.3g (closed forms)", C.value, C.error, K.value,
     K.error);
  for (int model = 0; model < 2; model++) {
    const double truth[2][3] = {{0.7, -1.3, 0.4}, {0.2, 0.05, -0.3}};
    double Lm[9], q[9], qn[9], worst = 0.0;
    ehl_limit_fit f, fn;
    int rc = 0, hits = 0, trials = 0;
    unsigned long long seed = 88172645463325252ULL;
    for (int i = 0; i < 9; i++) {
      double Li = pow(10.0, -12 + 1.25 * i), s = pow(Li, 0.2);
      double b1 = model ? log(1 / Li) : s, b2 = model ? s : s * s;
      Lm[i] = Li;
      q[i] = truth[model][0] + truth[model][1] * b1 + truth[model][2] * b2;
    }
    rc |= ehl_fit_prefactor((ehl_limit_model)model, 9, Lm, q, &f);
    for (int k = 0; k < 3; k++)
      worst = fmax(worst, fabs(f.coef[k] - truth[model][k]));
    /* 400 draws of Gaussian noise (12 uniforms, xorshift64): the 95%
     * intervals must cover each coefficient in 95% of them, within the
     * binomial 3 sigma of 400 draws (+-3.3%) */
    for (int t = 0; t < 400; t++) {
      for (int i = 0; i < 9; i++) {
        double g = -6.0;
        for (int u = 0; u < 12; u++) {
          seed ^= seed << 13;
          seed ^= seed >> 7;
          seed ^= seed << 17;
          g += (double)(seed >> 11) / 9007199254740992.0;
        }
        qn[i] = q[i] + 1e-4 * g;
      }
      rc |= ehl_fit_prefactor((ehl_limit_model)model, 9, Lm, qn, &fn);
      for (int k = 0; k < 3; k++, trials++)
        hits += fabs(fn.coef[k] - truth[model][k]) <= fn.ci[k];
    }
    ok(rc == EHL_SUCCESS && worst <= 1e-10 && f.max_residual <= 1e-13 &&
           f.points == 9 && hits >= 0.917 * trials && hits <= 0.983 * trials,
       "ehl_fit_prefactor, %s: exact data give the coefficients to %.1e "
       "(max residual %.1e); under Gaussian noise the 95%% intervals cover "
       "them in %.1f%% of %d cases", ehl_limit_form((ehl_limit_model)model),
       worst, f.max_residual, 100.0 * hits / trials, trials);
  }
  {
    double Lm[5] = {1e-6, 1e-5, 1e-4, 1e-3, -1e-2}, q[5] = {1, 1, 1, 1, 1};
    ehl_limit_fit f;
    ok(ehl_fit_prefactor(EHL_LIMIT_POWER, 4, Lm, q, &f) == EHL_EINVAL &&
           ehl_fit_prefactor(EHL_LIMIT_POWER, 5, Lm, q, &f) == EHL_EINVAL,
       "ehl_fit_prefactor refuses 4 points and a Lambda <= 0 (EHL_EINVAL)");
  }
}

/* The closed form of Omega(lambda): both limits for any parameters, and
 * the fit recovers the parameters of data drawn from it */
static void test_omega_form(void)
{
  ehl_omega_form t = {0.45, 1.7, 2.5, 0.3028525715, 0, 0, 0}, f;
  double lam[24], Om[24], lo, hi;
  int rc;
  lo = ehl_omega_form_at(&t, 1e-9) / 1e-9;
  hi = ehl_omega_form_at(&t, 1e12) / pow(1e12, 1.0 / 3);
  ok(fabs(lo - 1) <= 1e-3 && fabs(hi / t.K_third - 1) <= 1e-3,
     "closed form: Omega/lambda = %.6f at lambda = 1e-9 (limit 1), "
     "Omega/lambda^(1/3) = %.6f at 1e12 (limit K_third = %.6f)", lo, hi,
     t.K_third);
  for (int i = 0; i < 24; i++) {
    lam[i] = pow(10.0, -3 + 0.3 * i);
    Om[i] = ehl_omega_form_at(&t, lam[i]);
  }
  rc = ehl_fit_omega_form(24, lam, Om, t.K_third, &f);
  ok(rc == EHL_SUCCESS && f.max_rel_error <= 1e-7 &&
         fabs(f.p - t.p) <= 1e-4 && fabs(f.w / t.w - 1) <= 1e-3 &&
         fabs(f.lc / t.lc - 1) <= 1e-3,
     "ehl_fit_omega_form on 24 samples of the form itself: p = %.6f (%.2f), "
     "w = %.5f (%.1f), lc = %.5f (%.1f), max relative error %.1e, %d "
     "iterations", f.p, t.p, f.w, t.w, f.lc, t.lc, f.max_rel_error,
     f.iterations);
  ok(ehl_fit_omega_form(5, lam, Om, t.K_third, &f) == EHL_EINVAL &&
         ehl_fit_omega_form(24, lam, Om, 0.0, &f) == EHL_EINVAL,
     "ehl_fit_omega_form refuses 5 samples and K_third = 0 (EHL_EINVAL)");
}

/* The rigid film with the Reynolds outlet by quadrature (GSL QAGIL on
 * (-inf, X], not the closed antiderivatives of the library): the
 * pressure's return to zero at X_r, the load K, and A's constant a =
 * Int_-inf^X_r (1/u - u_r/u^2) dX, u = 1 + X^2; B's is pi. */
typedef struct {
  double Xr;
  int which; /* 0: the pressure; 1: K's integrand; 2: a's */
} rigid_q;

static double rigid_f(double t, void *data)
{
  const rigid_q *q = data;
  double u = 1 + t * t, ur = 1 + q->Xr * q->Xr;
  switch (q->which) {
  case 0: return (t * t - q->Xr * q->Xr) / (u * u * u);
  case 1: return t * (q->Xr * q->Xr - t * t) / (u * u * u);
  default: return 1 / u - ur / (u * u);
  }
}

static double rigid_quad(double Xr, int which)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  rigid_q q = {Xr, which};
  gsl_function F = {rigid_f, &q};
  double v = NAN, err;
  if (!w || gsl_integration_qagil(&F, Xr, 1e-14, 1e-12, 200, w, &v, &err))
    v = NAN;
  gsl_integration_workspace_free(w);
  return v;
}

static void test_rigid_cavity(void)
{
  ehl_rigid_cavity c;
  double h = 1e-6, dP;
  ok(ehl_rigid_cavity_constants(&c) == EHL_SUCCESS,
     "ehl_rigid_cavity_constants");
  /* the seven digits */
  is_abs(c.X_r, 0.4751299, 5e-8, "X_r");
  is_abs(c.K, 0.2039570, 5e-8, "K");
  is_abs(2 * c.K / M_PI, 0.1298431, 5e-8, "thick h0/Lambda -> 2K/pi");
  /* the same numbers by quadrature: P(X_r) = 0 against the slope of P
   * (a root to 1e-12), K and a to the quadrature's 1e-12 */
  dP = (rigid_quad(c.X_r + h, 0) - rigid_quad(c.X_r - h, 0)) / (2 * h);
  ok(fabs(rigid_quad(c.X_r, 0)) <= 1e-12 * fabs(dP),
     "P(X_r) = %.2e by quadrature (slope %.4g): X_r is its root to 1e-12",
     rigid_quad(c.X_r, 0), dP);
  is_rel(c.K, rigid_quad(c.X_r, 1), 1e-11, "K by quadrature");
  is_rel(c.a, rigid_quad(c.X_r, 2), 1e-11, "a = A h0^(1/2) / Lambda by "
         "quadrature");
  is_abs(c.b, M_PI, 0, "b = Int dX / (1 + X^2) = pi");
  /* the torque-free state of the rigid film by the library's torque
   * balance (ehl_sliding_speed), on either substrate: Omega = Lambda -
   * lambda with A = Lambda h0^(-1/2) a, B = Lambda h0^(-1/2) b */
  for (int k = 0; k < 2; k++) {
    ehl_substrate sub = k ? EHL_THIN : EHL_THICK;
    double L = 1e4, h0 = L * c.K / (k ? 4.0 / 3 : M_PI / 2);
    double A = L * c.a / sqrt(h0), B = L * c.b / sqrt(h0);
    double lam = ehl_sliding_speed(sub, L, A, B, 0.0);
    is_rel((L - lam) / lam, c.rolling_ratio, 1e-14,
           "%s: the torque balance's Omega/lambda of the rigid film",
           k ? "thin" : "thick");
  }
  ok(ehl_rigid_cavity_constants(NULL) == EHL_EINVAL, "NULL refused");
}

int main(void)
{
  gsl_set_error_handler_off();
  test_extrapolate();
  test_extrapolate_terms();
  test_c_zero();
  test_back_spin();
  test_prefactors();
  test_omega_form();
  test_rigid_cavity();
  return tap_done();
}
