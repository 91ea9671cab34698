/* solver.c -- the solver object: create / solve / free, and the KINSOL glue.
 *
 * Jacobian-free Newton-Krylov: KINSOL with SPGMR, right-preconditioned by the
 * banded near-field Jacobian of precond.c, with the exact J*v of reynolds.c
 * (one FFT convolution per product) and a line search that backs off when a
 * trial step makes the film negative (the residual returns > 0 then). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <kinsol/kinsol.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include "jacobian.h"
#include "solver_impl.h"

#define CHECK(cond, status, ...)                                             \
  do {                                                                       \
    if (!(cond)) {                                                           \
      rc = ehl_fail(s, (status), __VA_ARGS__);                               \
      goto fail;                                                             \
    }                                                                        \
  } while (0)

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- KINSOL callbacks ---------------------------------------------------- */

static int kin_func(N_Vector u, N_Vector F, void *data)
{
  if (ehl_budget_spend(data))
    return -1; /* unrecoverable: KINSol returns at once */
  return ehl_residual(data, N_VGetArrayPointer(u), N_VGetArrayPointer(F));
}

static int kin_jtimes(N_Vector v, N_Vector Jv, N_Vector u, sunbooleantype *new_u,
                      void *data)
{
  ehl_solver *s = data;
  if (ehl_budget_spend(s))
    return -1; /* GMRES fails unrecoverably */
  if (*new_u) {
    s->hj_valid = 0;
    *new_u = SUNFALSE;
  }
  ehl_jtimes(s, N_VGetArrayPointer(u), N_VGetArrayPointer(v),
             N_VGetArrayPointer(Jv));
  return 0;
}

static int kin_psetup(N_Vector u, N_Vector uscale, N_Vector fval,
                      N_Vector fscale, void *data)
{
  ehl_solver *s = data;
  (void)uscale;
  (void)fval;
  (void)fscale;
  s->hj_valid = 0;
  return ehl_precond_setup(s, N_VGetArrayPointer(u));
}

static int kin_psolve(N_Vector u, N_Vector uscale, N_Vector fval,
                      N_Vector fscale, N_Vector v, void *data)
{
  (void)uscale;
  (void)fval;
  (void)fscale;
  return ehl_precond_solve(data, N_VGetArrayPointer(u), N_VGetArrayPointer(v));
}

/* KINSOL's last error, for the solver's message */
static void keep_kinsol_error(ehl_solver *s, long code, const char *function,
                              const char *msg)
{
  if (code < 0)
    snprintf(s->errmsg, sizeof s->errmsg, "KINSOL %s: %s", function, msg);
}

#if SUNDIALS_VERSION_MAJOR >= 7
/* SUNDIALS 7 reports every error through the context's handler stack
 * (KINSetErrHandlerFn is gone); ours replaces the default logger's */
static void kin_errhandler(int line, const char *function, const char *file,
                           const char *msg, SUNErrCode error_code, void *data,
                           SUNContext ctx)
{
  (void)line;
  (void)file;
  (void)ctx;
  keep_kinsol_error(data, (long)error_code, function, msg);
}
#else
static void kin_errhandler(int error_code, const char *module,
                           const char *function, char *msg, void *data)
{
  (void)module;
  keep_kinsol_error(data, error_code, function, msg);
}
#endif

/* ---- domain ------------------------------------------------------------- */

/* The horizontal length max(1, sqrt|c|), with c estimated from the
 * large-Lambda laws of doc/model.md sec. 4 (they overestimate |c| below
 * Lambda ~ 10, where the length is 1 anyway). */
double ehl_horizontal_length(ehl_substrate sub, double Lambda)
{
  const ehl_model *m = ehl_model_of(sub);
  return m ? fmax(1.0, sqrt(m->rigid_h0(m, Lambda))) : 1.0;
}

/* With a cavity the rigid film carries the load: h0 = K Lambda / load
 * (thick 0.130 Lambda, thin 0.153 Lambda), 10x the Sommerfeld film's
 * 0.275 Lambda^(2/3) at Lambda = 1e4 */
double ehl_problem_length(const ehl_problem *pb, double Lambda)
{
  const ehl_model *m = ehl_model_of(pb->substrate);
  /* the layer: its own contact scale (below 1) and law of h0 */
  double L = pb->substrate == EHL_LAYER
                 ? fmax(ehl_layer_contact_scale(pb),
                        sqrt(ehl_layer_rigid_h0(pb, Lambda)))
                 : ehl_horizontal_length(pb->substrate, Lambda);
  if (m && pb->cavitation == EHL_CAVITATION_REYNOLDS)
    L = fmax(L, sqrt(EHL_REYNOLDS_K * Lambda / m->load));
  return L;
}

double ehl_domain_halfwidth(const ehl_options *o, double Lambda)
{
  /* The far-field tails carry O(Lambda) corrections, so a small Lambda
   * needs a smaller domain.  Measured (c, relative change on doubling the
   * domain at equal spacing): 4e-9 from 8 L at Lambda = 0.01; 1.1e-6 from
   * 16 L at Lambda = 1 and 7e-6 at Lambda = 100, falling like X^-4.6.  A at
   * Lambda = 1e-4 changes by 3.8e-6 from 4 L to 8 L (thick), so 8 L stays.
   * The thin coating tolerates smaller domains at small Lambda: A changes by
   * at most 6.7e-8 from 2 L below 1e-5 and 5.1e-8 from 4 L below 0.01. */
  int thin = o->problem.substrate == EHL_THIN;
  /* The graded grid's tails cost a few nodes per decade of distance, so
   * its default domain is 4x (thin: 8x to 16x) longer and the truncation
   * falls below its bars: at Lambda = 1e-4 (thick, n = 3200) E moves by
   * 1.8e-9 (60x its bar) from 8 L to 32 L and by 3e-14 from 32 L to
   * 128 L; at 10, c moves by 9.6e-7 from 32 L to 128 L and by 5.8e-9
   * beyond; the thin coating's E at 3.16e-6 by 4.8e-5 relative from 2 L to
   * 8 L, and by 1e-11 beyond. */
  /* A layer's far film is x^2 - c only beyond a few D (its kernel's
   * reach, layer.h): its domain reaches 8 D at least; and its length
   * (below 1 where its contact is narrow: it grades the nodes) is taken
   * at least 1 for the tails, as the others' (D = 1e-3, Lambda = 0.01:
   * 16 alpha = 1.6 left a truncation of 4.7e-6, 16 none to tol) */
  if (o->tuning.grid == EHL_GRID_GRADED && o->problem.domain_factor == 0) {
    double L = ehl_problem_length(&o->problem, Lambda);
    if (o->problem.substrate == EHL_LAYER)
      return fmax((Lambda < 0.5 ? 16 : 128) * fmax(1.0, L),
                  8 * o->problem.thickness);
    /* A cavitated outlet leaves the inlet's far field alone, and with no
     * suction tail to cancel it the thick truncation grows like Lambda:
     * c moved by 1.6e-6, 4.3e-6 and 6.1e-6 from 16 L to 64 L at Lambda =
     * 0.1, 0.3 and 0.45 (2.2e-7 at 0.01), and by 1.6e-8 from 64 L to 256 L
     * at 0.1 */
    if (o->problem.cavitation == EHL_CAVITATION_REYNOLDS &&
        o->problem.substrate == EHL_THICK && Lambda >= 0.01 && Lambda < 0.5)
      return 64 * L;
    return (Lambda < 0.5 ? 16 : 128) * L;
  }
  double f = o->problem.domain_factor > 0 ? o->problem.domain_factor
             : thin && Lambda < 1e-5      ? 2
             : thin && Lambda < 0.01      ? 4
             : Lambda < 0.05              ? 8
             : Lambda < 0.5               ? 16
                                          : 32;
  if (o->problem.substrate == EHL_LAYER) /* as on the graded grid */
    return fmax(f * fmax(1.0, ehl_problem_length(&o->problem, Lambda)),
                8 * o->problem.thickness);
  return f * ehl_problem_length(&o->problem, Lambda);
}

long ehl_work_limit(const ehl_options *o)
{
  return o->tuning.max_convolutions > 0 ? o->tuning.max_convolutions
                                        : EHL_DEFAULT_MAX_CONVOLUTIONS;
}

/* The layer: its thickness and Poisson ratio in range (any grid; the
 * graded one places its nodes by the layer's own contact and edge layers,
 * and its tails reach 8 D at a few dozen nodes, where a uniform grid pays
 * for all of them). */
static int layer_valid(const ehl_options *o)
{
  const ehl_problem *p = &o->problem;
  return p->thickness > 0 &&
         p->thickness <= 1e4 && p->poisson >= 0 && p->poisson <= 0.5 &&
         (p->base == EHL_BASE_BONDED || p->base == EHL_BASE_SLIP);
}

static int options_valid(const ehl_options *o)
{
  return (o->problem.substrate == EHL_THICK ||
          o->problem.substrate == EHL_THIN ||
          (o->problem.substrate == EHL_LAYER && layer_valid(o))) &&
         (o->problem.cavitation == EHL_CAVITATION_NONE ||
          o->problem.cavitation == EHL_CAVITATION_REYNOLDS) &&
         o->problem.cavity_pressure >= 0 &&
         o->problem.cavity_pressure <= EHL_CAVITY_PRESSURE_MAX &&
         (o->problem.cavitation == EHL_CAVITATION_REYNOLDS ||
          o->problem.cavity_pressure == 0) &&
         /* the grid whose cavitating solve is verified (doc/model.md 8) */
         (o->problem.cavitation == EHL_CAVITATION_NONE ||
          o->tuning.grid == EHL_GRID_GRADED) &&
         o->tuning.n >= 16 && o->tuning.n <= ((size_t)1 << 26) &&
         isfinite(o->problem.x_min) && isfinite(o->problem.x_max) &&
         (o->problem.domain_factor == 0 || o->problem.domain_factor >= 2) &&
         o->problem.domain_factor <= 1e3 && o->tuning.rtol > 0 &&
         o->tuning.rtol < 1 && o->tuning.max_newton > 0 &&
         o->tuning.max_newton <= 10000 && o->tuning.krylov_dim > 0 &&
         o->tuning.krylov_dim <= 1000 && o->tuning.precond_band >= -1 &&
         o->tuning.precond_band <= 1000 && o->tuning.precond_coarse >= -1 &&
         o->tuning.precond_coarse <= 1024 && o->tuning.max_convolutions >= 0 &&
         (o->tuning.precond_hodlr == 0 || o->tuning.precond_hodlr == 1) &&
         (o->tuning.method == EHL_NEWTON_KRYLOV ||
          o->tuning.method == EHL_DENSE) &&
         (o->tuning.grid == EHL_GRID_UNIFORM ||
          o->tuning.grid == EHL_GRID_CLUSTERED ||
          o->tuning.grid == EHL_GRID_GRADED) &&
         (o->tuning.scheme == EHL_UPWIND2 || o->tuning.scheme == EHL_CENTRAL ||
          o->tuning.scheme == EHL_UPWIND1 || o->tuning.scheme == EHL_MIDPOINT ||
          o->tuning.scheme == EHL_SCHEME_AUTO);
}

/* ---- create / free ------------------------------------------------------ */

/* Above this many nodes the dense preconditioner's LU (2/3 n^3 flops, two
 * n x n matrices) costs more than the band's extra Krylov iterations. */
#define DENSE_PC_NODES 5000
/* ... and only where the coarse contact saves nodes: with hardly more nodes
 * the capped grid is just as small, and its band preconditioner costs far
 * less than the LU (measured at fixed n, equal errors: Lambda = 1e-2,
 * n = 16384, 2849 nodes either way, 0.17 s against 1.5 s; 1e-3, n = 32768,
 * 3091 capped against 2655 nodes, 0.25 s against 1.4 s).  Where the cap
 * costs more nodes the band on the capped grid stalls or fails (1e-5,
 * n = 2^17: 8.2x the nodes, no convergence; 1e-6, n = 2^18: 17.6x, 11.9 s
 * against 1.5 s), and a grid made for a Lambda is often continued to
 * smaller ones, where the band stalls first. */
#define FREE_CONTACT_SAVING 1.25
/* Graded grids up to this many nodes retry a failed KINSOL solve with the
 * film-limited dense Newton of dense.c (one LU of n + 1 unknowns per
 * step: 0.3 s at 3201). */
#define DENSE_FALLBACK_NODES 3201
/* Newton steps one dense LU serves on grids of at least
 * DENSE_PC_REUSE_NODES nodes (KINSOL's default; a fresh one after a failed
 * linear solve).  The LU is 2/3 n^3 flops against n^2 per use: Lambda =
 * 1e-6 at the default tol, 7.5 s -> 4.7 s; 1e-8, 2.4 s -> 2.0 s.  On small
 * grids the stale LU only adds Newton steps (t-reynolds, a few hundred
 * nodes: 32 -> 47), and on the graded grid's coarse continuations (201
 * nodes, Lambda = 0.1 to 1e-12) a stale LU made a step fail.  From 500
 * nodes (the graded levels of 801 and the truncation pair's) a level
 * renewed the LU (802 unknowns: 10 to 16 ms on one thread) 4 to 6 times,
 * reused it is once, for a few Krylov iterations more: CPU time, min of 4
 * side by side, Lambda = 1e-4 0.26 -> 0.22 s, 1e-10 0.66 -> 0.59 s, 1e-12
 * 2.04 -> 1.88 s (1e-8 equal; 1000 nodes before).  The band's setup is
 * cheap enough to renew every step: reusing it made cold continuations
 * slower (n = 65536: 1.6 s -> 13 s). */
#define DENSE_PC_REUSE 10
#define DENSE_PC_REUSE_NODES 500
/* Coarse hats of the two-level preconditioner (coarse.c) on the uniform
 * grid.  Warm 5% step at Lambda = 1e-2, n = 2^18: 84 Krylov iterations
 * with the band alone, 22 with 32 hats, 14 with 64, 8 to 12 with 128 (whose
 * setup, O(m n), then costs more than the iterations it saves). */
#define COARSE_HATS 64

/* GMRES's Gram-Schmidt dot products with four partial sums.
 * N_VDotProd_Serial's single sum is latency bound: 0.64 ns per element
 * against 0.18 here at n = 4096 and 0.40 at 2^18 (perf: it was a third of
 * a warm solve).  OpenBLAS's ddot is as fast on one thread (0.15, 0.32),
 * but it runs on its own threads above 10^4 elements, which stalls the
 * sweep's threads (16 Lambda at n = 16384: 1.44 s on 2 threads against
 * 1.40 s on one) and makes the last digits depend on OPENBLAS_NUM_THREADS;
 * this loop does neither. */
static sunrealtype dot4(N_Vector x, N_Vector y)
{
  const double *a = N_VGetArrayPointer(x), *b = N_VGetArrayPointer(y);
  size_t n = (size_t)N_VGetLength_Serial(x), i = 0;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; i++)
    s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

int ehl_solver_create(const ehl_options *opts, double Lambda_hint,
                      ehl_solver **out)
{
  return ehl_solver_create_on(opts, Lambda_hint, NULL, 0, out);
}

/* The grid kind and size: s->n nodes (graded: n intervals of the smooth
 * map; clustered: nodes of a uniform grid, with a coarse contact where
 * the dense preconditioner pays; uniform: n points), and whether the
 * whole Jacobian preconditions. */
static int choose_grid(ehl_solver *s, double Lambda_hint, int *dense_pc_out)
{
  const ehl_options o = s->opt;
  int rc = EHL_SUCCESS, kernel = s->kernel, dense_pc = 0;
  size_t n;
  if (o.tuning.grid == EHL_GRID_GRADED) {
    /* n intervals, n + 1 nodes of the smooth map of graded.c; the
     * deflection is the dense product with the exact hat coefficients */
    s->graded = 1;
    s->n = s->nu = o.tuning.n + 1;
    s->dx = 0.0; /* set below: the finest spacing */
    dense_pc = kernel;
  } else if (o.tuning.grid == EHL_GRID_CLUSTERED) {
    /* nodes on a uniform grid of n intervals (grid.c) */
    s->nu = o.tuning.n + 1;
    s->dx = (s->x_max - s->x_min) / (double)o.tuning.n;
    ehl_grid_spec g = {Lambda_hint,
                       ehl_problem_length(&o.problem, Lambda_hint),
                       s->model,
                       s->x_min,
                       s->x_max,
                       o.tuning.n,
                       s->grid_ref_n ? s->grid_ref_n : o.tuning.n / 4,
                       0,
                       0,
                       0,
                       0,
                       0.0,
                       0,
                       0,
                       0.0};
    if (kernel && o.tuning.precond_band >= 0 && Lambda_hint < 0.5) {
      /* A coarse contact, with the whole Jacobian as preconditioner, when
       * even the finest grid these options allow (max_n, or n) keeps at
       * most DENSE_PC_NODES nodes so, and saves nodes on it: every grid of
       * a refinement family then makes the same choice, and the LU stays
       * affordable. */
      ehl_grid_spec f = g, capped;
      size_t n_free;
      f.free_contact = 1;
      f.N = o.tuning.n > o.driver.max_n ? o.tuning.n : o.driver.max_n;
      capped = f;
      capped.free_contact = 0;
      n_free = ehl_grid_cluster(&f, NULL);
      if (n_free <= DENSE_PC_NODES &&
          (double)ehl_grid_cluster(&capped, NULL) >=
              FREE_CONTACT_SAVING * (double)n_free)
        g.free_contact = dense_pc = 1;
    }
    n = s->n = ehl_grid_cluster(&g, NULL);
    s->iu = malloc(n * sizeof(size_t));
    s->pu = malloc(s->nu * sizeof(double));
    CHECK(s->iu && s->pu, EHL_ENOMEM, "cannot allocate a %zu-point grid",
          s->nu);
    ehl_grid_cluster(&g, s->iu);
  } else {
    n = s->n = s->nu = o.tuning.n;
    s->dx = (s->x_max - s->x_min) / (double)(n - 1);
  }

  *dense_pc_out = dense_pc;
  return EHL_SUCCESS;
fail:
  return rc;
}

/* The nodes x, their spacings and cell widths, the load weights and the
 * far tails' shape (nodes: a graded domain's extension, budget.c). */
static int place_nodes(ehl_solver *s, double Lambda_hint, const ehl_grid_spec *nodes)
{
  const ehl_options o = s->opt;
  int rc = EHL_SUCCESS, kernel = s->kernel;
  size_t n = s->n;
  s->x = malloc(n * sizeof(double));
  s->x2 = malloc(n * sizeof(double));
  s->tail_shape = malloc(n * sizeof(double));
  s->delta = malloc(n * sizeof(double));
  s->h = malloc(n * sizeof(double));
  s->deltaj = malloc(n * sizeof(double));
  s->hj = malloc(n * sizeof(double));
  s->dh = malloc(n * sizeof(double));
  s->dtmp = malloc(n * sizeof(double));
  s->dxf = malloc(n * sizeof(double));
  s->wcell = malloc(n * sizeof(double));
  CHECK(s->x && s->x2 && s->tail_shape && s->delta && s->h && s->deltaj &&
            s->hj && s->dh && s->dtmp && s->dxf && s->wcell,
        EHL_ENOMEM, "cannot allocate %zu-point grid", n);
  if (s->graded) {
    ehl_grid_spec g = {Lambda_hint,
                       ehl_problem_length(&o.problem, Lambda_hint),
                       s->model,
                       s->x_min,
                       s->x_max,
                       o.tuning.n,
                       o.tuning.n,
                       0,
                       0,
                       0,
                       0,
                       0.0,
                       0,
                       0,
                       0.0};
    if (nodes) { /* a domain's extension (budget.c): its ends and pin are
                    the map's */
      g = *nodes;
      s->pin = g.pin;
      s->pin_N = g.pin_N;
      s->pin2_set = g.pin2_set;
      s->pin2 = g.pin2;
    } else {
      g.pin = s->pin;
      g.pin_N = s->pin_N;
      g.pin2_set = s->pin2_set;
      g.pin2 = s->pin2;
    }
    CHECK(ehl_graded_intervals(&g) == o.tuning.n, EHL_EINVAL,
          "graded nodes for %zu intervals, not %zu", ehl_graded_intervals(&g),
          o.tuning.n);
    rc = ehl_grid_graded(&g, s->x);
    CHECK(rc == EHL_SUCCESS, rc, "cannot place %zu graded nodes", n);
    s->x_min = s->x[0];
    s->x_max = s->x[n - 1];
  } else {
    for (size_t i = 0; i < n; i++)
      s->x[i] = s->x_min + (double)(s->iu ? s->iu[i] : i) * s->dx;
    s->x[n - 1] = s->x_max;
  }
  for (size_t i = 0; i < n; i++) {
    s->x2[i] = s->x[i] * s->x[i];
    /* the uniform grid keeps dx itself: no rounding of differences */
    s->dxf[i] = i + 1 >= n                ? 0.0
                : s->iu || s->graded ? s->x[i + 1] - s->x[i]
                                     : s->dx;
  }
  if (s->graded) {
    s->dx = INFINITY;
    for (size_t i = 0; i + 1 < n; i++)
      s->dx = fmin(s->dx, s->dxf[i]);
  }
  for (size_t i = 0; i < n; i++)
    s->wcell[i] = 0.5 * ((i > 0 ? s->dxf[i - 1] : 0.0) + s->dxf[i]);
  s->wload = s->wcell;
  if (s->graded && !kernel && (n - 1) % 2 == 0) {
    /* The thin coating's c is the load balance of a parabolic contact
     * pressure, 1 - c ~ Lambda^(1/2): the trapezoid rule's dx^2 p''/12
     * over the contact is larger than that near dry (Lambda = 1e-12,
     * n = 1600: c = 1.00002, a film below zero), Simpson's rule on pairs of
     * intervals (exact for quadratics on uneven pairs) is dx^4 */
    s->wload = malloc(n * sizeof(double));
    CHECK(s->wload, EHL_ENOMEM, "cannot allocate %zu-point grid", n);
    for (size_t i = 0; i < n; i++)
      s->wload[i] = 0.0;
    for (size_t i = 0; i + 2 < n; i += 2) {
      double h0 = s->dxf[i], h1 = s->dxf[i + 1], H = h0 + h1;
      s->wload[i] += H / 6 * (2 - h1 / h0);
      s->wload[i + 1] += H * H * H / (6 * h0 * h1);
      s->wload[i + 2] += H / 6 * (2 - h0 / h1);
    }
  }
  if (!s->iu && !s->graded)
    for (size_t i = 1; i + 1 < n; i++)
      s->wcell[i] = s->dx;
  /* the tails' deflection is the half-space's log kernel (far_log = 1); a
   * layer's kernel has died out a few D from the tails (its domain
   * reaches 8 D), and a coating's is local: nothing reaches the nodes.
   * The layer used to take the log's, which a cavitated outlet leaves
   * uncancelled: c off by 3.5e-5 at D = 1, Lambda = 1 (X = 128) */
  if (s->model->far_log != 0)
    ehl_tail_shape(n, s->x, s->x_min, s->x_max, !ehl_right_cavity(s),
                   s->tail_shape);
  else
    memset(s->tail_shape, 0, n * sizeof *s->tail_shape);

  return EHL_SUCCESS;
fail:
  return rc;
}

/* The deflection's operator (FFT plan, or the dense kernel matrix) and
 * the preconditioner's storage and coarse correction. */
static int plan_deflection(ehl_solver *s, double Lambda_hint, int dense_pc)
{
  const ehl_options o = s->opt;
  int rc = EHL_SUCCESS, kernel = s->kernel;
  size_t n = s->n;
  if (kernel && !s->graded) {
    rc = ehl_conv_create_with(s->nu, s->dx, o.tuning.fftw_flags,
                              s->model->influence, s->model_data, &s->conv);
    CHECK(rc == EHL_SUCCESS, rc, "FFT plan for n = %zu failed", s->nu);
    s->K = ehl_conv_coefficients(s->conv);
  }
  if (dense_pc) {
    /* every K(m, j), each a sum over node j's hat on the uniform grid
     * (2 n n_u operations in all, once per grid): the dense
     * preconditioner's kernel, and the deflection itself where the n x n
     * product is cheaper than the FFT (n^2 <= 2 n_u log2 n_u) */
    s->kmat = ehl_big_alloc(n * n * sizeof(double));
    CHECK(s->kmat, EHL_ENOMEM, "cannot allocate the %zu x %zu kernel", n, n);
    if (s->graded) {
      rc = s->model->hat_matrix(s->model_data, n, s->x, s->kmat);
      CHECK(rc == EHL_SUCCESS, rc, "cannot allocate the kernel's work");
      s->kmat_deflection = 1;
    } else {
      ehl_kernel_matrix(s, s->kmat);
      s->kmat_deflection = (double)n * (double)n <=
                           2.0 * (double)s->nu * log2((double)s->nu);
    }
  }
  rc = ehl_precond_alloc(&s->pc, n,
                         o.tuning.precond_band < 0 ? 0 : o.tuning.precond_band,
                         kernel, dense_pc);
  CHECK(rc == EHL_SUCCESS, rc, "cannot allocate the preconditioner");
  if (kernel && !dense_pc && o.tuning.precond_band >= 0 &&
      o.tuning.precond_coarse != 0 && !(o.tuning.precond_coarse < 0 && s->iu)) {
    /* the hats span the contact and a quarter beyond (coarse.c) */
    double X = 1.25 * ehl_problem_length(&o.problem, Lambda_hint);
    rc = ehl_coarse_plan(s, -X, X,
                         o.tuning.precond_coarse < 0 ? COARSE_HATS
                                                     : o.tuning.precond_coarse);
    CHECK(rc == EHL_SUCCESS, rc, "cannot allocate the coarse correction");
  }

  return EHL_SUCCESS;
fail:
  return rc;
}

/* The SUNDIALS context, the state vectors, KINSOL with GMRES and our
 * J*v and preconditioner. */
static int plan_kinsol(ehl_solver *s, int dense_pc)
{
  const ehl_options o = s->opt;
  int rc = EHL_SUCCESS, kernel = s->kernel, retval;
  size_t n = s->n;
#if SUNDIALS_VERSION_MAJOR >= 7
  retval = SUNContext_Create(SUN_COMM_NULL, &s->ctx);
#else
  retval = SUNContext_Create(NULL, &s->ctx);
#endif
  CHECK(retval == 0, EHL_EEXTERNAL, "SUNContext_Create failed");
  s->u = N_VNew_Serial((sunindextype)(n + 1), s->ctx);
  if (s->u)
    s->u->ops->nvdotprod = dot4; /* KINSOL and GMRES clone s->u */
  s->uscale = N_VNew_Serial((sunindextype)(n + 1), s->ctx);
  s->fscale = N_VNew_Serial((sunindextype)(n + 1), s->ctx);
  s->usave = N_VNew_Serial((sunindextype)(n + 1), s->ctx);
  s->uprev = N_VNew_Serial((sunindextype)(n + 1), s->ctx);
  CHECK(s->u && s->uscale && s->fscale && s->usave && s->uprev, EHL_ENOMEM,
        "cannot allocate KINSOL vectors");
  N_VConst(0.0, s->u);
  s->kmem = KINCreate(s->ctx);
  CHECK(s->kmem, EHL_EEXTERNAL, "KINCreate failed");
  retval = KINInit(s->kmem, kin_func, s->u);
  retval |= KINSetUserData(s->kmem, s);
#if SUNDIALS_VERSION_MAJOR >= 7
  retval |= SUNContext_ClearErrHandlers(s->ctx);
  retval |= SUNContext_PushErrHandler(s->ctx, kin_errhandler, s);
#else
  retval |= KINSetErrHandlerFn(s->kmem, kin_errhandler, s);
#endif
  s->ls = SUNLinSol_SPGMR(s->u,
                          o.tuning.precond_band >= 0 || !kernel ? SUN_PREC_RIGHT
                                                                : SUN_PREC_NONE,
                          o.tuning.krylov_dim, s->ctx);
  CHECK(s->ls, EHL_EEXTERNAL, "SUNLinSol_SPGMR failed");
  retval |= KINSetLinearSolver(s->kmem, s->ls, NULL);
  if (o.tuning.exact_jv)
    retval |= KINSetJacTimesVecFn(s->kmem, kin_jtimes);
  if (o.tuning.precond_band >= 0 || !kernel)
    retval |= KINSetPreconditioner(s->kmem, kin_psetup, kin_psolve);
  s->pc_reuse = dense_pc && n >= DENSE_PC_REUSE_NODES ? DENSE_PC_REUSE : 1;
  retval |= KINSetMaxSetupCalls(s->kmem, s->pc_reuse);
  retval |= KINSetNumMaxIters(s->kmem, o.tuning.max_newton);
  retval |= KINSetScaledStepTol(s->kmem, 1e-15);
  retval |= KINSetMaxNewtonStep(s->kmem, 1e6 * (double)n);
  CHECK(retval == 0, EHL_EEXTERNAL, "KINSOL configuration failed");
  return EHL_SUCCESS;
fail:
  return rc;
}

static int solver_create(const ehl_options *opts, double Lambda_hint,
                         const ehl_grid_spec *nodes, size_t grid_ref_n,
                         double pin, size_t pin_N, int pin2_set, double pin2,
                         ehl_solver **out);

int ehl_solver_create_on(const ehl_options *opts, double Lambda_hint,
                         const ehl_grid_spec *nodes, size_t grid_ref_n,
                         ehl_solver **out)
{
  return solver_create(opts, Lambda_hint, nodes, grid_ref_n, 0.0, 0, 0, 0.0,
                       out);
}

int ehl_solver_create_pinned(const ehl_options *opts, double Lambda_hint,
                             size_t grid_ref_n, double pin, size_t pin_N,
                             ehl_solver **out)
{
  return solver_create(opts, Lambda_hint, NULL, grid_ref_n, pin, pin_N, 0, 0.0,
                       out);
}

int ehl_solver_create_pinned2(const ehl_options *opts, double Lambda_hint,
                              size_t grid_ref_n, double pin, double pin2,
                              size_t pin_N, ehl_solver **out)
{
  if (!(pin2 > pin))
    return EHL_EINVAL;
  return solver_create(opts, Lambda_hint, NULL, grid_ref_n, pin, pin_N, 1,
                       pin2, out);
}

int ehl_solver_has_node(const ehl_solver *s, double x)
{
  for (size_t i = 0; s && i < s->n; i++)
    if (fabs(s->x[i] - x) <= 1e-12 * fmax(1.0, fabs(x)))
      return 1;
  return 0;
}

static int solver_create(const ehl_options *opts, double Lambda_hint,
                         const ehl_grid_spec *nodes, size_t grid_ref_n,
                         double pin, size_t pin_N, int pin2_set, double pin2,
                         ehl_solver **out)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc = EHL_SUCCESS, dense_pc = 0;

  if (!out)
    return EHL_EINVAL;
  *out = NULL;
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  if (o.tuning.n == 0)
    o.tuning.n = 4096;
  if (!options_valid(&o) || !ehl_inputs_valid(Lambda_hint, 0.0))
    return EHL_EINVAL;
  if ((o.problem.x_min != 0 || o.problem.x_max != 0) &&
      !(o.problem.x_min < -1 && o.problem.x_max > 1 &&
        isfinite(o.problem.x_max - o.problem.x_min) &&
        o.problem.x_max - o.problem.x_min < 1e6))
    return EHL_EINVAL; /* contain the contact, with a representable width */
  if (o.tuning.grid == EHL_GRID_GRADED &&
      ehl_model_of(o.problem.substrate)->nonlocal &&
      o.tuning.n > EHL_GRADED_MAX_N)
    return EHL_EINVAL; /* a dense n x n kernel */

  if (o.tuning.scheme == EHL_SCHEME_AUTO)
    o.tuning.scheme =
        o.tuning.grid == EHL_GRID_GRADED ? EHL_MIDPOINT : EHL_UPWIND2;
  s = calloc(1, sizeof *s);
  if (!s)
    return EHL_ENOMEM;
  s->opt = o;
  s->grid_ref_n = grid_ref_n;
  if (o.tuning.grid == EHL_GRID_GRADED) {
    s->pin = pin;
    s->pin_N = pin_N;
    s->pin2_set = pin2_set;
    s->pin2 = pin2;
  }
  s->model = ehl_model_of(o.problem.substrate);
  if (s->model->create &&
      (rc = s->model->create(&o, &s->model_data)) != EHL_SUCCESS) {
    free(s);
    return rc;
  }
  if (s->model->instance) /* the constants of its own parameters */
    s->model = s->model->instance(s->model_data);
  s->kernel = s->model->nonlocal;
  s->load = s->model->load;
  if (o.problem.x_min == 0 && o.problem.x_max == 0) {
    double X = ehl_domain_halfwidth(&o, Lambda_hint);
    s->x_min = -X;
    s->x_max = X;
  } else {
    s->x_min = o.problem.x_min;
    s->x_max = o.problem.x_max;
  }
  s->Lambda = s->grid_Lambda = Lambda_hint;
  if ((rc = choose_grid(s, Lambda_hint, &dense_pc)) != EHL_SUCCESS ||
      (rc = place_nodes(s, Lambda_hint, nodes)) != EHL_SUCCESS ||
      (rc = plan_deflection(s, Lambda_hint, dense_pc)) != EHL_SUCCESS ||
      (rc = ehl_film_reference(s)) != EHL_SUCCESS ||
      (rc = plan_kinsol(s, dense_pc)) != EHL_SUCCESS)
    goto fail;
  *out = s;
  return EHL_SUCCESS;
fail:
  ehl_solver_free(s);
  return rc;
}

void ehl_solver_free(ehl_solver *s)
{
  if (!s)
    return;
  if (s->kmem)
    KINFree(&s->kmem);
  if (s->ls)
    SUNLinSolFree(s->ls);
  if (s->u)
    N_VDestroy(s->u);
  if (s->uscale)
    N_VDestroy(s->uscale);
  if (s->fscale)
    N_VDestroy(s->fscale);
  if (s->usave)
    N_VDestroy(s->usave);
  if (s->uprev)
    N_VDestroy(s->uprev);
  if (s->ctx)
    SUNContext_Free(&s->ctx);
  ehl_conv_free(s->conv);
  free(s->kmat);
  ehl_precond_free(&s->pc);
  ehl_coarse_free(&s->coarse);
  free(s->x);
  free(s->x2);
  free(s->defl_in);
  free(s->tail_shape);
  free(s->p_ref); /* with defl_ref, gap_ref and q */
  if (s->model && s->model->destroy)
    s->model->destroy(s->model_data);
  free(s->delta);
  free(s->h);
  free(s->deltaj);
  free(s->hj);
  free(s->cav_row);
  free(s->cav_d);
  free(s->dh);
  free(s->dtmp);
  free(s->iu);
  free(s->pu);
  free(s->dxf);
  if (s->wload != s->wcell)
    free(s->wload);
  free(s->wcell);
  free(s->source);
  free(s);
}

/* ---- solve -------------------------------------------------------------- */


/* KINSOL's scaling: each flux row by the size of its flux terms at the
 * starting point, so that ||fscale F||_inf is a relative flux imbalance. */
/* KINSOL stops at FNORM_SHARE rtol in its own scaled norm (its scales are
 * taken at the start of the call, so it differs from ours a little; our
 * test follows, and a call that misses it runs again).  0.1 made the
 * finest grids (n = 2^20, whose round-off leaves 1.7e-11) crawl for 20
 * Newton steps just above it. */
#define FNORM_SHARE 0.5

static int set_scaling(ehl_solver *s)
{
  size_t n = s->n;
  double *u = N_VGetArrayPointer(s->u), *fs = N_VGetArrayPointer(s->fscale);
  double *us = N_VGetArrayPointer(s->uscale), pmax = 1e-3, prev = 0.0;
  const double *h = s->h;
  ehl_film(s, u, u[n], s->delta, s->h);
  for (size_t i = 0; i < n; i++) {
    if (!(h[i] > 0))
      return 1;
    pmax = fmax(pmax, fabs(u[i]));
  }
  for (size_t i = 0; i + 1 < n; i++) {
    double pois, cou, mag;
    ehl_face_terms(s, u, h, i, &pois, &cou);
    mag = fabs(pois) + fabs(cou);
    if (i >= 1)
      fs[i] = s->Lambda * s->wcell[i] / (mag + prev);
    prev = mag;
  }
  fs[0] = fs[n - 1] = 1.0 / pmax;
  fs[n] = 1.0;
  for (size_t i = 0; i < n; i++)
    us[i] = 1.0 / pmax;
  us[n] = 1.0 / fmax(1.0, fabs(ehl_state_c(s, u)));
  return 0;
}

/* The stopping test on the state of s: every row within rtol plus its own
 * round-off level (ehl_residual_excess); *resid is the plain relative
 * residual, *target what the deciding row was allowed. */
static int state_converged(ehl_solver *s, double *resid, double *target)
{
  const double *u = N_VGetArrayPointer(s->u);
  double excess;
  *resid = ehl_relative_residual(s, u);
  if (!isfinite(*resid)) {
    *target = s->opt.tuning.rtol;
    return 0;
  }
  excess = ehl_stopping_excess(s, u);
  *target = s->opt.tuning.rtol + (*resid - excess);
  return excess <= s->opt.tuning.rtol;
}

/* Newton counts and residuals of one solve_at() */
typedef struct {
  long nni, nli;
  double resid, target;
  int flag, dense_rc;
} attempt_log;

/* KINSOL from the state in s->u, up to three times with a smaller share of
 * the round-off floor, and once more from the start in a cautious mode if
 * a crude step went astray; 1 if the state converged. */
static int kinsol_attempts(ehl_solver *s, double Lambda, attempt_log *g)
{
  int cautious = 0, ok = 0;
  for (int attempt = 0; attempt < 3; attempt++) {
    long it = 0, li = 0;
    /* KINSOL's test takes the largest row's round-off level for every
     * row; when it passes and a row with a smaller level does not
     * (Lambda = 1e-12, n = 593: 1.32e-8 against 1.30e-8), the next
     * attempt allows a tenth of it */
    double floor_share = attempt == 0 ? 1.0 : attempt == 1 ? 0.1 : 0.01;
    if (set_scaling(s)) {
      g->flag = KIN_FIRST_SYSFUNC_ERR;
      break;
    }
    /* KINSOL's own target includes the round-off level too: near dry
     * Newton reaches it in 3 or 4 steps, and below it KINSOL only
     * crawled with line-search cuts (Lambda = 1e-8, n = 1601: 11 steps
     * for 4 useful ones) */
    KINSetFuncNormTol(
        s->kmem,
        FNORM_SHARE * s->opt.tuning.rtol +
            floor_share * fmin(ehl_residual_floor(s, N_VGetArrayPointer(s->u)),
                               EHL_ROUNDOFF_MAX));
    g->flag = KINSol(s->kmem, s->u, KIN_LINESEARCH, s->uscale, s->fscale);
    KINGetNumNonlinSolvIters(s->kmem, &it);
    KINGetNumLinIters(s->kmem, &li);
    g->nni += it;
    g->nli += li;
    /* what round-off lets each row show, at most EHL_ROUNDOFF_MAX */
    ok = state_converged(s, &g->resid, &g->target);
    if (g->flag < 0 && !ok && !cautious &&
        (s->coarse.m || s->pc_reuse > 1) && !s->budget_hit) {
      /* a cruder inexact Newton step (fewer Krylov iterations, or a stale
       * LU) can lead where the fresh band alone would not (Lambda = 100,
       * n = 1024, from the guess): once more from the start, with the
       * band alone and a fresh preconditioner every step */
      cautious = 1;
      s->coarse.off = 1;
      s->coarse.factored = 0;
      KINSetMaxSetupCalls(s->kmem, 1);
      s->hj_valid = 0;
      if (s->have_solution)
        N_VScale(1.0, s->usave, s->u);
      else
        ehl_initial_guess(s, Lambda, N_VGetArrayPointer(s->u));
      attempt--;
      continue;
    }
    if (ok || g->flag < 0)
      break;
  }
  if (cautious) {
    s->coarse.off = 0;
    KINSetMaxSetupCalls(s->kmem, s->pc_reuse);
  }
  return ok;
}

/* Near dry a Newton step can thin the film below zero many times over (c
 * moves by more than the film), and KINSOL's line search gives up after
 * five cuts (flag -15, or -5).  The dense Newton of dense.c limits each
 * step to keep the film positive: once more from the start with it.
 * Thick only: there its LU is the preconditioner's anyway, while the thin
 * coating's Jacobian is banded (a dense LU per step made a thin
 * continuation at n = 2133 run past 30 s) and its starts no longer need it
 * (Simpson load, film hand-over).  1 if the state converged. */
static int dense_fallback(ehl_solver *s, double Lambda, attempt_log *g)
{
  long steps = 0;
  double r2 = INFINITY;
  int ok;
  if (s->have_solution)
    N_VScale(1.0, s->usave, s->u);
  else
    ehl_initial_guess(s, Lambda, N_VGetArrayPointer(s->u));
  g->dense_rc = ehl_dense_newton(s, &steps, &r2);
  g->nni += steps;
  ok = state_converged(s, &g->resid, &g->target);
  if (ok)
    g->dense_rc = 0;
  return ok;
}

/* No convergence: the previous state back, res with what is known (no
 * values), the reason in s->errmsg and res->message; the status. */
static int report_no_convergence(ehl_solver *s, double Lambda, double T,
                                 const attempt_log *g, double t0,
                                 ehl_result *res)
{
  char kin[sizeof s->errmsg];
  int rc;
  memcpy(kin, s->errmsg, sizeof kin);
  N_VScale(1.0, s->usave, s->u); /* restore the previous state */
  if (s->have_solution)
    s->Lambda = s->sol_Lambda;
  rc = g->dense_rc                        ? g->dense_rc
       : g->flag == KIN_FIRST_SYSFUNC_ERR ? EHL_ERESIDUAL
       : g->flag == KIN_LINSOLV_NO_RECOVERY || g->flag == KIN_LSETUP_FAIL ||
               g->flag == KIN_LSOLVE_FAIL
           ? EHL_ELINSOLVE
           : EHL_ENOCONV;
  memset(res, 0, sizeof *res);
  ehl_result_problem(s, res);
  res->Lambda = Lambda;
  res->T = T;
  res->residual = isfinite(g->resid) ? g->resid : 1.0; /* 1: undefined */
  res->newton_iterations = (int)g->nni;
  res->krylov_iterations = (int)g->nli;
  res->n = s->iu ? s->nu - 1 : s->graded ? s->n - 1 : s->n;
  res->nodes = s->n;
  res->grid = s->opt.tuning.grid;
  res->wall_s = now_s() - t0;
  if (s->budget_hit)
    ehl_fail(s, rc = EHL_ENOCONV,
             "work limit reached at Lambda = %g on n = %zu: %ld "
             "convolutions (max_convolutions) spent, residual %.2e > %.1e",
             Lambda, s->n, ehl_work_limit(&s->opt), g->resid,
             s->opt.tuning.rtol);
  else
    ehl_fail(s, rc,
             "no convergence at Lambda = %g on n = %zu: residual %.2e > %.1e "
             "after %ld Newton steps (%s %d%s%.120s)",
             Lambda, s->n, g->resid, g->target, g->nni,
             g->dense_rc ? "dense Newton status" : "KINSOL flag",
             g->dense_rc ? g->dense_rc : g->flag, kin[0] ? "; " : "", kin);
  snprintf(res->message, sizeof res->message, "%s", s->errmsg);
  if (s->opt.tuning.verbose)
    fprintf(stderr, "ehl: %s\n", s->errmsg);
  return rc;
}

/* A cavity at P > 0 that reaches x_max would reform beyond it, where the
 * far field (a Sommerfeld tail) does not model it: refused, the state
 * restored (doc/model.md sec. 8). */
static int cavity_beyond_domain(ehl_solver *s, double Lambda, double T,
                                attempt_log *g, double t0, ehl_result *res)
{
  g->dense_rc = EHL_ENOCONV;
  report_no_convergence(s, Lambda, T, g, t0, res);
  ehl_fail(s, EHL_ENOCONV,
           "the cavity at cavity_pressure = %g reaches x_max = %g at Lambda "
           "= %g: its reformation beyond the domain is not modelled (a "
           "larger cavity_pressure, a longer domain, or 0)",
           s->opt.problem.cavity_pressure, s->x_max, Lambda);
  snprintf(res->message, sizeof res->message, "%s", s->errmsg);
  return EHL_ENOCONV;
}

static int solve_at(ehl_solver *s, double Lambda, double T, ehl_result *res)
{
  double t0 = now_s();
  long evals0 = s ? s->residual_evals + s->jv_evals : 0;
  attempt_log g = {0, 0, INFINITY, s->opt.tuning.rtol, 0, 0};
  int ok;
  s->errmsg[0] = '\0';
  N_VScale(1.0, s->u, s->usave);
  s->Lambda = Lambda;
  if (!s->have_solution)
    ehl_initial_guess(s, Lambda, N_VGetArrayPointer(s->u));

  if (s->opt.tuning.method == EHL_DENSE) { /* the baseline of dense.c */
    g.dense_rc = ehl_dense_newton(s, &g.nni, &g.resid);
    ok = state_converged(s, &g.resid, &g.target);
  } else {
    ok = kinsol_attempts(s, Lambda, &g);
  }
  if (!ok && s->opt.tuning.method != EHL_DENSE && s->graded && s->kernel &&
      s->n <= DENSE_FALLBACK_NODES && !s->budget_hit && g.flag != 0)
    ok = dense_fallback(s, Lambda, &g);
  /* a far-field value below -P: the cavity would run past x_max, where
   * the bound and the boundary value contradict each other */
  if (!ok && ehl_cavity_past_end(s, N_VGetArrayPointer(s->u)))
    return cavity_beyond_domain(s, Lambda, T, &g, t0, res);
  if (!ok)
    return report_no_convergence(s, Lambda, T, &g, t0, res);
  if (!ehl_cavity_in_domain(s, N_VGetArrayPointer(s->u)))
    return cavity_beyond_domain(s, Lambda, T, &g, t0, res);
  ehl_quantities(s, N_VGetArrayPointer(s->u), res);
  ehl_apply_torque(res, T);
  res->converged = 1;
  res->residual = g.resid;
  res->newton_iterations = (int)g.nni;
  res->krylov_iterations = (int)g.nli;
  res->convolutions = s->residual_evals + s->jv_evals - evals0;
  res->wall_s = now_s() - t0;
  s->have_solution = 1;
  s->sol_Lambda = Lambda;
  if (s->opt.tuning.verbose)
    fprintf(stderr,
            "ehl: Lambda %-10.4g n %-7zu c %-14.10g Newton %3ld Krylov %4ld "
            "residual %.1e\n",
            Lambda, s->n, res->c.value, g.nni, g.nli, g.resid);
  return EHL_SUCCESS;
}

int ehl_budgeted_call(ehl_solver *s, ehl_call f, double Lambda, double T,
                      ehl_result *res)
{
  long budget, left;
  int rc, outer;
  if (!s || !res || !ehl_inputs_valid(Lambda, T))
    return EHL_EINVAL;
  outer = !s->budget; /* not inside a call that has one already */
  if (outer) {
    budget = ehl_work_limit(&s->opt);
    s->budget = &budget;
    s->budget_hit = 0;
  }
  left = *s->budget;
  rc = f(s, Lambda, T, res);
  res->total_convolutions = left - *s->budget;
  if (outer)
    s->budget = NULL;
  return rc;
}

int ehl_solve(ehl_solver *s, double Lambda, double T, ehl_result *res)
{
  return ehl_budgeted_call(s, solve_at, Lambda, T, res);
}

int ehl_solver_profile(const ehl_solver *s, double *x, double *p, double *h,
                       double *delta)
{
  ehl_solver *w = (ehl_solver *)s; /* the film is recomputed in work arrays */
  const double *u;
  if (!s)
    return EHL_EINVAL;
  u = N_VGetArrayPointer(s->u);
  ehl_film(w, u, u[s->n], w->delta, w->h);
  for (size_t i = 0; i < s->n; i++) {
    if (x)
      x[i] = s->x[i];
    if (p)
      p[i] = u[i];
    if (h)
      h[i] = s->h[i];
    if (delta)
      delta[i] = s->defl_ref[i] + s->delta[i];
  }
  return EHL_SUCCESS;
}

size_t ehl_solver_size(const ehl_solver *s) { return s ? s->n : 0; }

const char *ehl_solver_last_error(const ehl_solver *s)
{
  return s ? s->errmsg : "";
}

int ehl_solver_set_source(ehl_solver *s, const double *source)
{
  free(s->source);
  s->source = NULL;
  if (!source)
    return EHL_SUCCESS;
  s->source = malloc(s->n * sizeof(double));
  if (!s->source)
    return EHL_ENOMEM;
  memcpy(s->source, source, s->n * sizeof(double));
  return EHL_SUCCESS;
}

double *ehl_solver_state(ehl_solver *s)
{
  s->have_solution = 1; /* the caller writes a starting state */
  s->have_prev = 0;
  s->sol_Lambda = s->Lambda;
  return N_VGetArrayPointer(s->u);
}
