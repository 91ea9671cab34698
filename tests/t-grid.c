/* t-grid.c -- the clustered grid (issue 3): its node pattern, the exactness
 * of the remap to the uniform FFT grid (against the closed-form influence of
 * non-uniform hat functions, an O(n^2) sum that shares nothing with the
 * FFT path), agreement with the uniform grid within the error bars, the
 * observed order, the error estimate against a much finer grid, and the
 * near-dry state at Lambda = 1e-4. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver_impl.h"
#include "tap.h"

static ehl_grid_spec spec(double Lambda, size_t N, size_t N_ref)
{
  ehl_grid_spec g;
  memset(&g, 0, sizeof g);
  g.Lambda = Lambda;
  g.Lh = ehl_horizontal_length(EHL_THICK, Lambda);
  g.model = ehl_model_of(EHL_THICK);
  g.x_min = -8 * g.Lh;
  g.x_max = 8 * g.Lh;
  g.N = N;
  g.N_ref = N_ref;
  return g;
}

/* Nodes lie on the uniform grid, neighbouring cells differ by at most a
 * factor 2, and the grid of N/2 intervals is a subset of the grid of N with
 * half as many nodes: one refinement family. */
static void node_pattern(double Lambda)
{
  size_t N = 1 << 14, ref = N / 4;
  ehl_grid_spec gf = spec(Lambda, N, ref), gc = spec(Lambda, N / 2, ref);
  size_t nf = ehl_grid_cluster(&gf, NULL), nc = ehl_grid_cluster(&gc, NULL);
  size_t *f = malloc(nf * sizeof *f), *c = malloc(nc * sizeof *c), j = 0;
  double worst = 1.0;
  int subset = 1;
  ehl_grid_cluster(&gf, f);
  ehl_grid_cluster(&gc, c);
  for (size_t i = 1; i + 1 < nf; i++) {
    double r = (double)(f[i + 1] - f[i]) / (double)(f[i] - f[i - 1]);
    worst = fmax(worst, fmax(r, 1 / r));
  }
  for (size_t i = 0; i < nc; i++) { /* coarse point k is fine point 2k */
    while (j < nf && f[j] < 2 * c[i])
      j++;
    subset &= j < nf && f[j] == 2 * c[i];
  }
  ok(f[0] == 0 && f[nf - 1] == N && worst <= 2.0,
     "Lambda=%g: %zu nodes of %zu intervals, ends kept, neighbouring cells "
     "differ by at most 2x (worst %.2f)", Lambda, nf, N, worst);
  ok(subset && fabs((double)nf / (double)nc - 2) < 0.05,
     "Lambda=%g: the grid of N/2 is a subset of the grid of N, with "
     "%zu = %.3f x %zu nodes (2 within 5%%)", Lambda, nf,
     (double)nf / (double)nc, nc);
  free(f);
  free(c);
}

/* Phi(u) = u^2 ln|u| / 2 - 3 u^2 / 4 and Phi'(u) = u ln|u| - u. */
static double Phi(double u) { return u == 0 ? 0 : u * u * (0.5 * log(fabs(u)) - 0.75); }
static double dPhi(double u) { return u == 0 ? 0 : u * (log(fabs(u)) - 1); }

/* (2/pi) Int ln|x - t| hat_j(t) dt for the hat of node j on nodes X. */
static double hat_influence(const double *X, size_t n, size_t j, double x)
{
  double v = 0.0;
  if (j > 0) { /* rising part on [X_{j-1}, X_j], (t - X_{j-1}) / a */
    double a = X[j] - X[j - 1];
    v += dPhi(X[j] - x) - (Phi(X[j] - x) - Phi(X[j - 1] - x)) / a;
  }
  if (j + 1 < n) { /* falling part on [X_j, X_{j+1}], (X_{j+1} - t) / b */
    double b = X[j + 1] - X[j];
    v += -dPhi(X[j] - x) + (Phi(X[j + 1] - x) - Phi(X[j] - x)) / b;
  }
  return 2 / M_PI * v;
}

/* coarse_contact = 1: max_n = n, so that the solver takes the coarse
 * contact, its kernel matrix and (where cheaper) the deflection as the
 * product with it; that product must agree with the FFT's to round-off. */
static void remap_exact_kind(double Lambda, int coarse_contact)
{
  ehl_options o;
  ehl_solver *s;
  size_t n;
  double worst = 0.0, scale = 0.0;
  unsigned seed = 12345;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_CLUSTERED;
  o.tuning.n = 2048;
  o.problem.x_min = -3;
  o.problem.x_max = 3;
  if (coarse_contact) /* enough points that the product is the cheaper */
    o.driver.max_n = o.tuning.n = 16384;
  if (ehl_solver_create(&o, Lambda, &s) != EHL_SUCCESS) {
    ok(0, "clustered solver for the remap test");
    return;
  }
  n = ehl_solver_size(s);
  double *p = malloc(n * sizeof *p), *d = malloc(n * sizeof *d);
  for (size_t i = 0; i < n; i++) {
    seed = seed * 1103515245u + 12345u;
    p[i] = ((seed >> 8) & 0xffff) / 65536.0 + sqrt(fmax(0, 1 - s->x[i] * s->x[i]));
  }
  /* the end nodes carry the far-field values; their hats reach one uniform
   * spacing past the domain, as on the uniform grid (kernel.h), which the
   * closed form below does not model: zero them */
  p[0] = p[n - 1] = 0.0;
  ehl_deflection(s, p, d);
  for (size_t i = 0; i < n; i++) {
    double ref = 0.0;
    for (size_t j = 0; j < n; j++)
      ref += p[j] * hat_influence(s->x, n, j, s->x[i]);
    worst = fmax(worst, fabs(d[i] - ref));
    scale = fmax(scale, fabs(ref));
  }
  ok(worst <= 1e-10 * scale,
     "Lambda=%g, %zu clustered nodes: %s = closed-form non-uniform hat "
     "influence to %.1e (relative, <= 1e-10)", Lambda, n,
     s->kmat_deflection ? "kernel-matrix deflection"
                        : "FFT deflection through the remap",
     worst / scale);
  if (coarse_contact) {
    double *df = malloc(n * sizeof *df), diff = 0.0;
    int used = s->kmat_deflection;
    s->kmat_deflection = 0; /* the FFT through the remap */
    ehl_deflection(s, p, df);
    for (size_t i = 0; i < n; i++)
      diff = fmax(diff, fabs(d[i] - df[i]));
    ok(used && diff <= 1e3 * DBL_EPSILON * scale,
       "Lambda=%g, %zu nodes, coarse contact: kernel-matrix deflection "
       "(dgemv) = FFT deflection to %.1e (relative, <= 1e3 eps)", Lambda, n,
       diff / scale);
    free(df);
  }
  free(p);
  free(d);
  ehl_solver_free(s);
}

static int compute(double Lambda, ehl_grid grid, size_t n, ehl_result *r)
{
  ehl_options o;
  ehl_options_default(&o);
  o.tuning.grid = grid;
  o.tuning.n = n;
  return ehl_compute(&o, Lambda, 0.0, r);
}

/* The same discrete problem on fewer unknowns: c, A, B agree with the
 * uniform grid's within the two error bars; observed order 2. */
static void agrees_with_uniform(double Lambda, size_t n)
{
  ehl_result u, c;
  int rc = compute(Lambda, EHL_GRID_UNIFORM, n, &u);
  rc |= compute(Lambda, EHL_GRID_CLUSTERED, n, &c);
  ok(rc == EHL_SUCCESS, "Lambda=%g n=%zu: uniform and clustered converge",
     Lambda, n);
  if (rc != EHL_SUCCESS)
    return;
  for (int q = 0; q < 3; q++) {
    const ehl_estimate *a = q == 0 ? &u.c : q == 1 ? &u.A : &u.B;
    const ehl_estimate *b = q == 0 ? &c.c : q == 1 ? &c.A : &c.B;
    ok(fabs(a->value - b->value) <= a->error + b->error,
       "Lambda=%g: %s uniform %.12g +- %.1e, clustered %.12g +- %.1e "
       "(difference %.1e within the sum of the bars)", Lambda,
       q == 0 ? "c" : q == 1 ? "A" : "B", a->value, a->error, b->value,
       b->error, fabs(a->value - b->value));
  }
  ok(c.nodes * 3 < n && c.observed_order > 1.8 && c.observed_order < 2.3,
     "Lambda=%g: clustered %zu nodes (< n/3 = %zu), observed order %.3f in "
     "[1.8, 2.3]", Lambda, c.nodes, n / 3, c.observed_order);
}

/* The error bar of a coarse clustered family covers the value of a grid 8
 * times finer. */
static void estimate_covers(double Lambda, size_t n)
{
  ehl_result coarse, fine;
  int rc = compute(Lambda, EHL_GRID_CLUSTERED, n, &coarse);
  rc |= compute(Lambda, EHL_GRID_CLUSTERED, 8 * n, &fine);
  ok(rc == EHL_SUCCESS && fabs(coarse.c.value - fine.c.value) <=
                              coarse.c.error + fine.c.error &&
         fabs(coarse.B.value - fine.B.value) <= coarse.B.error + fine.B.error,
     "Lambda=%g: n=%zu gives c = %.12g +- %.1e, B = %.10g +- %.1e; n=%zu "
     "gives c = %.12g, B = %.10g: inside the bars", Lambda, n,
     coarse.c.value, coarse.c.error, coarse.B.value, coarse.B.error, 8 * n,
     fine.c.value, fine.B.value);
}

static double c_1e4 = NAN; /* c(1e-4) of near_dry */

static void near_dry(void)
{
  ehl_options o;
  ehl_family *family = NULL;
  ehl_solver *s;
  ehl_result r, r3;
  double hmin = INFINITY;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_CLUSTERED;
  int rc = ehl_family_create(&o, &family);
  rc = rc ? rc : ehl_family_compute(family, 1e-4, 0.0, &r);
  s = (ehl_solver *)ehl_family_finest(family);
  rc |= ehl_compute(&o, 1e-3, 0.0, &r3);
  ok(rc == EHL_SUCCESS && s, "Lambda=1e-4 and 1e-3, clustered, automatic "
     "grid: converge (%zu nodes of n = %zu, %.2f s)", r.nodes, r.n, r.wall_s);
  if (!s) {
    ehl_family_free(family);
    return;
  }
  double *u = ehl_solver_state(s);
  ehl_film(s, u, u[s->n], s->delta, s->h);
  for (size_t i = 0; i < s->n; i++)
    hmin = fmin(hmin, s->h[i]);
  ok(hmin > 0, "Lambda=1e-4: h > 0 at every node (min %.3e)", hmin);
  ok(r.c.error <= 1e-6 * fabs(r.c.value) && r.A.error <= 1e-6 * r.A.value &&
         r.B.error <= 1e-6 * r.B.value,
     "Lambda=1e-4: relative errors of c, A, B %.1e %.1e %.1e <= tol 1e-6",
     r.c.error / r.c.value, r.A.error / r.A.value, r.B.error / r.B.value);
  ok(r.load_error < 1e-12 && r.flux_error < 1e-6,
     "Lambda=1e-4: load balance %.1e < 1e-12, first integral %.1e < 1e-6",
     r.load_error, r.flux_error);
  c_1e4 = r.c.value;
  ok(r3.c.value < r.c.value && r.c.value < 0.5 + M_LN2,
     "c(1e-3) = %.8f < c(1e-4) = %.8f < c_dry = %.8f", r3.c.value, r.c.value,
     0.5 + M_LN2);
  ehl_family_free(family);
}

/* Lambda = 1e-6 on a coarse contact (the dense preconditioner): about a
 * thousand nodes; the error bar of n covers the value of 2n, h > 0, and c
 * lies below c_dry and above c(1e-4) (near_dry's). */
static void coarse_contact(void)
{
  ehl_family *family = NULL;
  ehl_solver *s;
  ehl_result r, r2;
  ehl_options o;
  double hmin = INFINITY;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_CLUSTERED;
  o.tuning.n = 131072;
  int rc = ehl_family_create(&o, &family);
  rc = rc ? rc : ehl_family_compute(family, 1e-6, 0.0, &r);
  s = (ehl_solver *)ehl_family_finest(family);
  rc |= compute(1e-6, EHL_GRID_CLUSTERED, 262144, &r2);
  ok(rc == EHL_SUCCESS && s && s->pc.dense && r.nodes < o.tuning.n / 100,
     "Lambda=1e-6, n=%zu: converges on %zu nodes with the dense "
     "preconditioner (%d Krylov in %d Newton steps, %.2f s)",
     o.tuning.n, r.nodes, r.krylov_iterations, r.newton_iterations, r.wall_s);
  ok(fabs(r.c.value - r2.c.value) <= r.c.error,
     "Lambda=1e-6: c = %.10f +- %.1e covers c = %.10f of n=262144 (%zu "
     "nodes)", r.c.value, r.c.error, r2.c.value, r2.nodes);
  if (s) {
    double *u = ehl_solver_state(s);
    ehl_film(s, u, u[s->n], s->delta, s->h);
    for (size_t i = 0; i < s->n; i++)
      hmin = fmin(hmin, s->h[i]);
  }
  ok(hmin > 0 && r.c.value > c_1e4 && r.c.value < 0.5 + M_LN2,
     "Lambda=1e-6: h > 0 (min %.2e); c(1e-4) = %.8f < c = %.8f < c_dry",
     hmin, c_1e4, r.c.value);
  ehl_family_free(family);
}

static void remap_exact(double Lambda) { remap_exact_kind(Lambda, 0); }

int main(void)
{
  node_pattern(1e-4);
  node_pattern(1e-2);
  node_pattern(100);
  remap_exact(1e-3);
  remap_exact(1e-6);
  remap_exact_kind(1e-6, 1);
  agrees_with_uniform(1e-3, 32768);
  agrees_with_uniform(1e-2, 16384);
  estimate_covers(1e-3, 16384);
  near_dry();
  coarse_contact();
  return tap_done();
}
