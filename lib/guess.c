/* guess.c -- Newton's starting states: a cold start from one of the two
 * limits (the dry Hertz contact with a flat film of thickness ~
 * Lambda^(3/5) (thick) or Lambda^(1/2) (thin) at small Lambda, and the
 * rigid-cylinder pressure with the small-deformation indentation at large
 * Lambda; the model's dry_pressure, dry_film and rigid_h0), and a state
 * interpolated from another grid's solution. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cblas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <lapacke.h>

#include "hodlr.h"
#include "solver_impl.h"

/* Below this Lambda the Hertz guess is used, above it the rigid one. */
#define GUESS_SWITCH 3.0

void ehl_initial_guess(ehl_solver *s, double Lambda, double *u)
{
  size_t n = s->n;
  const ehl_model *m = s->model;
  if (Lambda <= GUESS_SWITCH) {
    /* dry contact + flat film: h = film inside |x| < 1 (sec. 4) */
    for (size_t i = 0; i < n; i++)
      u[i] = m->dry_pressure(m, s->x[i]);
    u[n] = m->c_dry - m->dry_film(m, Lambda) - s->c_ref; /* c - c_ref */
  } else {
    /* rigid pressure p0 = -(Lambda/3) x / (h0 + x^2)^2, h0 = -c; with
     * cavitation the film that carries the load rigidly (h0 = K Lambda /
     * load, doc/model.md sec. 8) and p0 kept above -P: a start, which
     * Newton's complementarity rows then correct */
    double h0 = m->rigid_h0(m, Lambda);
    int cav = s->opt.problem.cavitation == EHL_CAVITATION_REYNOLDS;
    if (cav)
      h0 = fmax(h0, EHL_REYNOLDS_K * Lambda / m->load);
    for (size_t i = 0; i < n; i++) {
      double x = s->x[i], d = h0 + x * x;
      u[i] = -(Lambda / 3) * x / (d * d);
      if (cav)
        u[i] = fmax(u[i], -s->opt.problem.cavity_pressure);
    }
    u[n] = -h0 - s->c_ref;
  }
  ehl_boundary_pressure(s, Lambda, ehl_state_c(s, u), &u[0], &u[n - 1], NULL,
                        NULL);
}

/* films below this (contact units a^2/2R) are aimed at by film_guess: the
 * contact's near dry, not the tails' */
#define THIN_FILM 1e-2

/* Near dry the linear interpolant of the coarser grid's pressure is no
 * start for Newton: its film matches the coarse one only at the shared
 * nodes, and between them the kinks of p bend the deflection by more than
 * the film itself (dx^2 p'' / 8 against h ~ Lambda^(3/5)), often below zero.
 * Where that happens the start is built from the film instead: h at the
 * new nodes is interpolated from the coarser grid's (monotone, so positive
 * as they are: target_film), and p and c solve the bordered kernel system
 *
 *     sum_j K(i, j) p_j + c = x_i^2 - h_i - Lambda tail_i,  sum_j w_j p_j = load - tail load,
 *
 * (eqs. E and L) for i in the thin film, the other p kept.  The flux rows
 * are then the only ones off. */

/* the target film: the source's nodal films, interpolated in x by
 * Steffen's monotone cubic (between two positive films it stays between
 * them, so positive); 0 if one is not positive (no film to aim at), or on
 * a failed allocation.  Linear interpolation of h, the first choice, put
 * the new nodes of the edge layers, where h curves on the scale of the
 * spacing, far off the finer grid's film, and Newton took up to 15 steps
 * from it (Lambda = 1e-12, n = 801; with Steffen's 6, and 3201 nodes 7 ->
 * 4: doc/performance-graded.md, design notes). */
static int target_film(ehl_solver *s, const ehl_solver *src, double *film)
{
  gsl_interp *it;
  gsl_interp_accel *acc;
  int ok = 1;
  ehl_film((ehl_solver *)src, N_VGetArrayPointer(src->u),
           N_VGetArrayPointer(src->u)[src->n], src->delta, src->h);
  for (size_t k = 0; k < src->n; k++)
    if (!(src->h[k] > 0))
      return 0;
  it = gsl_interp_alloc(gsl_interp_steffen, src->n);
  acc = gsl_interp_accel_alloc();
  if (!it || !acc || gsl_interp_init(it, src->x, src->h, src->n) != GSL_SUCCESS)
    ok = 0;
  for (size_t i = 0; ok && i < s->n; i++) {
    double x = fmin(fmax(s->x[i], src->x_min), src->x_max);
    if (gsl_interp_eval_e(it, src->x, src->h, x, acc, &film[i]) !=
            GSL_SUCCESS ||
        !(film[i] > 0))
      ok = 0;
  }
  gsl_interp_free(it);
  gsl_interp_accel_free(acc);
  return ok;
}

/* From this many thin-film nodes the system is factored by HODLR
 * (hodlr.c: the log kernel's blocks off the diagonal have low rank) and
 * refined against the kernel rows themselves, instead of dgetrf: n =
 * 3201 at Lambda = 1e-12, 2211 nodes, 0.28 s -> 0.05 s. */
#define THIN_HODLR_FROM ((size_t)1000)
#define THIN_HODLR_TOL 1e-10
#define MAX_REFINE 10

/* d = [A 1; w 0]^{-1} r by the Schur complement: z = A^{-1} 1 and wz =
 * w . z given (A by its HODLR factors h) */
static int bordered_solve(const ehl_hodlr *h, const double *w, size_t m,
                          const double *z, double wz, double *d)
{
  double wy = 0.0, dc;
  if (ehl_hodlr_solve(h, d) != 0)
    return -1;
  for (size_t q = 0; q < m; q++)
    wy += w[q] * d[q];
  dc = (wy - d[m]) / wz;
  for (size_t q = 0; q < m; q++)
    d[q] -= dc * z[q];
  d[m] = dc;
  return 0;
}

/* r = b - [A 1; w 0] x, A m x m row major (rows lda apart); returns
 * max |r| */
static double bordered_residual(const double *A, size_t lda, const double *w,
                                size_t m, const double *b, const double *x,
                                double *r)
{
  double big = 0.0, wx = 0.0;
  memcpy(r, b, (m + 1) * sizeof *r);
  cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)m, (int)m, -1.0, A, (int)lda,
              x, 1, 1.0, r, 1);
  for (size_t q = 0; q < m; q++) {
    r[q] -= x[m];
    wx += w[q] * x[q];
  }
  r[m] -= wx;
  for (size_t q = 0; q <= m; q++)
    big = fmax(big, fabs(r[q]));
  return big;
}

/* b <- the solution of [A 1; w 0] x = b (A m x m row major, rows lda
 * apart), by HODLR and iterative refinement until the residual stops
 * falling (a factor 2 a step) or is at round-off (eps of b); 0 on
 * success */
static int thin_solve_hodlr(const double *A, size_t lda, const double *w,
                            size_t m, double *b)
{
  size_t M = m + 1;
  ehl_hodlr *h = ehl_hodlr_factor(m, A, lda, THIN_HODLR_TOL);
  double *z = malloc(3 * M * sizeof *z), *x = z + M, *r = x + M;
  double wz = 0.0, last = INFINITY, bmax = 0.0, res;
  int rc = -1;
  if (!h || !z)
    goto done;
  for (size_t q = 0; q < m; q++)
    z[q] = 1.0;
  if (ehl_hodlr_solve(h, z) != 0)
    goto done;
  for (size_t q = 0; q < m; q++)
    wz += w[q] * z[q];
  if (!(wz != 0) || !isfinite(wz))
    goto done;
  for (size_t q = 0; q < M; q++)
    bmax = fmax(bmax, fabs(b[q]));
  memset(x, 0, M * sizeof *x);
  memcpy(r, b, M * sizeof *r);
  for (int it = 0; it < MAX_REFINE; it++) {
    if (bordered_solve(h, w, m, z, wz, r) != 0)
      goto done;
    for (size_t q = 0; q < M; q++)
      x[q] += r[q];
    res = bordered_residual(A, lda, w, m, b, x, r);
    if (!isfinite(res))
      goto done;
    if (res <= 4 * DBL_EPSILON * bmax || res > 0.5 * last)
      break;
    last = res;
  }
  memcpy(b, x, M * sizeof *b);
  rc = 0;
done:
  ehl_hodlr_free(h);
  free(z);
  return rc;
}

/* The right-hand side's row of node i: x_i^2 - c_ref - film - K_iN p_N
 * (the far tails' deflection too), where sum_N is K_iN p_N */
static double thin_rhs(const ehl_solver *s, size_t i, const double *film,
                       double sum_N)
{
  return s->x2[i] - s->c_ref - film[i] - sum_N -
         (s->opt.problem.farfield ? s->Lambda * s->tail_shape[i] : 0.0);
}

/* The system on the thin-film nodes T alone (the rows of the others were
 * identities): [K_TT 1; w_T 0] [p_T; c - c_ref] = [b_T - K_TN p_N;
 * load' - w_N p_N], row major in a (m + 1)^2 (by LU: solved as its
 * transpose, dense.c).  T is 69% of the nodes at Lambda = 1e-12, so the
 * LU costs a third of the whole bordered one. */
static int thin_system(ehl_solver *s, const size_t *T, size_t m,
                       const double *film, const double *u, double *a,
                       double *b)
{
  size_t n = s->n, M = m + 1;
  double g = s->load - ehl_tail_load(s, s->Lambda);
  for (size_t j = 0; j < n; j++)
    g -= s->wload[j] * u[j]; /* T's share added back below */
  for (size_t r = 0; r < m; r++) {
    size_t i = T[r];
    const double *K = s->kmat + i * n;
    double sum = 0.0;
    for (size_t j = 0; j < n; j++)
      sum += K[j] * u[j];
    for (size_t q = 0; q < m; q++) {
      a[r * M + q] = K[T[q]];
      sum -= K[T[q]] * u[T[q]]; /* K_TN u_N: the kept pressures */
    }
    a[r * M + m] = 1.0;
    a[m * M + r] = s->wload[i];
    g += s->wload[i] * u[i];
    b[r] = thin_rhs(s, i, film, sum);
  }
  a[m * M + m] = 0.0;
  b[m] = g;
  if (m >= THIN_HODLR_FROM && thin_solve_hodlr(a, M, a + m * M, m, b) == 0)
    return 0;
  return LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)M, (lapack_int)M,
                             a, (lapack_int)M, s->pc.ipiv) != 0 ||
         LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)M, 1, a,
                             (lapack_int)M, s->pc.ipiv, b,
                             (lapack_int)M) != 0;
}

/* The same where T is the nodes i0 .. i0 + m - 1 and HODLR factors it
 * (m >= THIN_HODLR_FROM): K_TT is then a block of the kernel matrix
 * itself, factored and applied in place, and K_TN p_N sums over the
 * nodes outside it alone.  Copying K_TT into the bordered matrix wrote
 * (m + 1)^2 values to fresh pages on every hand-over (m = 2211 at Lambda
 * = 1e-12, n = 3201: 39 MB), and its right-hand side read the whole row
 * of every thin-film node. */
static int thin_system_block(ehl_solver *s, size_t i0, size_t m,
                             const double *film, const double *u, double *b)
{
  size_t n = s->n, i1 = i0 + m;
  double g = s->load - ehl_tail_load(s, s->Lambda);
  for (size_t j = 0; j < n; j++)
    if (j < i0 || j >= i1)
      g -= s->wload[j] * u[j];
  for (size_t r = 0; r < m; r++) {
    size_t i = i0 + r;
    const double *K = s->kmat + i * n;
    double sum = 0.0;
    for (size_t j = 0; j < i0; j++)
      sum += K[j] * u[j];
    for (size_t j = i1; j < n; j++)
      sum += K[j] * u[j];
    b[r] = thin_rhs(s, i, film, sum);
  }
  b[m] = g;
  return thin_solve_hodlr(s->kmat + i0 * n + i0, n, s->wload + i0, m, b);
}

static void film_guess(ehl_solver *s, const ehl_solver *src, double *u)
{
  size_t n = s->n, m = 0, *T;
  double *a, *b, *h = s->h, *film = s->dh;
  double worst = INFINITY;
  ehl_film(s, u, u[n], s->delta, s->h);
  for (size_t i = 0; i < n; i++)
    worst = fmin(worst, h[i]);
  if (worst > 0 || src->n < 2 || !target_film(s, src, film))
    return; /* else no positive film to aim at: keep the interpolant */
  if (!s->kernel) {
    /* (W) is local: the pressure that gives the aimed film, node by node
     * (c stays; the load row is Newton's to correct) */
    for (size_t i = 1; i + 1 < n; i++)
      if (film[i] < THIN_FILM)
        u[i] = film[i] - s->x2[i] + ehl_state_c(s, u);
    return;
  }
  /* Only the thin film is aimed at: elsewhere (and at the ends) p keeps
   * the interpolant.  The deflection of the wide hats away from the
   * contact is nearly a constant over it, which c would absorb: aimed at
   * everywhere, the system is nearly singular. */
  if (!(T = malloc(n * sizeof *T)))
    return;
  for (size_t i = 1; i + 1 < n; i++)
    if (film[i] < THIN_FILM)
      T[m++] = i;
  b = malloc((m + 1) * sizeof *b);
  if (b && m >= THIN_HODLR_FROM && T[m - 1] - T[0] + 1 == m &&
      thin_system_block(s, T[0], m, film, u, b) == 0) {
    for (size_t r = 0; r < m; r++)
      u[T[r]] = b[r];
    u[n] = b[m];
    free(b);
    free(T);
    return;
  }
  /* the dense preconditioner's storage if it has some (its next setup
   * overwrites it), else a buffer of this solve's */
  a = s->pc.a ? s->pc.a : ehl_big_alloc((m + 1) * (m + 1) * sizeof *a);
  s->pc.factored = s->pc.a ? 0 : s->pc.factored;
  if (a && b && thin_system(s, T, m, film, u, a, b) == 0) {
    for (size_t r = 0; r < m; r++)
      u[T[r]] = b[r];
    u[n] = b[m];
  } /* singular: the interpolant stays (Newton copes or refuses) */
  if (a != s->pc.a)
    free(a);
  free(b);
  free(T);
}

int ehl_solver_guess_from(ehl_solver *s, const ehl_solver *src)
{
  const double *us = N_VGetArrayPointer(src->u);
  double *u = N_VGetArrayPointer(s->u);
  gsl_interp *interp;
  gsl_interp_accel *acc;
  if (!src->have_solution)
    return EHL_EINVAL;
  /* Steffen's method: monotone between nodes, so the interpolated pressure
   * does not overshoot in the boundary layers.  Between graded grids of one
   * map (nested: graded.c) the linear interpolant is the source's pressure
   * itself, whose film on the finer grid equals the source's film at the
   * shared nodes: near dry, where the film is a millionth of the pressure,
   * a smoother interpolant changes the deflection by more than the film */
  interp = gsl_interp_alloc(s->graded && src->graded ? gsl_interp_linear
                                                     : gsl_interp_steffen,
                            src->n);
  acc = gsl_interp_accel_alloc();
  if (!interp || !acc) {
    gsl_interp_free(interp);
    gsl_interp_accel_free(acc);
    return EHL_ENOMEM;
  }
  gsl_interp_init(interp, src->x, us, src->n);
  for (size_t i = 0; i < s->n; i++) {
    double x = fmin(fmax(s->x[i], src->x_min), src->x_max), y = 0.0;
    if (gsl_interp_eval_e(interp, src->x, us, x, acc, &y) != GSL_SUCCESS)
      y = 0.0;
    u[i] = y;
  }
  u[s->n] = us[src->n];
  gsl_interp_free(interp);
  gsl_interp_accel_free(acc);
  s->sol_Lambda = s->Lambda = src->sol_Lambda; /* film_guess's Lambda */
  if (s->graded && src->graded && (!s->kernel || (s->pc.dense && s->kmat)))
    film_guess(s, src, u);
  s->have_solution = 1;
  s->have_prev = 0;
  return EHL_SUCCESS;
}

