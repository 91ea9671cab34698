/* hodlr_jacobian.c -- the whole Jacobian of the thick graded grid as a
 * matrix known by its blocks, factored by HODLR (hodlr.c), never formed.
 *
 * Row i of J (dense.c writes it out): the far-field rows 0 and n-1 are
 * p_i - p_end(c); a flux row 1 <= i <= n-2 is
 *
 *     J(i, j) = Fp_i[j - i + 1] (|j - i| <= 1) - sum_k Fh_i[k] K(i - 2 + k, j)
 *
 * (jacobian.h's row derivatives, dh/dp = -K by eq. E), so a block of J is
 * four rows of the kernel matrix per row, and a product with a block is
 * one dgemm with the kernel matrix's rows i0 - 2 .. i0 + m plus banded
 * sums.  Forming J instead wrote a second n x n matrix per grid, whose
 * first touch alone (the kernel zeroing fresh pages) cost 0.2 s at 3201
 * nodes on this machine.  The column of c and the load row border the p
 * block and are eliminated by a Schur complement (precond.c says why).
 * The rows are equilibrated by an estimate of their largest entry, |Fp| +
 * sum |Fh_k| max_j |K(m_k, j)|, so that the compression's relative
 * tolerance treats the contact's rows and the far field's alike. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cblas.h>

#include "hodlr.h"
#include "jacobian.h"
#include "solver_impl.h"

#define ROW 7 /* Fp[3], Fh[4] of a row, scaled */

typedef struct {
  const ehl_solver *s;
  ehl_precond *pc;
} jac_ctx;

static int flux_row(size_t n, size_t i) { return i > 0 && i + 1 < n; }

static void jac_block(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                      double *out, size_t ldo)
{
  const jac_ctx *c = ctx;
  const ehl_solver *s = c->s;
  size_t n = s->n;
  for (size_t i = i0; i < i0 + m; i++) {
    double *o = out + (i - i0) * ldo;
    const double *r = c->pc->rowd + i * ROW;
    memset(o, 0, k * sizeof *o);
    if (!flux_row(n, i)) {
      if (i >= j0 && i < j0 + k)
        o[i - j0] = 1.0;
      continue;
    }
    for (int q = 0; q < 4; q++) {
      const double *K;
      if (r[3 + q] == 0.0 || i + q < 2)
        continue;
      K = s->kmat + (i + q - 2) * n + j0;
      for (size_t j = 0; j < k; j++)
        o[j] -= r[3 + q] * K[j];
    }
    for (int d = 0; d < 3; d++) {
      size_t j = i + (size_t)d - 1;
      if (j >= j0 && j < j0 + k)
        o[j - j0] += r[d];
    }
  }
}

/* Rows a .. b-1 of K feed rows i0 .. i0+m-1 of J; returns the work space
 * for (b - a) x ns values, or NULL (out, count values, is then NaN: the
 * compression fails, and the setup with it). */
static double *kernel_rows(const jac_ctx *c, size_t i0, size_t m, size_t ns,
                           size_t *a, size_t *b, double *out, size_t count)
{
  size_t n = c->s->n;
  double *w;
  *a = i0 >= 2 ? i0 - 2 : 0;
  *b = i0 + m + 1 < n ? i0 + m + 1 : n;
  w = ehl_grow_buffer(&c->pc->opbuf, &c->pc->opcap, (*b - *a) * ns);
  if (!w)
    for (size_t i = 0; i < count; i++)
      out[i] = NAN;
  return w;
}

static void jac_apply(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                      const double *X, size_t ns, double *Y)
{
  const jac_ctx *c = ctx;
  const ehl_solver *s = c->s;
  size_t n = s->n, a, b;
  double *Z;
  if (!(Z = kernel_rows(c, i0, m, ns, &a, &b, Y, m * ns)))
    return;
  cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)(b - a),
              (int)ns, (int)k, 1.0, s->kmat + a * n + j0, (int)n, X, (int)ns,
              0.0, Z, (int)ns);
  memset(Y, 0, m * ns * sizeof *Y);
  for (size_t i = i0; i < i0 + m; i++) {
    double *y = Y + (i - i0) * ns;
    const double *r = c->pc->rowd + i * ROW;
    if (!flux_row(n, i)) {
      if (i >= j0 && i < j0 + k)
        cblas_daxpy((int)ns, 1.0, X + (i - j0) * ns, 1, y, 1);
      continue;
    }
    for (int q = 0; q < 4; q++)
      if (r[3 + q] != 0.0 && i + q >= 2)
        cblas_daxpy((int)ns, -r[3 + q], Z + (i + q - 2 - a) * ns, 1, y, 1);
    for (int d = 0; d < 3; d++) {
      size_t j = i + (size_t)d - 1;
      if (j >= j0 && j < j0 + k)
        cblas_daxpy((int)ns, r[d], X + (j - j0) * ns, 1, y, 1);
    }
  }
}

static void jac_apply_t(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                        const double *Q, size_t ns, double *B)
{
  const jac_ctx *c = ctx;
  const ehl_solver *s = c->s;
  size_t n = s->n, a, b;
  double *W;
  if (!(W = kernel_rows(c, i0, m, ns, &a, &b, B, ns * k)))
    return;
  /* W = (-Fh)^T Q over the kernel rows, then B = W^T K */
  memset(W, 0, (b - a) * ns * sizeof *W);
  for (size_t i = i0; i < i0 + m; i++) {
    const double *r = c->pc->rowd + i * ROW;
    if (!flux_row(n, i))
      continue;
    for (int q = 0; q < 4; q++)
      if (r[3 + q] != 0.0 && i + q >= 2)
        cblas_daxpy((int)ns, -r[3 + q], Q + (i - i0) * ns, 1,
                    W + (i + q - 2 - a) * ns, 1);
  }
  cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)ns, (int)k,
              (int)(b - a), 1.0, W, (int)ns, s->kmat + a * n + j0, (int)n,
              0.0, B, (int)k);
  for (size_t i = i0; i < i0 + m; i++) {
    const double *r = c->pc->rowd + i * ROW, *q = Q + (i - i0) * ns;
    if (!flux_row(n, i)) {
      if (i >= j0 && i < j0 + k)
        cblas_daxpy((int)ns, 1.0, q, 1, B + (i - j0), (int)k);
      continue;
    }
    for (int d = 0; d < 3; d++) {
      size_t j = i + (size_t)d - 1;
      if (j >= j0 && j < j0 + k)
        cblas_daxpy((int)ns, r[d], q, 1, B + (j - j0), (int)k);
    }
  }
}

int ehl_hodlr_jacobian_setup(ehl_solver *s, const double *u, double tol)
{
  ehl_precond *pc = &s->pc;
  size_t n = s->n;
  double pL, pR, dL, dR, w = 0.0;
  jac_ctx ctx = {s, pc};
  ehl_hodlr_op op = {&ctx, jac_block, jac_apply, jac_apply_t};

  ehl_hodlr_free(pc->hodlr);
  pc->hodlr = NULL;
  pc->factored = 0;
  if (!pc->rowd && !(pc->rowd = malloc(n * ROW * sizeof(double))))
    return -1;
  if (!pc->col_c && !(pc->col_c = malloc(n * sizeof(double))))
    return -1;
  if (!pc->rowscale && !(pc->rowscale = malloc((n + 1) * sizeof(double))))
    return -1;
  if (!pc->kmax) { /* max_j |K(m, j)|: the grid's alone */
    if (!(pc->kmax = malloc(n * sizeof(double))))
      return -1;
    for (size_t m = 0; m < n; m++) {
      const double *row = s->kmat + m * n;
      double big = 0.0;
      for (size_t j = 0; j < n; j++) /* not fmax: a call per entry */
        big = fabs(row[j]) > big ? fabs(row[j]) : big;
      pc->kmax[m] = big;
    }
  }
  ehl_film(s, u, u[n], s->deltaj, s->hj);
  s->hj_valid = 1; /* the film at u, the J*v point */
  ehl_boundary_pressure(s, s->Lambda, ehl_state_c(s, u), &pL, &pR, &dL, &dR);
  memset(pc->rowd, 0, n * ROW * sizeof(double));
  pc->col_c[0] = -dL;
  pc->col_c[n - 1] = -dR;
  for (size_t i = 1; i + 1 < n; i++) {
    double Fp[3], Fh[4], big = 0.0, dc = 0.0, rs, *r = pc->rowd + i * ROW;
    ehl_row_derivatives(s, u, s->hj, i, Fp, Fh);
    for (int d = 0; d < 3; d++)
      big = fmax(big, fabs(Fp[d]));
    for (int q = i < 2; q < 4; q++) {
      big += fabs(Fh[q]) * pc->kmax[i + q - 2];
      dc -= Fh[q]; /* dh/dc = -1 */
    }
    rs = big > 0 && isfinite(big) ? 1.0 / big : 1.0;
    for (int d = 0; d < 3; d++)
      r[d] = rs * Fp[d];
    for (int q = i < 2; q < 4; q++)
      r[3 + q] = rs * Fh[q];
    pc->col_c[i] = rs * dc;
    pc->rowscale[i] = rs; /* the right-hand side's rows scale alike */
  }
  pc->rowscale[0] = pc->rowscale[n - 1] = pc->rowscale[n] = 1.0;
  pc->hodlr = ehl_hodlr_factor_op(n, &op, tol);
  if (!pc->hodlr || ehl_hodlr_solve(pc->hodlr, pc->col_c) != 0)
    return 1;
  for (size_t j = 0; j < n; j++) /* the load row: trapezoid weights / load */
    w += s->wload[j] * pc->col_c[j];
  pc->schur = w / s->load;
  pc->factored = pc->schur != 0 && isfinite(pc->schur);
  return pc->factored ? 0 : 1;
}

int ehl_hodlr_jacobian_solve(const ehl_solver *s, double *v)
{
  const ehl_precond *pc = &s->pc;
  size_t n = s->n;
  double wx = 0.0, y;
  for (size_t i = 0; i < n; i++)
    v[i] *= pc->rowscale[i];
  if (ehl_hodlr_solve(pc->hodlr, v) != 0)
    return -1;
  /* [A b; w 0] [x; y] = [f; g]: x = A^{-1} f - A^{-1} b y, w.x = g */
  for (size_t j = 0; j < n; j++)
    wx += s->wload[j] * v[j];
  y = (wx / s->load - v[n]) / pc->schur;
  for (size_t j = 0; j < n; j++)
    v[j] -= pc->col_c[j] * y;
  v[n] = y;
  return 0;
}
