/* reynolds.c -- the discrete system: Reynolds flux balance (R), film (E) or
 * (W), load (L); its exact Jacobian-vector product; the integrals of
 * doc/model.md section 3.
 *
 * Unknowns u = (p_0 .. p_{n-1}, c) on the nodes x_i (uniform, or
 * clustered: grid.c), face widths dx_i = x_{i+1} - x_i and cell widths
 * w_i = (dx_{i-1} + dx_i) / 2.  The flux through face i (between nodes i
 * and i+1) is
 *
 *     Q_i = H3_i (p_{i+1} - p_i) / dx_i - Lambda hc_i,
 *     H3_i = (h_i^3 + h_{i+1}^3) / 2,   hc_i = Couette face value,
 *
 * or, with EHL_MIDPOINT, H3_i = hm_i^3 and hc_i = hm_i, hm_i = (h_i + h_{i+1})/2:
 * the mean of the cubes overstates H3 by 3 hm (h_{i+1} - h_i)^2 / 4, which
 * near the outlet, where the film doubles over a few cells, is the largest
 * error of the scheme (graded grid, Lambda = 1e-4, n = 800: A off by
 * 2.0e-3 with the mean of cubes and central Couette, 1.1e-4 with hm^3;
 * B 2.2e-4 against 5.5e-5).
 *
 * and the residual rows are
 *
 *     F_0 = p_0 - p_L,  F_{n-1} = p_{n-1} - p_R          (far field)
 *     F_i = (Q_i - Q_{i-1}) / (Lambda w_i),  0 < i < n-1  (R)
 *     F_n = (Int p dx - load) / load                      (L)
 *
 * Far field (opts.farfield): beyond the domain h ~ x^2, so the first
 * integral gives p' ~ Lambda / x^4 and p ~ -+Lambda / (3 x^3) (doc/model.md
 * sec. 4).  These tails set the boundary values, add their deflection to
 * (E) and their parts of the load and of A, B, E. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_poly.h>

#include "jacobian.h"
#include "solver_impl.h"

void ehl_face_h3(const ehl_solver *s, const double *h, size_t i, double *H3,
                 double dH3[2])
{
  if (s->opt.tuning.scheme == EHL_MIDPOINT) {
    double hm = 0.5 * (h[i] + h[i + 1]);
    *H3 = hm * hm * hm;
    dH3[0] = dH3[1] = 1.5 * hm * hm;
  } else {
    *H3 = 0.5 * (h[i] * h[i] * h[i] + h[i + 1] * h[i + 1] * h[i + 1]);
    dH3[0] = 1.5 * h[i] * h[i];
    dH3[1] = 1.5 * h[i + 1] * h[i + 1];
  }
}

void ehl_face_weights(const ehl_solver *s, size_t i, double a[3])
{
  ehl_scheme scheme = s->opt.tuning.scheme;
  a[0] = 0.0;
  a[1] = 0.5; /* central; also the first face, which has one upstream node */
  a[2] = 0.5;
  if (scheme == EHL_UPWIND1) {
    a[1] = 1.0;
    a[2] = 0.0;
  } else if (scheme == EHL_UPWIND2 && i >= 1) {
    /* linear extrapolation from upstream to the face's midpoint:
     * h_i + (h_i - h_{i-1}) r, r = dx_i / (2 dx_{i-1}); (3 h_i - h_{i-1}) / 2
     * on the uniform grid */
    double r = 0.5 * s->dxf[i] / s->dxf[i - 1]; /* exactly 1/2: uniform */
    a[0] = -r;
    a[1] = 1.0 + r;
    a[2] = 0.0;
  }
}

static double face_couette(const ehl_solver *s, const double *h, size_t i)
{
  double a[3];
  ehl_face_weights(s, i, a);
  return (i >= 1 ? a[0] * h[i - 1] : 0.0) + a[1] * h[i] + a[2] * h[i + 1];
}

/* F(x, X) = Int_X^inf ln(t - x) t^-3 dt for x <= X:
 * [ln(X - x) + phi(x/X)] / (2 X^2), phi(y) = (-ln(1-y) - y) / y^2. */
static double tail_log_integral(double x, double X)
{
  double y = x / X, phi = 0.0, yk = 1.0;
  if (fabs(y) < 0.5) {
    for (int k = 0; k < 60; k++) { /* 0.5^60 < eps / 1e3 */
      phi += yk / (k + 2);
      yk *= y;
    }
    return (log(X - x) + phi) / (2 * X * X);
  }
  if (X - x <= 0) /* limit y -> 1 of the closed form */
    return (log(X) - 1.0) / (2 * X * X);
  return ((1 - 1 / (y * y)) * log(X - x) + log(X) / (y * y) - 1 / y) /
         (2 * X * X);
}

void ehl_tail_shape(size_t n, const double *x, double x_min, double x_max,
                    int right, double *shape)
{
  /* (2/pi) Int ln|x - t| p_tail(t) dt for Lambda = 1, p_tail = -+1/(3 t^3);
   * right = 0: the outlet tail is a cavity at p = 0 (ehl_right_cavity) */
  double XL = -x_min, XR = x_max;
  for (size_t i = 0; i < n; i++)
    shape[i] = 2.0 / (3.0 * M_PI) *
               (tail_log_integral(-x[i], XL) -
                (right ? tail_log_integral(x[i], XR) : 0.0));
}

int ehl_right_cavity(const ehl_solver *s)
{
  return s->opt.problem.cavitation == EHL_CAVITATION_REYNOLDS &&
         s->opt.problem.cavity_pressure == 0;
}

/* Far-field pressure at distance X: p = -+Lambda Int_X^inf dx / h^2 with
 * h = x^2 - c - kappa ln x (kappa = 1 thick: the deflection of the load pi/2
 * far away; 0 thin), expanded to O(X^-7).  The h_s / h^3 part of the first
 * integral is O(h_s X^-5) and left out: it is the smaller correction in the
 * contact scale, and would couple the boundary to the whole flux. */
static double farfield_magnitude(double X, double c, double kappa,
                                 double *d_dc)
{
  double X2 = X * X, X3 = X2 * X, X5 = X3 * X2, X7 = X5 * X2;
  if (d_dc)
    *d_dc = 2 / (5 * X5) + 6 * c / (7 * X7);
  return 1 / (3 * X3) + (2 * c + kappa * (2 * log(X) + 0.4)) / (5 * X5) +
         3 * c * c / (7 * X7);
}

void ehl_boundary_pressure(const ehl_solver *s, double Lambda, double c,
                           double *p_left, double *p_right, double *dleft_dc,
                           double *dright_dc)
{
  double kappa = s->model->far_log, dl = 0.0, dr = 0.0;
  double XL = -s->x_min, XR = s->x_max;
  if (!s->opt.problem.farfield) {
    *p_left = *p_right = 0.0;
  } else {
    *p_left = Lambda * farfield_magnitude(XL, c, kappa, &dl);
    *p_right = -Lambda * farfield_magnitude(XR, c, kappa, &dr);
    dl *= Lambda;
    dr *= -Lambda;
  }
  if (ehl_right_cavity(s)) /* the outlet tail is cavitated: p = -P = 0 */
    *p_right = dr = 0.0;
  if (dleft_dc)
    *dleft_dc = s->opt.problem.farfield ? dl : 0.0;
  if (dright_dc)
    *dright_dc = s->opt.problem.farfield ? dr : 0.0;
}

/* Load carried by the two tails (they nearly cancel; a cavitated outlet
 * tail carries none). */
double ehl_tail_load(const ehl_solver *s, double Lambda)
{
  double XL = -s->x_min, XR = s->x_max;
  if (!s->opt.problem.farfield)
    return 0.0;
  if (ehl_right_cavity(s))
    return Lambda / 6 / (XL * XL);
  return Lambda / 6 * (1 / (XL * XL) - 1 / (XR * XR));
}

/* The load integral (L): the trapezoid rule, i.e. the exact integral of the
 * piecewise-linear pressure (thick: the one the kernel deflects), or
 * Simpson's rule on the thin graded grid (solver.c). */
static double load_integral(const ehl_solver *s, const double *p)
{
  double sum = 0.0;
  for (size_t i = 0; i < s->n; i++)
    sum += s->wload[i] * p[i];
  return sum;
}

/* Near dry h = x^2 - c - delta is a difference of O(1) terms a thousandth
 * of a millionth its size (h ~ Lambda^(3/5): 2e-8 at Lambda = 1e-12), and
 * their round-off, a few eps each, changed from one evaluation to the next:
 * the residual stalled at 6e-8 (n = 6401), and the Newton states it
 * accepted scattered A by 2e-6 relative.  On the half-space the dry
 * contact's part of the film is computed once to extended precision
 * instead, gap_ref = x^2 - c_dry - delta(p_ref), p_ref the Hertz pressure;
 * each evaluation deflects only p - p_ref, small near dry (the layers'
 * Lambda^(1/5), the interior's Lambda^(3/5)), and the state holds c -
 * c_dry, resolved to eps of the film where c's own last bit was 1e-8 of
 * it.  The same discrete film, now known to eps of h and of delta(p -
 * p_ref): the residual's floor at n = 6401, Lambda = 1e-12 fell to 3e-11.
 * The local coating (W), h = x^2 - c + p, is left as it was: its film is
 * 50x thicker at 1e-12, and the pressure's own last bit (eps of p ~ 1)
 * sets its floor whatever the reference. */
void ehl_film(ehl_solver *s, const double *p, double dc, double *delta,
              double *h)
{
  size_t n = s->n;
  for (size_t i = 0; i < n; i++)
    s->q[i] = p[i] - s->p_ref[i];
  s->model->deflect(s, s->q, delta); /* (E) or (W) */
  if (s->model->nonlocal &&
      s->opt.problem.farfield) /* the tails beyond the ends */
    for (size_t i = 0; i < n; i++)
      delta[i] += s->Lambda * s->tail_shape[i];
  for (size_t i = 0; i < n; i++)
    h[i] = (s->gap_ref[i] - dc) - delta[i];
}

/* defl_ref = K p_ref to extended precision (ehl_deflection_extended),
 * over the columns of the contact alone: the Hertz pressure vanishes
 * outside it, and the other columns added exact zeros (the same sums bit
 * for bit; 69% of the columns at Lambda = 1e-12). */
static void reference_deflection(ehl_solver *s)
{
  size_t n = s->n, lo = 0, hi = n;
  if (!s->kmat_deflection) {
    ehl_deflection_extended(s, s->p_ref, s->defl_ref);
    return;
  }
  while (lo < n && s->p_ref[lo] == 0)
    lo++;
  while (hi > lo && s->p_ref[hi - 1] == 0)
    hi--;
  for (size_t i = 0; i < n; i++) {
    const double *row = s->kmat + i * n;
    long double sum = 0.0L;
    for (size_t j = lo; j < hi; j++)
      sum += (long double)row[j] * s->p_ref[j];
    s->defl_ref[i] = (double)sum;
  }
}

int ehl_film_reference(ehl_solver *s)
{
  size_t n = s->n;
  s->p_ref = calloc(4 * n, sizeof(double)); /* p_ref = 0, c_ref = 0: (W) */
  if (!s->p_ref)
    return EHL_ENOMEM;
  s->defl_ref = s->p_ref + n;
  s->gap_ref = s->p_ref + 2 * n;
  s->q = s->p_ref + 3 * n;
  s->c_ref = 0.0;
  if (!s->model->nonlocal) { /* h = x^2 - c + p as it stands */
    memcpy(s->gap_ref, s->x2, n * sizeof(double));
    return EHL_SUCCESS;
  }
  s->c_ref = s->model->c_dry;
  for (size_t i = 0; i < n; i++)
    s->p_ref[i] = s->model->dry_pressure(s->model, s->x[i]);
  reference_deflection(s);
  for (size_t i = 0; i < n; i++)
    s->gap_ref[i] = (double)((long double)s->x[i] * s->x[i] -
                             (long double)s->c_ref -
                             (long double)s->defl_ref[i]);
  return EHL_SUCCESS;
}

void ehl_face_terms(const ehl_solver *s, const double *p, const double *h,
                    size_t i, double *poiseuille, double *couette)
{
  double H3, dH3[2];
  ehl_face_h3(s, h, i, &H3, dH3);
  *poiseuille = H3 * (p[i + 1] - p[i]) / s->dxf[i];
  *couette = s->Lambda * face_couette(s, h, i);
}

static double face_flux(const ehl_solver *s, const double *p, const double *h,
                        size_t i)
{
  double pois, cou;
  ehl_face_terms(s, p, h, i, &pois, &cou);
  return pois - cou;
}

/* The derivatives of the flux balance of row i. */
static void flux_row_derivatives(const ehl_solver *s, const double *p,
                                 const double *h, size_t i, double Fp[3],
                                 double Fh[4])
{
  double dxR = s->dxf[i], dxL = s->dxf[i - 1], Lam = s->Lambda;
  double scale = 1.0 / (Lam * s->wcell[i]);
  double a[3], b[3], gR, gL, H3R, H3L, wR[2], wL[2];
  gR = (p[i + 1] - p[i]) / dxR;
  gL = (p[i] - p[i - 1]) / dxL;
  ehl_face_h3(s, h, i, &H3R, wR);
  ehl_face_h3(s, h, i - 1, &H3L, wL);
  /* Poiseuille part: direct p dependence (tridiagonal) */
  Fp[0] = H3L / dxL * scale;
  Fp[1] = -(H3R / dxR + H3L / dxL) * scale;
  Fp[2] = H3R / dxR * scale;
  /* ... and through h^3 */
  Fh[0] = 0.0;
  Fh[3] = wR[1] * gR * scale;
  Fh[2] = (wR[0] * gR - wL[1] * gL) * scale;
  Fh[1] = -wL[0] * gL * scale;
  /* Couette part: -Lambda (hc_i - hc_{i-1}) scale */
  ehl_face_weights(s, i, a);
  ehl_face_weights(s, i - 1, b);
  for (int k = 0; k < 3; k++) {
    Fh[1 + k] -= Lam * a[k] * scale; /* face i touches nodes i-1..i+1 */
    Fh[k] += Lam * b[k] * scale;     /* face i-1 touches i-2..i      */
  }
  if (i < 2)
    Fh[0] = 0.0; /* node i-2 does not exist (its weight is zero) */
}

/* Cavitation (doc/model.md sec. 8): row i is the complementarity
 *
 *     Phi_i = max(F_i, -D_i (p_i + P)),
 *
 * the min-function of p_i + P >= 0 and -F_i >= 0 with the sign turned, so
 * that where the film is full Phi_i is F_i bit for bit.  In the cavity p
 * is constant, the Poiseuille flux vanishes and F_i = -(hc_i -
 * hc_{i-1})/w_i, minus the Couette flux's growth over the cell: negative
 * where the gap diverges, as the complementarity asks.  D_i = -dF_i/dp_i,
 * the row's Poiseuille diagonal (H3_i/dx_i + H3_{i-1}/dx_{i-1})/(Lambda
 * w_i), scales p_i + P to the row's own units, so that both arguments
 * change alike with p_i.  It depends on the film, so the cavity branch's
 * derivatives carry (p_i + P) dD_i/dh, which vanishes at the solution. */
static double cavity_scale(const ehl_solver *s, const double *h, size_t i,
                           double dD[3])
{
  double H3R, H3L, wR[2], wL[2], dxR = s->dxf[i], dxL = s->dxf[i - 1];
  double scale = 1.0 / (s->Lambda * s->wcell[i]);
  ehl_face_h3(s, h, i, &H3R, wR);
  ehl_face_h3(s, h, i - 1, &H3L, wL);
  dD[0] = wL[0] / dxL * scale; /* by h_{i-1}, h_i, h_{i+1} */
  dD[1] = (wR[0] / dxR + wL[1] / dxL) * scale;
  dD[2] = wR[1] / dxR * scale;
  return (H3R / dxR + H3L / dxL) * scale;
}

static double flux_row(const ehl_solver *s, const double *p, const double *h,
                       size_t i)
{
  return (face_flux(s, p, h, i) - face_flux(s, p, h, i - 1)) /
             (s->Lambda * s->wcell[i]) -
         (s->source ? s->source[i] : 0.0);
}

/* 1 if row i of (p, h) is in the cavity branch (-D (p + P) > F_i); D and
 * its derivatives by h_{i-1..i+1} into *D, dD. */
static int cavity_row(const ehl_solver *s, const double *p, const double *h,
                      size_t i, double *D, double dD[3])
{
  if (s->opt.problem.cavitation != EHL_CAVITATION_REYNOLDS)
    return 0;
  *D = cavity_scale(s, h, i, dD);
  return -*D * (p[i] + s->opt.problem.cavity_pressure) > flux_row(s, p, h, i);
}

int ehl_cavity_node(const ehl_solver *s, const double *p, const double *h,
                    size_t i)
{
  double D, dD[3];
  if (i == 0)
    return 0;
  if (i + 1 == s->n) /* the outlet boundary: cavitated at p = -P = 0 */
    return ehl_right_cavity(s);
  return cavity_row(s, p, h, i, &D, dD);
}

/* The derivatives of row i (jacobian.h): the Jacobian's rows, for
 * precond.c's band, dense.c's whole matrix and hodlr_jacobian.c's blocks,
 * so that every preconditioner sees the complementarity's active branch. */
void ehl_row_derivatives(const ehl_solver *s, const double *p,
                         const double *h, size_t i, double Fp[3],
                         double Fh[4])
{
  double D, dD[3], a;
  if (!cavity_row(s, p, h, i, &D, dD)) {
    flux_row_derivatives(s, p, h, i, Fp, Fh);
    return;
  }
  a = p[i] + s->opt.problem.cavity_pressure;
  Fp[0] = Fp[2] = 0.0;
  Fp[1] = -D;
  Fh[0] = 0.0;
  for (int k = 0; k < 3; k++)
    Fh[1 + k] = -a * dD[k];
}

/* The complementarity's cavity branch where it is active, over F's flux
 * rows (F holds the flux balances of (p, h)). */
static void cavity_rows(const ehl_solver *s, const double *p, const double *h,
                        double *F)
{
  double dD[3], P = s->opt.problem.cavity_pressure;
  for (size_t i = 1; i + 1 < s->n; i++)
    F[i] = fmax(F[i], -cavity_scale(s, h, i, dD) * (p[i] + P));
}

int ehl_residual(ehl_solver *s, const double *u, double *F)
{
  size_t n = s->n;
  const double *p = u;
  double pL, pR, Qprev;
  ehl_film(s, p, u[n], s->delta, s->h);
  for (size_t i = 0; i < n; i++)
    if (!(s->h[i] > 0))
      return 1; /* recoverable: KINSOL shortens the step */
  ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, NULL, NULL);
  F[0] = p[0] - pL;
  F[n - 1] = p[n - 1] - pR;
  Qprev = face_flux(s, p, s->h, 0);
  for (size_t i = 1; i + 1 < n; i++) {
    double Q = face_flux(s, p, s->h, i);
    F[i] = (Q - Qprev) / (s->Lambda * s->wcell[i]) -
           (s->source ? s->source[i] : 0.0);
    Qprev = Q;
  }
  if (s->opt.problem.cavitation == EHL_CAVITATION_REYNOLDS)
    cavity_rows(s, p, s->h, F);
  F[n] = (load_integral(s, p) + ehl_tail_load(s, s->Lambda) - s->load) /
         s->load;
  s->residual_evals++;
  return 0;
}

/* The rows of (p, h) in the cavity branch, with their D and dD, into
 * s->cav_row and s->cav_d: they depend on the point alone, and GMRES
 * multiplies by J at one point many times (the thin coating's cavitating
 * run spent 16% of its time finding them again in every product).  0, or
 * -1 if the lists cannot be allocated. */
static int cavity_list(ehl_solver *s, const double *p, const double *h)
{
  size_t n = s->n, m = 0;
  if (!s->cav_row) {
    s->cav_row = malloc(n * sizeof *s->cav_row);
    s->cav_d = malloc(4 * n * sizeof *s->cav_d);
    if (!s->cav_row || !s->cav_d) {
      free(s->cav_row);
      free(s->cav_d);
      s->cav_row = NULL;
      s->cav_d = NULL;
      return -1;
    }
  }
  for (size_t i = 1; i + 1 < n; i++) {
    double *d = s->cav_d + 4 * m;
    if (cavity_row(s, p, h, i, &d[0], d + 1))
      s->cav_row[m++] = i;
  }
  s->cav_rows = m;
  return 0;
}

void ehl_jtimes(ehl_solver *s, const double *u, const double *v, double *Jv)
{
  size_t n = s->n;
  const double *p = u, *h = s->hj;
  double *dh = s->dh, dQprev = 0.0;
  int cav = s->opt.problem.cavitation == EHL_CAVITATION_REYNOLDS;
  if (!s->hj_valid) {
    ehl_film(s, p, u[n], s->deltaj, s->hj);
    s->hj_valid = 1;
  }
  if (cav && s->hj_valid != 2 && cavity_list(s, p, h) == 0)
    s->hj_valid = 2; /* the cavity rows are this film's */
  /* dh = -dc - d(delta), the deflection being linear in p */
  s->model->deflect(s, v, s->dtmp);
  for (size_t i = 0; i < n; i++)
    dh[i] = -v[n] - s->dtmp[i];
  {
    double pL, pR, dL, dR;
    ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, &dL, &dR);
    Jv[0] = v[0] - dL * v[n];
    Jv[n - 1] = v[n - 1] - dR * v[n];
  }
  for (size_t i = 0; i + 1 < n; i++) {
    double a[3], H3, dH3, w3[2], g, dQ, dhc;
    ehl_face_h3(s, h, i, &H3, w3);
    dH3 = w3[0] * dh[i] + w3[1] * dh[i + 1];
    g = (p[i + 1] - p[i]) / s->dxf[i];
    ehl_face_weights(s, i, a);
    dhc = (i >= 1 ? a[0] * dh[i - 1] : 0.0) + a[1] * dh[i] + a[2] * dh[i + 1];
    dQ = dH3 * g + H3 * (v[i + 1] - v[i]) / s->dxf[i] - s->Lambda * dhc;
    if (i >= 1)
      Jv[i] = (dQ - dQprev) / (s->Lambda * s->wcell[i]);
    dQprev = dQ;
  }
  if (cav && s->hj_valid == 2)
    for (size_t k = 0; k < s->cav_rows; k++) {
      size_t i = s->cav_row[k];
      const double *d = s->cav_d + 4 * k;
      Jv[i] = -d[0] * v[i] - (p[i] + s->opt.problem.cavity_pressure) *
                                 (d[1] * dh[i - 1] + d[2] * dh[i] +
                                  d[3] * dh[i + 1]);
    }
  else if (cav) /* no room for the lists: found again */
    for (size_t i = 1; i + 1 < n; i++) {
      double D, dD[3];
      if (cavity_row(s, p, h, i, &D, dD))
        Jv[i] = -D * v[i] - (p[i] + s->opt.problem.cavity_pressure) *
                                (dD[0] * dh[i - 1] + dD[1] * dh[i] +
                                 dD[2] * dh[i + 1]);
    }
  Jv[n] = load_integral(s, v) / s->load;
  s->jv_evals++;
}

/* The largest relative residual of the rows at the film in s->h, each
 * flux row less min(floor[i], cap) where floor is given. */
static double residual_rows(const ehl_solver *s, const double *u,
                            const double *floor, double cap, double *rows)
{
  size_t n = s->n;
  const double *p = u, *h = s->h;
  double pL, pR, worst, pmax = 0.0, prev_Q = 0.0, prev_mag = 0.0;
  for (size_t i = 0; i < n; i++) {
    if (!(h[i] > 0) || !isfinite(p[i]))
      return INFINITY;
    pmax = fmax(pmax, fabs(p[i]));
  }
  ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, NULL, NULL);
  worst = fmax(fabs(p[0] - pL), fabs(p[n - 1] - pR)) / fmax(pmax, 1e-300);
  /* each cell: flux imbalance relative to the size of the flux terms */
  for (size_t i = 0; i + 1 < n; i++) {
    double pois, cou, Q, mag;
    ehl_face_terms(s, p, h, i, &pois, &cou);
    Q = pois - cou;
    mag = fabs(pois) + fabs(cou);
    if (i >= 1) {
      double src = s->source ? s->source[i] * s->Lambda * s->wcell[i] : 0.0;
      double imbalance = Q - prev_Q - src, D, dD[3];
      if (cavity_row(s, p, h, i, &D, dD)) /* the row is Phi_i */
        imbalance = -D * (p[i] + s->opt.problem.cavity_pressure) *
                    (s->Lambda * s->wcell[i]);
      if (rows)
        rows[i] = imbalance / (mag + prev_mag);
      worst = fmax(worst, fabs(imbalance) / (mag + prev_mag) -
                              (floor ? fmin(floor[i], cap) : 0.0));
    }
    prev_Q = Q;
    prev_mag = mag;
  }
  worst = fmax(worst, fabs(load_integral(s, p) +
                           ehl_tail_load(s, s->Lambda) - s->load) /
                          s->load);
  return isfinite(worst) ? worst : INFINITY;
}

double ehl_relative_residual(ehl_solver *s, const double *u)
{
  ehl_film(s, u, u[s->n], s->delta, s->h);
  return residual_rows(s, u, NULL, 0.0, NULL);
}

/* The round-off level of ehl_relative_residual at the film of its last
 * call: h = (gap_ref - dc) - delta (ehl_film) is known to b = 4 eps
 * (|gap_ref - dc| + |delta|) plus the FFT's eps log2(2 n_u) max|delta|,
 * which moves face i's flux by dQ = 1.5 (h_i^2 b_i + h_{i+1}^2 b_{i+1})
 * |p'| + Lambda sum |a_k| b_k.  (Summed as x^2 - c - delta, b was 4 eps
 * (x^2 + |c| + |delta|): 5e-10 at Lambda = 1e-8, 6e-8 at 1e-12.)  The
 * local coating (W) keeps that film, h = x^2 - c + p (ehl_film_reference),
 * and its b = 4 eps (x^2 + |c| + |p|). */
/* The round-off level of each flux row i (into f[i], 0 < i < n-1, if f is
 * not NULL); returns their maximum.  far_field adds, beyond the contact,
 * the precision the Newton steps leave in p (below): the per-row test
 * allows it, but not KINSOL's one stopping target for all rows, which
 * would then stop the contact rows early too. */
#define FAR_FIELD_FROM 2.0
static double floor_rows(const ehl_solver *s, const double *u, double *f,
                         int far_field)
{
  size_t n = s->n;
  const double *h = s->h, *d = s->delta, *p = u;
  double eps = DBL_EPSILON, dmax = 0.0, pmax = 0.0, fft, worst = 0.0,
         prev_dq = 0.0, prev_mag = 0.0, dc = u[n];
  for (size_t i = 0; i < n; i++) {
    dmax = fmax(dmax, fabs(d[i]));
    pmax = fmax(pmax, fabs(p[i]));
  }
  fft = eps * log2(2.0 * (double)s->nu) * dmax;
#define B(k)                                                                 \
  (4 * eps *                                                                 \
       (s->kernel ? fabs(s->gap_ref[k] - dc) : s->x2[k] + fabs(dc)) +        \
   4 * eps * fabs(d[k]) + fft)
  for (size_t i = 0; i + 1 < n; i++) {
    double pois, cou, a[3], dq, mag;
    ehl_face_terms(s, p, h, i, &pois, &cou);
    ehl_face_weights(s, i, a);
    double H3, w3[2];
    ehl_face_h3(s, h, i, &H3, w3);
    /* ... and the difference p_{i+1} - p_i itself, known to 2 eps |p|:
     * over the graded grid's finest cells (1e-8 wide near dry) this is the
     * larger part.  Beyond the contact (|x| > FAR_FIELD_FROM) p ~
     * Lambda/x^3 lies many decades below max|p|, and the Newton steps,
     * driven by the contact rows' round-off, fix it only to about eps
     * max|p|: Lambda = 1e-12 on a 4x longer domain (|x| <= 64), the last
     * rows stalled at 2e-9 against a floor of 1e-14 */
    double pe = fabs(p[i]) + fabs(p[i + 1]) +
                (far_field && fabs(s->x[i]) > FAR_FIELD_FROM ? pmax : 0.0);
    dq = (w3[0] * B(i) + w3[1] * B(i + 1)) *
             fabs(p[i + 1] - p[i]) / s->dxf[i] +
         H3 * 2 * eps * pe / s->dxf[i] +
         s->Lambda * ((i >= 1 ? fabs(a[0]) * B(i - 1) : 0.0) +
                      fabs(a[1]) * B(i) + fabs(a[2]) * B(i + 1));
    mag = fabs(pois) + fabs(cou);
    if (i >= 1) {
      double fi = mag + prev_mag > 0 ? (dq + prev_dq) / (mag + prev_mag) : 0.0;
      fi = isfinite(fi) ? fi : 0.0;
      worst = fmax(worst, fi);
      if (f)
        f[i] = fi;
    }
    prev_dq = dq;
    prev_mag = mag;
  }
#undef B
  return isfinite(worst) ? worst : 0.0;
}

double ehl_residual_floor(const ehl_solver *s, const double *u)
{
  return floor_rows(s, u, NULL, 0);
}

double ehl_residual_excess(ehl_solver *s, const double *u, double cap)
{
  ehl_film(s, u, u[s->n], s->delta, s->h);
  floor_rows(s, u, s->dtmp, 1);
  return residual_rows(s, u, s->dtmp, cap, NULL);
}

/* What no state of doubles can do better: each flux row's change when
 * every component of u moves by one unit in its last place, of signs from
 * a fixed sequence, the most of NOISE_TRIALS such moves.  Near dry the
 * contact's rows see each p_j ~ 1 through the kernel while the film is
 * 1e-9 of the deflection: at Lambda = 3e-14, n = 1025, the rows' noise was
 * 1e-9 to 3e-9 against floor_rows' 1.8e-10, and Newton stalled at 2e-10
 * to 3e-10 on every grid (line searches of 30 halvings, 150 s in all). */
#define NOISE_TRIALS 4

/* 0 if a film was not positive (no row then gets any noise) */
static int noise_rows(ehl_solver *s, const double *u, double *noise,
                      double *rows, double *row0, double *up)
{
  size_t n = s->n;
  unsigned long long seq = 0x9E3779B97F4A7C15ULL;
  int ok;
  ehl_film(s, u, u[n], s->delta, s->h);
  ok = isfinite(residual_rows(s, u, NULL, 0.0, row0));
  for (size_t i = 0; i < n; i++)
    noise[i] = 0.0;
  for (int t = 0; t < NOISE_TRIALS && ok; t++) {
    for (size_t i = 0; i <= n; i++) {
      seq = seq * 6364136223846793005ULL + 1442695040888963407ULL;
      up[i] = u[i] + ((seq >> 63) ? 1 : -1) * DBL_EPSILON * fabs(u[i]);
    }
    ehl_film(s, up, up[n], s->delta, s->h);
    ok = isfinite(residual_rows(s, up, NULL, 0.0, rows));
    for (size_t i = 1; ok && i + 1 < n; i++)
      noise[i] = fmax(noise[i], fabs(rows[i] - row0[i]));
  }
  if (!ok)
    for (size_t i = 0; i < n; i++)
      noise[i] = 0.0;
  ehl_film(s, u, u[n], s->delta, s->h);
  return ok;
}

double ehl_stopping_excess(ehl_solver *s, const double *u)
{
  double excess = ehl_residual_excess(s, u, EHL_ROUNDOFF_MAX);
  /* a state short of the model's floor may be at its own precision:
   * Lambda = 3e-14, whose contact rows no double state brings below 1e-9
   * (below); the next Newton step's effect, noise there, is the solver's
   * part of the bars (budget.c) */
  if (excess > s->opt.tuning.rtol &&
      ehl_relative_residual(s, u) < EHL_ROUNDOFF_MAX)
    excess = ehl_residual_excess_noise(s, u, EHL_ROUNDOFF_MAX);
  return excess;
}

double ehl_residual_excess_noise(ehl_solver *s, const double *u, double cap)
{
  size_t n = s->n;
  double *w = malloc(4 * (n + 1) * sizeof *w), excess;
  /* no work space, or a perturbed film not positive: the first reading */
  if (!w ||
      !noise_rows(s, u, w, w + (n + 1), w + 2 * (n + 1), w + 3 * (n + 1))) {
    free(w);
    return ehl_residual_excess(s, u, cap);
  }
  floor_rows(s, u, s->dtmp, 1);
  for (size_t i = 0; i < n; i++)
    s->dtmp[i] = fmax(s->dtmp[i], w[i]);
  excess = residual_rows(s, u, s->dtmp, cap, NULL);
  free(w);
  return excess;
}

/* The parabola through (x_{i-1..i+1}, f) as f[i] + b t + a t^2, t = x - x_i. */
static void parabola(const double *x, const double *f, size_t i, double *a,
                     double *b)
{
  double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
  double sl = (f[i] - f[i - 1]) / hl, sr = (f[i + 1] - f[i]) / hr;
  *a = (sr - sl) / (hl + hr);
  *b = (sr * hl + sl * hr) / (hl + hr);
}

/* Vertex of the parabola through (x_{i-1..i+1}, f); returns f there. */
static double parabola_vertex(const double *x, const double *f, size_t i,
                              double *xv)
{
  double a, b, t;
  parabola(x, f, i, &a, &b);
  t = a != 0 ? -b / (2 * a) : 0.0;
  if (t < x[i - 1] - x[i] || t > x[i + 1] - x[i])
    t = 0.0;
  *xv = x[i] + t;
  return f[i] + b * t + a * t * t;
}

/* Index of the node nearest x0, in [1, n-2]. */
static size_t nearest_node(const ehl_solver *s, double x0)
{
  size_t lo = 0, hi = s->n - 1;
  while (hi - lo > 1) { /* x[lo] <= x0 < x[hi] */
    size_t mid = lo + (hi - lo) / 2;
    if (s->x[mid] <= x0)
      lo = mid;
    else
      hi = mid;
  }
  if (x0 - s->x[lo] > s->x[hi] - x0)
    lo = hi;
  return lo < 1 ? 1 : lo > s->n - 2 ? s->n - 2 : lo;
}

/* The tails of A, B and E beyond distance X (doc/model.md sec. 4): in
 * the far field h = x^2 - c - kappa ln x and p' = Lambda (h - h_s) / h^3.
 * Integrated by GSL's QAGIU; E by parts from the boundary value p_X. */
typedef struct {
  double c, kappa, hs;
  int what; /* 0: (h - h_s)/h^2 (A), 1: 1/h (B), 2: x^2/2 (h - h_s)/h^3 */
} tail_params;

static double tail_integrand(double x, void *data)
{
  const tail_params *t = data;
  double h = x * x - t->c - t->kappa * log(x);
  if (t->what == 0)
    return (h - t->hs) / (h * h);
  if (t->what == 1)
    return 1 / h;
  return 0.5 * x * x * (h - t->hs) / (h * h * h);
}

/* A cavitated tail (cavity: p = 0 beyond X, a full film of the gap)
 * adds only B, Int Lambda / h; A and E have no pressure there. */
static void far_tails(const ehl_solver *s, double c, double hs, double X,
                      double p_X, int right, int cavity, double *A, double *B,
                      double *E, gsl_integration_workspace *w)
{
  tail_params t = {c, s->model->far_log, hs, 0};
  gsl_function f = {tail_integrand, &t};
  double val[3], err, Lam = s->Lambda;
  for (t.what = 0; t.what < 3; t.what++)
    if (cavity && t.what != 1)
      val[t.what] = 0.0;
    else if (gsl_integration_qagiu(&f, X, 0.0, 1e-12, w->limit, w,
                                   &val[t.what], &err) != GSL_SUCCESS)
      val[t.what] = NAN; /* reported as a failure upstream */
  *A += Lam * val[0];
  *B += Lam * val[1];
  /* right: Int x p = -X^2/2 p_X - Lambda Int x^2/2 g; left: +X^2/2 p_X - ... */
  *E += (right ? -0.5 : 0.5) * X * X * p_X - Lam * val[2];
}

/* Points read between the nodes come from the local polynomial through
 * the nodal values (GSL's divided differences), not from the
 * piecewise-linear interpolant, whose error (h^2/8) p'' t (1 - t) jumps
 * with the point's place t in its cell as n doubles (Richardson's bars
 * missed by 5x: inlet_width at Lambda = 1e-5, x_p_max 7.7x at 1e-2 from the
 * 3-node vertex).  A cubic (nodes lo .. lo+3, the point in the middle
 * cell) or a centred quartic (lo .. lo+4; a cubic's one-sided stencil
 * biased x_p_max 10x at 1e-4): their O(h^4) is far below the nodal values'
 * smooth O(h^2). */
typedef struct {
  double xa[5], dd[5], w[5];
  size_t m;
} local_poly;

static void local_poly_init(local_poly *q, const ehl_solver *s,
                            const double *f, size_t lo, size_t m)
{
  q->m = m;
  memcpy(q->xa, s->x + lo, m * sizeof *q->xa);
  gsl_poly_dd_init(q->dd, q->xa, f + lo, m);
}

static double local_poly_at(const local_poly *q, double x)
{
  return gsl_poly_dd_eval(q->dd, q->xa, q->m, x);
}

static double local_poly_slope(local_poly *q, double x)
{
  double c[5];
  gsl_poly_dd_taylor(c, x, q->dd, q->xa, q->m, q->w);
  return c[1];
}

/* x in [a, b] where g(x) = sign (q(x) - level) (slope: of q') changes
 * from <= 0 to > 0, by bisection to rounding; NAN without that change */
static double local_poly_zero(local_poly *q, int slope, double level,
                              double sign, double a, double b)
{
#define G(x) (sign * ((slope ? local_poly_slope(q, (x)) : local_poly_at(q, (x))) - level))
  if (!(G(a) <= 0 && G(b) > 0))
    return NAN;
  for (int it = 0; it < 200 && b - a > 4 * DBL_EPSILON * fmax(1, fabs(b));
       it++) {
    double mid = 0.5 * (a + b);
    if (G(mid) > 0)
      b = mid;
    else
      a = mid;
  }
#undef G
  return 0.5 * (a + b);
}

/* The cubic of f through the nodes around [x_i, x_{i+1}] */
static void local_cubic(local_poly *q, const ehl_solver *s, const double *f,
                        size_t i)
{
  size_t lo = i < 1 ? 0 : i + 3 > s->n ? s->n - 4 : i - 1;
  local_poly_init(q, s, f, lo, 4);
}

/* The extremum of f near node i (the largest nodal value of sign * f):
 * the zero of the centred quartic's slope in [x_{i-1}, x_{i+1}].  Returns
 * f there, its place in *xv (node i itself without an interior one). */
static double local_extremum(const ehl_solver *s, const double *f, size_t i,
                             double sign, double *xv)
{
  local_poly q;
  double x;
  *xv = s->x[i];
  if (i < 2 || i + 3 > s->n)
    return f[i];
  local_poly_init(&q, s, f, i - 2, 5);
  /* a maximum of sign * f: its slope falls through 0 */
  x = local_poly_zero(&q, 1, 0.0, -sign, s->x[i - 1], s->x[i + 1]);
  if (!isfinite(x))
    return f[i];
  *xv = x;
  return local_poly_at(&q, x);
}

/* The inlet layer's width: -1 - x_half, where x_half < -1 is the nearest
 * point left of the dry edge with p(x_half) = p(-1) / 2.  Inside the layer
 * p ~ Lambda^(1/5) f((x + 1) / Lambda^(2/5)), so this distance scales with
 * the layer, whatever f is.  Both p(-1) and the crossing are read from the
 * local cubic.  NAN if p does not fall to half on the inlet side (no
 * contact layer, e.g. large Lambda). */
static double inlet_width(const ehl_solver *s, const double *p)
{
  local_poly q;
  double half, edge = -s->model->contact_halfwidth; /* -1 but a layer's */
  size_t i;
  if (s->x_min >= edge || s->x_max <= edge || s->n < 6)
    return NAN;
  i = nearest_node(s, edge);
  if (s->x[i] > edge)
    i--; /* x[i] <= edge < x[i + 1] */
  local_cubic(&q, s, p, i);
  half = 0.5 * local_poly_at(&q, edge);
  if (!(half > 0))
    return NAN;
  for (; i > 0; i--)
    if (p[i - 1] <= half && p[i] > half) {
      double x;
      local_cubic(&q, s, p, i - 1);
      x = local_poly_zero(&q, 0, half, 1.0, s->x[i - 1], s->x[i]);
      if (!isfinite(x)) { /* the cubic does not cross in this cell */
        double w = (p[i] - half) / (p[i] - p[i - 1]);
        x = s->x[i] - w * s->dxf[i - 1];
      }
      return edge - x;
    }
  return NAN;
}

/* The graded grid's film between the nodes is known exactly: the
 * deflection of the piecewise-linear pressure at any x (graded.c).  Its
 * minimum near node i, by GSL's Brent minimizer on [x_{i-1}, x_{i+1}],
 * converges smoothly with n; the vertex of the nodal parabola jumps as the
 * constriction moves between nodes (observed orders of h_min 5.5, 2.1,
 * 1.4 at Lambda = 1e-12).  Falls back to the parabola's vertex (*xv in,
 * the returned value computed here) if the minimizer cannot start. */
typedef struct {
  ehl_solver *s;
  const double *p;
  double dc; /* the state's c - c_ref (exact: c itself is rounded) */
} film_params;

static double film_at(double xq, void *data)
{
  const film_params *f = data;
  ehl_solver *s = f->s;
  double tail = 0.0, d;
  /* as s->tail_shape: the half-space's alone */
  if (s->opt.problem.farfield && s->model->far_log != 0)
    ehl_tail_shape(1, &xq, s->x_min, s->x_max, !ehl_right_cavity(s), &tail);
  d = s->model->deflection_at(s->model_data, s->n, s->x, f->p, xq) +
      s->Lambda * tail;
  /* near dry x^2, c and d are ~1e8 times the film: the sum in long double,
   * from the state's own c - c_ref, so that the film is known to eps of
   * itself plus the deflection sum's rounding (ehl_film) */
  return (double)((long double)xq * xq - (long double)s->c_ref -
                  (long double)f->dc - (long double)d);
}

/* The film's minimum near node i.  Its value is the exact film's minimum
 * on [x_{i-1}, x_{i+1}] (GSL's Brent minimizer, from the quartic's place
 * xm), smooth in n: the log kernel smooths the pressure's interpolation
 * error away.  Its place is not taken from there: a minimizer finds it
 * only to sqrt(eps h / h''), and the film's slope between the nodes, a
 * Hilbert transform of that interpolation error, keeps the error's
 * amplitude, O(h^2) with a phase that jumps as n doubles (the exact
 * slope's zero gave ratios of x_h_min's differences 2.3, 4.0, 3.6, 4.2 at
 * Lambda = 1e-4 from n = 400 to 6400, and R(1600) 6x off its bar;
 * Hermite cubics on the exact nodal slopes 1.6, 4.7, 3.6, 4.2).  The place
 * is the minimum of the quartic through the nodal film (local_extremum),
 * whose error is the nodal values' smooth O(h^2): ratios 0.4, 3.5, 3.8,
 * 4.0.  (The value at the quartic's place converged less cleanly: h_min's
 * relative bars 2e-4 at 1e-3 to 1e-5, against 1e-5 so.) */
static double film_minimum_value(ehl_solver *s, const double *p, double dc,
                                 size_t i, double xm)
{
  film_params fp = {s, p, dc};
  gsl_function F = {film_at, &fp};
  gsl_min_fminimizer *m;
  double a = s->x[i - 1], b = s->x[i + 1], fm, best;
  int status = GSL_CONTINUE;
  if (!(xm > a && xm < b))
    xm = s->x[i];
  fm = film_at(xm, &fp);
  best = fm;
  if (!(fm < film_at(a, &fp) && fm < film_at(b, &fp)))
    return fmin(best, s->h[i]); /* no interior minimum to bracket */
  m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!m || gsl_min_fminimizer_set_with_values(m, &F, xm, fm, a,
                                               film_at(a, &fp), b,
                                               film_at(b, &fp)) != GSL_SUCCESS) {
    gsl_min_fminimizer_free(m);
    return best;
  }
  for (int it = 0; it < 100 && status == GSL_CONTINUE; it++) {
    if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS)
      break;
    status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(m),
                                   gsl_min_fminimizer_x_upper(m),
                                   1e-300, 1e-14);
  }
  best = gsl_min_fminimizer_f_minimum(m);
  gsl_min_fminimizer_free(m);
  return best;
}

static double film_minimum(ehl_solver *s, const double *p, double dc,
                           size_t i, double *xv)
{
  local_extremum(s, s->h, i, -1.0, xv);
  return film_minimum_value(s, p, dc, i, *xv);
}

/* The thin coating's film between nodes, x^2 - c + p(x) with p linear on
 * each cell (eq. W): its minimum on the cells around node i, where
 * h' = 2x + p' vanishes, exact for the discrete pressure (the nodal
 * parabola's vertex missed its bar 4x at Lambda = 4.62). */
static double thin_film_minimum(const ehl_solver *s, const double *p,
                                double c, size_t i, double *xv)
{
  double best = s->h[i];
  *xv = s->x[i];
  for (size_t e = i - 1; e <= i && e + 1 < s->n; e++) {
    double slope = (p[e + 1] - p[e]) / s->dxf[e], xs = -0.5 * slope;
    if (xs > s->x[e] && xs < s->x[e + 1]) {
      double h = xs * xs - c + p[e] + slope * (xs - s->x[e]);
      if (h < best) {
        best = h;
        *xv = xs;
      }
    }
  }
  return best;
}

/* h(0): the exact film of the discrete pressure where the kernel gives
 * it at any point, else the local cubic of the nodal film (a node sits at
 * 0 on symmetric grids; not so above Lambda = 1/2, where the quadratic's
 * error jumped with 0's place in its cell: 3.8x its bar at Lambda = 1) */
static double h0_at(ehl_solver *s, const double *p, double dc)
{
  film_params fp = {s, p, dc};
  local_poly q;
  size_t i = nearest_node(s, 0.0);
  if (s->graded && s->kernel && s->model->deflection_at)
    return film_at(0.0, &fp);
  if (s->x[i] > 0.0 && i > 0)
    i--;
  local_cubic(&q, s, s->h, i);
  return local_poly_at(&q, 0.0);
}

void ehl_result_problem(const ehl_solver *s, ehl_result *res)
{
  res->substrate = s->opt.problem.substrate;
  res->contact_halfwidth = s->model->contact_halfwidth;
  if (res->substrate == EHL_LAYER) {
    res->thickness = s->opt.problem.thickness;
    res->poisson = s->opt.problem.poisson;
    res->base = s->opt.problem.base;
  }
}

/* The film h crosses level upwards in [x_i, x_{i+1}] (local cubic). */
static double film_crossing(const ehl_solver *s, const double *h, size_t i,
                            double level)
{
  local_poly q;
  double x;
  local_cubic(&q, s, h, i);
  x = local_poly_zero(&q, 0, level, 1.0, s->x[i], s->x[i + 1]);
  if (!isfinite(x)) /* the cubic does not cross in this cell */
    x = s->x[i] + (level - h[i]) / (h[i + 1] - h[i]) * s->dxf[i];
  return x;
}

/* The first node at or after `from` where the film rises through level
 * (h[i] <= level < h[i+1]), up to `to`; n if none. */
static size_t film_rise(const ehl_solver *s, const double *h, size_t from,
                        size_t to, double level)
{
  for (size_t i = from; i < to && i + 1 < s->n; i++)
    if (h[i] <= level && h[i + 1] > level)
      return i;
  return s->n;
}

/* The rupture point and the cavity's length (doc/model.md sec. 8).  Where
 * the film is full its flux is h^3 p' - Lambda h = -Lambda h_s, and the
 * Swift-Stieber rupture (p = -P, p' = 0) sits where h = h_s on the
 * diverging side: read there from the film's local cubic, as the smooth
 * film converges with n where the pressure's contact with -P (a double
 * root) is found only to O(sqrt) of the nodal error.  The reformation, if
 * the cavity closes inside the domain, is where h reaches the outlet
 * film's h_f = -Q_out / Lambda. */
static void cavity_extent(ehl_solver *s, const double *p, const double *h,
                          size_t imin, ehl_result *res)
{
  size_t n = s->n, first = n, last = n, i;
  double Lam = s->Lambda, xr, xf = s->x_max;
  res->x_rupture.value = NAN;
  res->cavitated_length.value = 0.0;
  for (i = imin; i < n; i++)
    if (ehl_cavity_node(s, p, h, i)) {
      first = i;
      break;
    }
  if (first == n)
    return;
  for (last = first; last + 1 < n && ehl_cavity_node(s, p, h, last + 1);)
    last++;
  i = film_rise(s, h, imin, first + 1, -face_flux(s, p, h, 0) / Lam);
  xr = i < n ? film_crossing(s, h, i, -face_flux(s, p, h, 0) / Lam)
             : s->x[first];
  if (last + 1 < n) { /* reformation inside the domain */
    double hf = -face_flux(s, p, h, n - 2) / Lam;
    i = film_rise(s, h, last > 1 ? last - 1 : 0, n - 1, hf);
    xf = i < n ? film_crossing(s, h, i, hf) : s->x[last];
  }
  res->x_rupture.value = xr;
  res->cavitated_length.value = xf - xr;
}

int ehl_cavity_in_domain(ehl_solver *s, const double *u)
{
  size_t n = s->n;
  if (s->opt.problem.cavitation != EHL_CAVITATION_REYNOLDS ||
      ehl_right_cavity(s))
    return 1;
  ehl_film(s, u, u[n], s->delta, s->h);
  return u[n - 1] + s->opt.problem.cavity_pressure >= 0 &&
         !ehl_cavity_node(s, u, s->h, n - 2);
}

int ehl_cavity_past_end(const ehl_solver *s, const double *u)
{
  double pL, pR;
  if (s->opt.problem.cavitation != EHL_CAVITATION_REYNOLDS ||
      ehl_right_cavity(s))
    return 0;
  ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, NULL,
                        NULL);
  return pR + s->opt.problem.cavity_pressure < 0;
}

void ehl_quantities(ehl_solver *s, const double *u, ehl_result *res)
{
  size_t n = s->n, imin = 1, imax = 1;
  const double *p = u, *x = s->x;
  double *h = s->h, A = 0, B = 0, E = 0, Lam = s->Lambda;
  double XL = -s->x_min, XR = s->x_max, Qmin = INFINITY, Qmax = -INFINITY;
  double c = ehl_state_c(s, u);
  int cavitating = s->opt.problem.cavitation == EHL_CAVITATION_REYNOLDS;
  ehl_film(s, p, u[n], s->delta, h);
  for (size_t i = 0; i + 1 < n; i++) {
    double Q = face_flux(s, p, h, i), dx = s->dxf[i];
    A += 0.5 * (h[i] + h[i + 1]) * (p[i + 1] - p[i]);
    B += 0.5 * dx * Lam * (1 / h[i] + 1 / h[i + 1]);
    E += dx * (x[i] * (2 * p[i] + p[i + 1]) + x[i + 1] * (p[i] + 2 * p[i + 1])) /
         6;
    /* the flux is constant where the film is full; in a cavity the
     * separating gap's Couette flux grows */
    if (cavitating &&
        (ehl_cavity_node(s, p, h, i) || ehl_cavity_node(s, p, h, i + 1)))
      continue;
    Qmin = fmin(Qmin, Q);
    Qmax = fmax(Qmax, Q);
  }
  if (s->opt.problem.farfield) {
    double pL, pR, hs = -face_flux(s, p, h, n - 2) / Lam;
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    ehl_boundary_pressure(s, Lam, c, &pL, &pR, NULL, NULL);
    if (w) {
      /* the inlet's film: with a cavity the outlet's last face carries
       * the Couette flux of the separating gap, not the film's flux */
      double hsL = cavitating ? -face_flux(s, p, h, 0) / Lam : hs;
      far_tails(s, c, hsL, XL, pL, 0, 0, &A, &B, &E, w);
      far_tails(s, c, hs, XR, pR, 1, ehl_right_cavity(s), &A, &B, &E, w);
      gsl_integration_workspace_free(w);
    } else {
      A = B = E = NAN;
    }
  }
  for (size_t i = 1; i + 1 < n; i++) {
    if (h[i] < h[imin])
      imin = i;
    if (p[i] > p[imax])
      imax = i;
  }
  memset(res, 0, sizeof *res);
  ehl_result_problem(s, res);
  res->Lambda = Lam;
  res->c.value = c;
  res->A.value = A;
  res->B.value = B;
  res->E.value = E;
  res->h_min.value = parabola_vertex(x, h, imin, &res->x_h_min.value);
  if (s->graded && s->kernel)
    res->h_min.value = film_minimum(s, p, u[n], imin, &res->x_h_min.value);
  else if (s->graded)
    res->h_min.value = thin_film_minimum(s, p, c, imin, &res->x_h_min.value);
  res->p_max.value = local_extremum(s, p, imax, 1.0, &res->x_p_max.value);
  res->h0.value = h0_at(s, p, u[n]);
  /* the thin film falls monotonically across the contact: no outlet
   * constriction, and its minimum does not converge with n */
  res->outlet_offset.value =
      s->model->outlet_constriction
          ? res->x_h_min.value - s->model->contact_halfwidth
          : NAN;
  res->inlet_width.value = inlet_width(s, p);
  res->x_rupture.value = res->cavitated_length.value = NAN;
  if (cavitating)
    cavity_extent(s, p, h, imin, res);
  res->load_error =
      fabs(load_integral(s, p) + ehl_tail_load(s, Lam) - s->load) / s->load;
  res->flux_error = (Qmax - Qmin) / fmax(fabs(Qmax), fabs(Qmin));
  res->x_min = s->x_min;
  res->x_max = s->x_max;
  res->n = s->iu ? s->nu - 1 : s->graded ? n - 1 : n;
  res->nodes = n;
  res->grid = s->opt.tuning.grid;
  res->dx_min = s->dx;
}
