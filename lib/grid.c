/* grid.c -- node placement, and the exact remap between the nodes and the
 * uniform grid the FFT convolution runs on.
 *
 * EHL_GRID_CLUSTERED keeps a subset of a uniform grid of N intervals,
 * u_k = x_min + k d (d = (x_max - x_min) / N): node k is kept when 2^m(x_k)
 * divides k, m(x) being a spacing level that is 0 in the two edge boundary
 * layers |x -+ 1| <= W and grows by one each time the distance D from them
 * doubles in units of G (m = floor(log2(1 + D / G))), capped in the contact
 * (M_in) and in the far field (M_out).  Spacing is then d 2^m: adjacent
 * cells differ by at most a factor 2, and the grid of N/2 intervals is every
 * other node of the grid of N (m is a function of x alone), so n, n/2, n/4
 * is an exact refinement family for Richardson extrapolation.
 *
 * The layer scale is delta = Lambda^(2/5) thick (inlet width ~0.4 delta,
 * outlet constriction ~0.23 delta off the edge) or Lambda^(1/2) thin, at
 * most 1/2: W = 2 delta, G = delta/2.  Above Lambda = 1/2 the contact is no
 * longer Hertzian and spans the horizontal length Lh = max(1, sqrt|c|):
 * everything within 2 Lh of it keeps the finest spacing (W = 2 Lh + 1,
 * G = Lh / 2) and only the far field is coarsened.
 *
 * In the contact the pressure is Hertzian and smooth, and the spacing there
 * barely changes the answer (measured at Lambda = 1e-4, n = 2^18: c equal
 * to 1e-10 with contact spacing 4 d or 8 d).  What limits it is the
 * preconditioner: once h^3 / (Lambda dx^2) falls below a few, a contact
 * row is ruled by the elastic coupling to the whole contact, which the
 * near-field band of precond.c misses; GMRES then fails on every Newton
 * step (measured at 1e-4: contact spacing 2.4e-4 and 9.8e-4 converge,
 * 3.9e-3 and 1.6e-2 stall, while the dense method converges on all).  Two
 * remedies, chosen by solver.c:
 *   - free_contact: the level keeps growing into the contact (M_in =
 *     M_out), and the preconditioner is the whole Jacobian block (dense
 *     LU), affordable because so few nodes remain (1037 at Lambda = 1e-6,
 *     n = 2^17, against 16999 with the cap);
 *   - otherwise M_in is the largest level whose spacing on the reference
 *     grid (the coarsest of a refinement family, N_ref intervals) is at
 *     most 2 Lambda^(4/5), where the band works.
 * The far-field cap keeps at least 64 cells on the reference grid.  Both
 * caps depend on N_ref, never on N, so the levels of one family share one
 * level function.
 *
 * Because the pressure is piecewise linear on the nodes and every node lies
 * on the uniform grid, linear interpolation to the uniform grid reproduces
 * that pressure exactly, the FFT convolution with the uniform influence
 * coefficients gives its exact deflection at every uniform point, and
 * sampling at the nodes is the exact deflection there: no remap error. */
#include <math.h>
#include <string.h>
#include <stdlib.h>

#include <gsl/gsl_cblas.h>

#include "solver_impl.h"

enum { M_OUT = 10 };

typedef struct {
  double W, G;
  int M_in, M_out;
} cluster_params;

static cluster_params cluster_for(const ehl_grid_spec *g)
{
  cluster_params c;
  double Lambda = g->Lambda, d_ref = (g->x_max - g->x_min) / (double)g->N_ref;
  double delta = fmin(pow(Lambda, g->model->layer_exponent), 0.5);
  double contact = 2 * pow(Lambda, g->model->contact_exponent);
  size_t N_ref = g->N_ref;
  c.W = Lambda < 0.5 ? 2 * delta : 2 * g->Lh + 1;
  c.G = Lambda < 0.5 ? 0.5 * delta : 0.5 * g->Lh;
  c.M_out = 0;
  while (c.M_out < M_OUT && ((size_t)128 << c.M_out) <= N_ref)
    c.M_out++;
  c.M_in = 0; /* the contact cap (free_contact: none) */
  while (c.M_in < c.M_out &&
         (g->free_contact || ldexp(d_ref, c.M_in + 1) <= contact))
    c.M_in++;
  return c;
}

static int level_at(const cluster_params *c, double x)
{
  double ax = fabs(x), D = fabs(ax - 1) - c->W;
  int m, cap = ax < 1 ? c->M_in : c->M_out;
  if (D <= 0)
    return 0;
  m = (int)floor(log2(1 + D / c->G));
  return m < cap ? m : cap;
}

static int trailing_zeros(size_t k)
{
  int z = 0;
  while (k && !(k & 1)) {
    k >>= 1;
    z++;
  }
  return k ? z : 64;
}

size_t ehl_grid_cluster(const ehl_grid_spec *g, size_t *iu)
{
  cluster_params c = cluster_for(g);
  double d = (g->x_max - g->x_min) / (double)g->N;
  size_t count = 0, N = g->N;
  for (size_t k = 0; k <= N; k++) {
    double x = g->x_min + (double)k * d;
    if (k == 0 || k == N || trailing_zeros(k) >= level_at(&c, x)) {
      if (iu)
        iu[count] = k;
      count++;
    }
  }
  return count;
}

/* pu = the piecewise-linear nodal pressure p sampled on the uniform grid */
static void prolong(const ehl_solver *s, const double *p, double *pu)
{
  for (size_t i = 0; i + 1 < s->n; i++) {
    size_t a = s->iu[i], b = s->iu[i + 1];
    double slope = (p[i + 1] - p[i]) / (double)(b - a);
    for (size_t k = a; k < b; k++)
      pu[k] = p[i] + slope * (double)(k - a);
  }
  pu[s->iu[s->n - 1]] = p[s->n - 1];
}

/* The product itself, by the cheapest exact way of the grid */
static void deflection_product(ehl_solver *s, const double *p, double *delta)
{
  if (s->kmat_deflection) {
    cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)s->n, (int)s->n, 1.0,
                s->kmat, (int)s->n, p, 1, 0.0, delta, 1);
    return;
  }
  if (!s->iu) {
    ehl_conv_apply(s->conv, p, delta);
    return;
  }
  prolong(s, p, s->pu);
  ehl_conv_apply(s->conv, s->pu, s->pu);
  for (size_t i = 0; i < s->n; i++)
    delta[i] = s->pu[s->iu[i]];
}

/* A third of the products of a graded level repeat the last one bit for
 * bit (the residual at the point where the preconditioner is set up, the
 * quantities at the converged state, film_guess's film): those are copied
 * (n = 3201: 10 of 33 products, each 2.7 ms, at Lambda = 1e-12).  The
 * input is kept before the product, which may overwrite it. */
void ehl_deflection(ehl_solver *s, const double *p, double *delta)
{
  size_t n = s->n;
  if (s->defl_cached && memcmp(s->defl_in, p, n * sizeof *p) == 0) {
    memcpy(delta, s->defl_out, n * sizeof *delta);
    return;
  }
  if (!s->defl_in) {
    s->defl_in = malloc(2 * n * sizeof *s->defl_in);
    s->defl_out = s->defl_in ? s->defl_in + n : NULL;
  }
  s->defl_cached = 0;
  if (s->defl_in)
    memcpy(s->defl_in, p, n * sizeof *p);
  deflection_product(s, p, delta);
  if (s->defl_in) {
    memcpy(s->defl_out, delta, n * sizeof *delta);
    s->defl_cached = 1;
  }
}

void ehl_deflection_extended(ehl_solver *s, const double *p, double *delta)
{
  if (!s->kmat_deflection) {
    ehl_deflection(s, p, delta);
    return;
  }
  for (size_t i = 0; i < s->n; i++) {
    const double *row = s->kmat + i * s->n;
    long double sum = 0.0L;
    for (size_t j = 0; j < s->n; j++)
      sum += (long double)row[j] * p[j];
    delta[i] = (double)sum;
  }
}

double ehl_kernel_entry(const ehl_solver *s, size_t m, size_t j)
{
  size_t r, a, b, c;
  double sum = 0.0;
  if (!s->iu)
    return s->K[m > j ? m - j : j - m];
  /* sum over the uniform points of node j's hat: K[|r - k|] hat_j(k) */
  r = s->iu[m];
  b = s->iu[j];
  a = j > 0 ? s->iu[j - 1] : b;
  c = j + 1 < s->n ? s->iu[j + 1] : b;
  for (size_t k = a; k <= c; k++) {
    double w = k < b ? (double)(k - a) / (double)(b - a)
               : k > b ? (double)(c - k) / (double)(c - b)
                       : 1.0;
    sum += w * s->K[r > k ? r - k : k - r];
  }
  return sum;
}

void ehl_kernel_matrix(const ehl_solver *s, double *kmat)
{
  size_t n = s->n;
  double *w = s->pu; /* hat weights, at most n_u of them */
  for (size_t j = 0; j < n; j++) {
    size_t b = s->iu[j], a = j > 0 ? s->iu[j - 1] : b;
    size_t c = j + 1 < n ? s->iu[j + 1] : b, len = c - a + 1;
    for (size_t k = a; k <= c; k++)
      w[k - a] = k < b ? (double)(k - a) / (double)(b - a)
                 : k > b ? (double)(c - k) / (double)(c - b)
                         : 1.0;
    for (size_t m = 0; m < n; m++) {
      size_t r = s->iu[m];
      double *out = &kmat[m * n + j];
      if (r >= c) /* K[r - k], k = a..c: backwards from K[r - a] */
        *out = cblas_ddot((int)len, w, 1, s->K + (r - c), -1);
      else if (r <= a) /* K[k - r]: forwards from K[a - r] */
        *out = cblas_ddot((int)len, w, 1, s->K + (a - r), 1);
      else
        *out = ehl_kernel_entry(s, m, j);
    }
  }
}
