/* guess.c -- Newton's starting states: a cold start from one of the two
 * limits (the dry Hertz contact with a flat film of thickness ~
 * Lambda^(3/5) (thick) or Lambda^(1/2) (thin) at small Lambda, and the
 * rigid-cylinder pressure with the small-deformation indentation at large
 * Lambda; the model's dry_pressure, dry_film and rigid_h0), and a state
 * interpolated from another grid's solution. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <lapacke.h>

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
      u[i] = m->dry_pressure(s->x[i]);
    u[n] = m->c_dry - m->dry_film(Lambda) - s->c_ref; /* c - c_ref */
  } else {
    /* rigid pressure p0 = -(Lambda/3) x / (h0 + x^2)^2, h0 = -c; with
     * cavitation the film that carries the load rigidly (h0 = K Lambda /
     * load, doc/model.md sec. 8) and p0 kept above -P: a start, which
     * Newton's complementarity rows then correct */
    double h0 = m->rigid_h0(Lambda);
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
 * new nodes is interpolated linearly from its neighbours (positive, as
 * they are), and p and c solve the bordered kernel system
 *
 *     sum_j K(i, j) p_j + c = x_i^2 - h_i - Lambda tail_i,  sum_j w_j p_j = load - tail load,
 *
 * (eqs. E and L) by one LU (the dense preconditioner's storage: its next
 * setup overwrites it).  The flux rows are then the only ones off. */
static void film_guess(ehl_solver *s, const ehl_solver *src, double *u)
{
  size_t n = s->n, N = n + 1;
  double *a, *h = s->h, *rhs = s->dtmp, *film = s->dh;
  double worst = INFINITY;
  lapack_int *ipiv = s->pc.ipiv;
  ehl_film(s, u, u[n], s->delta, s->h);
  for (size_t i = 0; i < n; i++)
    worst = fmin(worst, h[i]);
  if (worst > 0 || src->n < 2)
    return;
  /* the target film: the source's nodal films, linear in x between them */
  ehl_film((ehl_solver *)src, N_VGetArrayPointer(src->u),
           N_VGetArrayPointer(src->u)[src->n], src->delta, src->h);
  for (size_t i = 0, k = 0; i < n; i++) {
    double x = s->x[i], t;
    while (k + 2 < src->n && src->x[k + 1] < x)
      k++;
    t = (x - src->x[k]) / (src->x[k + 1] - src->x[k]);
    t = fmin(fmax(t, 0.0), 1.0);
    film[i] = rhs[i] = (1 - t) * src->h[k] + t * src->h[k + 1];
    if (!(rhs[i] > 0))
      return; /* no positive film to aim at: keep the interpolant */
  }
  if (!s->kernel) {
    /* (W) is local: the pressure that gives the aimed film, node by node
     * (c stays; the load row is Newton's to correct) */
    for (size_t i = 1; i + 1 < n; i++)
      if (film[i] < THIN_FILM)
        u[i] = film[i] - s->x2[i] + ehl_state_c(s, u);
    return;
  }
  /* row-major bordered matrix, solved as its transpose (dense.c), in the
   * dense preconditioner's storage (allocated here if no LU has been) */
  if (!s->pc.a && !(s->pc.a = ehl_big_alloc(N * N * sizeof(double))))
    return;
  a = s->pc.a;
  for (size_t i = 0; i < n; i++) {
    memcpy(a + i * N, s->kmat + i * n, n * sizeof(double));
    a[i * N + n] = 1.0;
    rhs[i] = s->x2[i] - s->c_ref - rhs[i] - /* unknowns p and c - c_ref */
             (s->opt.problem.farfield ? s->Lambda * s->tail_shape[i] : 0.0);
  }
  for (size_t j = 0; j < n; j++)
    a[n * N + j] = s->wload[j];
  a[n * N + n] = 0.0;
  /* Only the thin film is aimed at: elsewhere (and at the ends) p keeps
   * the interpolant.  The deflection of the wide hats away from the
   * contact is nearly a constant over it, which c would absorb: aimed at
   * everywhere, the system is nearly singular. */
  for (size_t i = 0; i < n; i++)
    if (i == 0 || i == n - 1 || !(film[i] < THIN_FILM)) {
      memset(a + i * N, 0, N * sizeof(double));
      a[i * N + i] = 1.0;
      rhs[i] = u[i];
    }
  /* rhs[n]: dtmp has n entries, u has n + 1 */
  u[n] = s->load - ehl_tail_load(s, s->Lambda);
  N_VScale(1.0, s->u, s->usave); /* u is s->u: keep the interpolant */
  memcpy(u, rhs, n * sizeof(double));
  s->pc.factored = 0;
  if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)N, (lapack_int)N, a,
                          (lapack_int)N, ipiv) != 0 ||
      LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)N, 1, a,
                          (lapack_int)N, ipiv, u, (lapack_int)N) != 0) {
    /* singular: back to the interpolant (Newton copes or refuses) */
    N_VScale(1.0, s->usave, s->u);
  }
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

