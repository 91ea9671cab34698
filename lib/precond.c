/* precond.c -- banded near-field preconditioner for the Newton-Krylov solve.
 *
 * The Jacobian of reynolds.c is J = [Fp + Fh Dh, -Fh 1; w/load, 0], with Fp
 * (tridiagonal) and Fh (4 diagonals) the derivatives of the flux balance with
 * respect to the nodal p and h, and Dh = dh/dp = -K (thick, eq. E) or +I
 * (thin, eq. W).  The preconditioner keeps K's diagonals |i-j| <= band (the
 * near field, where the log kernel is singular; the far field is smooth and
 * left to GMRES), factorizes the banded block with LAPACKE's dgbtrf, and
 * eliminates the bordering row and column of c and the load constraint by a
 * Schur complement.  For the thin coating the band is exact, so GMRES
 * converges in one iteration: Newton with a banded direct solve.
 *
 * On a clustered grid with a coarse contact (grid.c, free_contact) and on
 * the graded grid the band misses the coupling that rules the contact
 * rows, so the preconditioner there is the whole Jacobian of dense.c (with
 * the kernel matrix s->kmat): LU-factorized by dgetrf below HODLR_FROM
 * unknowns (exact, one GMRES iteration per Newton step, O(n^3) per setup),
 * and above it factored as a HODLR matrix (hodlr.c: its blocks off the
 * diagonal have low rank, so O(n^2 r) per setup; still one GMRES
 * iteration per Newton step, as its solve is accurate to ~1e-8 per row).
 * Measured setups, Lambda = 1e-10 to 1e-12: 3202 unknowns 0.27 s against
 * dgetrf's 0.55 s, 6402 unknowns 1.1 s against 3.9 s (2 cores); below
 * 1000 unknowns dgetrf is as fast.
 *
 * On the uniform grid the band is wrapped by the coarse-space correction of
 * coarse.c (the modes on the contact that the near field misses). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hodlr.h"
#include "jacobian.h"
#include "solver_impl.h"

/* Unknowns from which the whole Jacobian is factored by HODLR (hodlr.c),
 * and the accuracy of its compressed blocks. */
#ifndef HODLR_FROM
#define HODLR_FROM ((size_t)1000)
#endif
#ifndef HODLR_TOL
#define HODLR_TOL 1e-10
#endif

int ehl_precond_alloc(ehl_precond *pc, size_t n, int band, int kernel,
                      int dense)
{
  memset(pc, 0, sizeof *pc);
  if (dense && kernel) {
    pc->dense = 1; /* pc->a: allocated by the first LU that needs it */
    pc->ipiv = calloc(n + 1, sizeof(int));
    if (!pc->ipiv) {
      ehl_precond_free(pc);
      return EHL_ENOMEM;
    }
    return EHL_SUCCESS;
  }
  if (!kernel)
    band = 0;
  pc->kl = 2 + band;
  pc->ku = 1 + band;
  pc->ldab = 2 * pc->kl + pc->ku + 1;
  pc->ab = calloc((size_t)pc->ldab * n, sizeof(double));
  pc->ipiv = calloc(n, sizeof(int));
  pc->col_c = calloc(n, sizeof(double));
  if (!pc->ab || !pc->ipiv || !pc->col_c) {
    ehl_precond_free(pc);
    return EHL_ENOMEM;
  }
  return EHL_SUCCESS;
}

void ehl_precond_free(ehl_precond *pc)
{
  free(pc->ab);
  free(pc->ipiv);
  free(pc->col_c);
  free(pc->kband);
  free(pc->a);
  ehl_hodlr_free(pc->hodlr);
  free(pc->rowscale);
  free(pc->rowd);
  free(pc->kmax);
  free(pc->opbuf);
  memset(pc, 0, sizeof *pc);
}

/* Entry (i, j) of the band (0-based, dgbtrf layout with kl extra rows). */
static double *band_at(ehl_precond *pc, size_t i, size_t j)
{
  return &pc->ab[(size_t)(pc->kl + pc->ku) + i - j + j * (size_t)pc->ldab];
}

static void add_entry(ehl_precond *pc, size_t n, long i, long j, double v)
{
  if (j < 0 || j >= (long)n || i - j > pc->kl || j - i > pc->ku)
    return;
  *band_at(pc, (size_t)i, (size_t)j) += v;
}

/* The load row of J applied to v: trapezoid weights / load. */
static double load_row(const ehl_solver *s, const double *v)
{
  double sum = 0.0;
  for (size_t i = 0; i < s->n; i++)
    sum += s->wload[i] * v[i];
  return sum / s->load;
}

/* The whole Jacobian (dense.c), c and the load row included, so no Schur
 * complement: row major is the transpose in LAPACK's column-major view,
 * factorized as such and solved with 'T'. */
static int setup_dense(ehl_solver *s, const double *u)
{
  ehl_precond *pc = &s->pc;
  lapack_int N = (lapack_int)s->n + 1;
  if ((size_t)N >= HODLR_FROM && s->opt.tuning.precond_hodlr && s->kmat) {
    int rc = ehl_hodlr_jacobian_setup(s, u, HODLR_TOL);
    s->pc_setups++;
    return rc;
  }
  ehl_hodlr_free(pc->hodlr); /* (precond_hodlr changed: not used again) */
  pc->hodlr = NULL;
  if (!pc->a &&
      !(pc->a = ehl_big_alloc((size_t)N * (size_t)N * sizeof(double))))
    return -1;
  ehl_dense_jacobian(s, u, pc->a);
  s->hj_valid = 1; /* its film (deltaj, hj) is at u, the J*v point */
  pc->factored =
      LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, N, N, pc->a, N, pc->ipiv) == 0;
  s->pc_setups++;
  return pc->factored ? 0 : 1;
}

int ehl_precond_setup(ehl_solver *s, const double *u)
{
  ehl_precond *pc = &s->pc;
  size_t n = s->n;
  const double *p = u;
  double Lam = s->Lambda;
  int band = pc->ku - 1, kernel = s->kernel;
  lapack_int info;

  if (pc->dense)
    return setup_dense(s, u);
  if (!s->hj_valid) {
    ehl_film(s, p, u[n], s->deltaj, s->hj);
    s->hj_valid = 1;
  }
  const double *h = s->hj;
  if (kernel && s->iu && !pc->kband) {
    /* the clustered grid's near-field coefficients depend on the grid
     * alone: computed once (each is a sum over a hat's uniform points) */
    size_t w = 2 * (size_t)band + 1;
    pc->kband = calloc(n * w, sizeof(double));
    if (!pc->kband)
      return -1;
    for (size_t m = 0; m < n; m++)
      for (size_t q = 0; q < w; q++) {
        long j = (long)m - band + (long)q;
        if (j >= 0 && j < (long)n)
          pc->kband[m * w + q] = ehl_kernel_entry(s, m, (size_t)j);
      }
  }
  memset(pc->ab, 0, sizeof(double) * (size_t)pc->ldab * n);
  memset(pc->col_c, 0, sizeof(double) * n);
  add_entry(pc, n, 0, 0, 1.0);
  add_entry(pc, n, (long)n - 1, (long)n - 1, 1.0);
  {
    double pL, pR, dL, dR; /* the far-field boundary values depend on c */
    ehl_boundary_pressure(s, Lam, ehl_state_c(s, u), &pL, &pR, &dL, &dR);
    pc->col_c[0] = -dL;
    pc->col_c[n - 1] = -dR;
  }

  for (size_t i = 1; i + 1 < n; i++) {
    double Fp[3], Fh[4];
    ehl_row_derivatives(s, p, h, i, Fp, Fh);
    if (kernel)
      ehl_coarse_store_row(s, i, Fp, Fh);
    add_entry(pc, n, (long)i, (long)i + 1, Fp[2]);
    add_entry(pc, n, (long)i, (long)i - 1, Fp[0]);
    add_entry(pc, n, (long)i, (long)i, Fp[1]);
    for (int k = 0; k < 4; k++) {
      long m = (long)i - 2 + k;
      if (Fh[k] == 0.0 || m < 0)
        continue;
      s->pc.col_c[i] -= Fh[k]; /* dh/dc = -1 */
      if (!kernel) {
        add_entry(pc, n, (long)i, m, Fh[k]); /* dh/dp = +1 (W) */
        continue;
      }
      /* dh/dp = -K near field; |j - m| <= band keeps (i, j) in the band,
       * so only the grid ends need a bound check */
      long jlo = m - band > 0 ? m - band : 0;
      long jhi = m + band < (long)n - 1 ? m + band : (long)n - 1;
      for (long j = jlo; j <= jhi; j++)
        *band_at(pc, i, (size_t)j) -=
            Fh[k] * (pc->kband ? pc->kband[(size_t)m * (2 * band + 1) +
                                           (size_t)(j - m + band)]
                               : s->K[labs(m - j)]);
    }
  }
  /* the _work variants skip LAPACKE's NaN scan of the whole band, which
   * every call made (perf: 12% of a solve at n = 32768); a NaN still shows
   * up in the Schur pivot below and in KINSOL's norms */
  info = LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n,
                             pc->kl, pc->ku, pc->ab, pc->ldab, pc->ipiv);
  if (info != 0) {
    pc->factored = 0;
    return 1; /* recoverable: KINSOL may retry with a fresh Jacobian */
  }
  info = LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, pc->kl,
                             pc->ku, 1, pc->ab, pc->ldab, pc->ipiv, pc->col_c,
                             (lapack_int)n);
  /* Schur pivot of the load row: w . A^{-1} b / load */
  pc->schur = load_row(s, pc->col_c);
  pc->factored = info == 0 && pc->schur != 0 && isfinite(pc->schur);
  s->pc_setups++;
  if (pc->factored && kernel && ehl_coarse_setup(s))
    pc->factored = 0;
  return pc->factored ? 0 : 1;
}

int ehl_precond_solve(ehl_solver *s, const double *u, double *v)
{
  ehl_precond *pc = &s->pc;
  size_t n = s->n;
  double rc, yc;
  if (!pc->factored)
    return 1;
  if (pc->hodlr)
    return ehl_hodlr_jacobian_solve(s, v);
  if (pc->dense) /* v holds p and c: the whole system at once */
    return LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)n + 1, 1,
                               pc->a, (lapack_int)n + 1, pc->ipiv, v,
                               (lapack_int)n + 1) == 0
               ? 0
               : -1;
  if (ehl_coarse_pre(s, u, v))
    return -1;
  rc = v[n];
  if (LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, pc->kl, pc->ku,
                          1, pc->ab, pc->ldab, pc->ipiv, v, (lapack_int)n) != 0)
    return -1;
  yc = (load_row(s, v) - rc) / pc->schur;
  for (size_t i = 0; i < n; i++)
    v[i] -= pc->col_c[i] * yc;
  v[n] = yc;
  ehl_coarse_post(s, v);
  return 0;
}
