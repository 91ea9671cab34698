/* hodlr.c -- HODLR factorization: the graded grid's preconditioner.
 *
 * The Jacobian of the thick substrate is J = Fp - Fh K (precond.c): Fp and
 * Fh have 3 and 4 diagonals, and K is the log kernel (eq. E), smooth away
 * from its diagonal.  A block of J away from the diagonal is Fh's rows
 * times a block of K between two disjoint node sets, plus at most two
 * corner entries of Fp and the bordering row and column of c and the load
 * (rank one each): it has low numerical rank, even where the blocks touch
 * (ln|x - s| for x and s on either side of a point is separable to
 * accuracy eps with O(log(1/eps) log(scale ratio)) terms).  So J is a
 * HODLR matrix: split the unknowns in halves, recursively,
 *
 *     A = [A11  U1 V2^T]  =  D + [U1  0 ] [0     V2^T]
 *         [U2 V1^T  A22]         [0   U2] [V1^T  0   ],
 *
 * and by Sherman-Morrison-Woodbury, with Yk = Akk^{-1} Uk (the halves'
 * own inverses, recursively) and S = [I  V2^T Y2; V1^T Y1  I],
 *
 *     A^{-1} b = D^{-1} b - [Y1 0; 0 Y2] S^{-1} [V2^T z2; V1^T z1],
 *     z = D^{-1} b.
 *
 * The leaves (at most LEAF rows) are LU-factorized by dgetrf.  Each block
 * is compressed by adaptive cross approximation from its own rows and
 * columns (compress_aca), accepted if a product with a few random vectors
 * confirms it, else by a randomized range finder (a Gaussian-like sketch,
 * QR, and the SVD of the projected block), the sketch grown until it
 * holds OVERSAMPLE singular values below tol times the largest.
 * Cost: O(n^2) to compress (the probes read each off-diagonal entry once
 * per level; the sketch, when it is needed, O(n^2 r)) and O(n r^2 log^2 n)
 * to factor, against 2/3 n^3 for dgetrf; a solve is O(n r log n).  The
 * random numbers come from a fixed seed, so the factorization (and every
 * result) is reproducible.  At 3201 nodes (Lambda = 1e-12) the cross
 * approximation took the Jacobian's setup from 0.10 to 0.06 s and
 * film_guess's factorization of the kernel from 0.077 to 0.043 s, with
 * the same Newton and GMRES iterations; no block was refused. */
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cblas.h>

#include "hodlr.h"
#include "solver_impl.h"

enum { LEAF = 96, FIRST_RANK = 16, OVERSAMPLE = 6 };

typedef struct node {
  size_t lo, m;              /* rows lo .. lo + m - 1                 */
  struct node *left, *right; /* NULL at a leaf                        */
  double *lu;                /* leaf: the LU of its block's transpose */
  lapack_int *piv;
  /* inner: A12 = U1 V2^T (r1 terms), A21 = U2 V1^T (r2 terms); Y1 and
   * Y2 replace U1 and U2 once the halves are factored */
  int r1, r2;
  double *Y1, *V2, *Y2, *V1; /* m1 x r1, m2 x r1, m2 x r2, m1 x r2     */
  double *S;                 /* (r1 + r2)^2, the LU of its transpose  */
  lapack_int *spiv;
} node;

struct ehl_hodlr {
  size_t n;
  node *root;
  int max_rank;
  int sketched; /* blocks whose ACA the probes refused */
};

static void node_free(node *t)
{
  if (!t)
    return;
  node_free(t->left);
  node_free(t->right);
  free(t->lu);
  free(t->piv);
  free(t->Y1);
  free(t->V2);
  free(t->Y2);
  free(t->V1);
  free(t->S);
  free(t->spiv);
  free(t);
}

/* uniform in (-1, 1) from a 64-bit xorshift: a sketch needs no more */
static double next_uniform(uint64_t *state)
{
  uint64_t x = *state;
  x ^= x << 13;
  x ^= x >> 7;
  x ^= x << 17;
  *state = x;
  return (double)(x >> 11) * 0x1p-52 - 1.0;
}

/* Scratch for the sketches, grown as needed (ehl_grow_buffer): malloc'ing
 * them afresh on every call went to mmap beyond 128 KB, and the kernel's
 * zeroing of those pages (clear_page) was 12% of a solve at 3201 nodes.
 * q holds the sketch's orthonormal blocks one after the other, b the
 * rows of B = Q^T C: both only grow at their ends, so a realloc keeps
 * what a larger sketch builds on; buf is each round's work. */
typedef struct {
  double *buf, *q, *b;
  size_t cap, qcap, bcap;
} scratch;

/* The block C of op at (i0, j0), m x k, = U V^T with U m x r and V
 * k x r, r the numerical rank at tol.  *U and *V are malloc'ed (NULL when
 * r = 0).  Returns 0, or -1 on failure.
 *
 * The sketch starts at FIRST_RANK + OVERSAMPLE columns and, while it
 * holds fewer than OVERSAMPLE singular values below tol, grows by as many
 * again: the new columns are orthogonalized against the old (two passes
 * of block Gram-Schmidt and a QR, twice), and only they are applied (C
 * om, Q^T C).  Restarting from scratch with twice the columns, as before, spent
 * the first sketch; and a first sketch large enough for the largest ranks
 * (40 columns) was two to four times the typical rank of the Jacobian's
 * blocks (7 to 18 at 3201 nodes, Lambda = 1e-10), in the two products and
 * more so in the SVD of B, whose cost goes as the sketch's square. */
static int compress(const ehl_hodlr_op *op, size_t i0, size_t m, size_t j0,
                    size_t k, double tol, uint64_t *seed, scratch *w,
                    double **U, double **V, int *rank)
{
  size_t full = m < k ? m : k, s0 = 0, s = FIRST_RANK + OVERSAMPLE;
  *U = *V = NULL;
  *rank = 0;
  for (;;) {
    size_t r = 0, ds;
    double *om, *Qn, *Bn, *Bc, *sv, *Ub, *Vt, *tau, *T;
    if (s > full)
      s = full;
    ds = s - s0;
    /* the new block of Q and of B's rows, then this round's work */
    if (!ehl_grow_buffer(&w->q, &w->qcap, m * s) ||
        !ehl_grow_buffer(&w->b, &w->bcap, s * k) ||
        !(om = ehl_grow_buffer(&w->buf, &w->cap,
                               k * ds + s * ds + s * k + s * k + s * s +
                                   2 * s)))
      return -1;
    Qn = w->q + m * s0;
    Bn = w->b + s0 * k;
    T = om + k * ds;  /* s0 x ds: the projections on the old blocks */
    Bc = T + s * ds;  /* s x k: B, which dgesdd overwrites */
    Vt = Bc + s * k;
    Ub = Vt + s * k;
    sv = Ub + s * s;
    tau = sv + s;
    for (size_t i = 0; i < k * ds; i++)
      om[i] = next_uniform(seed);
    /* Qn = orth((I - Q Q^T) C om), Bn = Qn^T C.  Where C's range is
     * exhausted, columns of the projection are round-off, and the QR
     * completes them with directions of its own, not orthogonal to the
     * old blocks (rank 60 on 62 rows: Q^T Q off I by 0.35, the block off
     * by 0.1): so projection and QR twice */
    op->apply(op->ctx, i0, m, j0, k, om, ds, Qn);
    for (int rep = 0; rep < (s0 > 0 ? 2 : 1); rep++) {
      for (int pass = 0; pass < 2 && s0 > 0; pass++)
        for (size_t b0 = 0, bs = FIRST_RANK + OVERSAMPLE; b0 < s0;
             b0 += bs, bs = b0) {
          /* the old blocks: sizes FIRST_RANK + OVERSAMPLE, then each the
           * sum of those before it (the sketch doubles) */
          const double *Qb = w->q + m * b0;
          if (bs > s0 - b0)
            bs = s0 - b0;
          cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)bs,
                      (int)ds, (int)m, 1.0, Qb, (int)bs, Qn, (int)ds, 0.0, T,
                      (int)ds);
          cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m,
                      (int)ds, (int)bs, -1.0, Qb, (int)bs, T, (int)ds, 1.0,
                      Qn, (int)ds);
        }
      if (LAPACKE_dgeqrf(LAPACK_ROW_MAJOR, (lapack_int)m, (lapack_int)ds, Qn,
                         (lapack_int)ds, tau) != 0 ||
          LAPACKE_dorgqr(LAPACK_ROW_MAJOR, (lapack_int)m, (lapack_int)ds,
                         (lapack_int)ds, Qn, (lapack_int)ds, tau) != 0)
        return -1;
    }
    op->apply_t(op->ctx, i0, m, j0, k, Qn, ds, Bn);
    /* B = Ub diag(sv) Vt: the singular values of C, to the sketch's
     * accuracy */
    memcpy(Bc, w->b, s * k * sizeof *Bc);
    if (LAPACKE_dgesdd(LAPACK_ROW_MAJOR, 'S', (lapack_int)s, (lapack_int)k,
                       Bc, (lapack_int)k, sv, Ub, (lapack_int)s, Vt,
                       (lapack_int)k) != 0)
      return -1;
    while (r < s && sv[r] > tol * sv[0])
      r++;
    if (r + OVERSAMPLE <= s || s == full) {
      if (r > 0) {
        *U = malloc(m * r * sizeof **U);
        *V = malloc(k * r * sizeof **V);
        if (!*U || !*V) {
          free(*U);
          free(*V);
          *U = *V = NULL;
          return -1;
        }
        /* U = Q Ub(:, 1..r) diag(sv), block by block of Q; V = Vt(1..r,
         * :)^T */
        for (size_t j = 0; j < r; j++)
          for (size_t i = 0; i < s; i++)
            Ub[i * s + j] *= sv[j];
        for (size_t b0 = 0, bs = FIRST_RANK + OVERSAMPLE; b0 < s;
             b0 += bs, bs = b0) {
          if (bs > s - b0)
            bs = s - b0;
          cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m,
                      (int)r, (int)bs, 1.0, w->q + m * b0, (int)bs,
                      Ub + b0 * s, (int)s, b0 ? 1.0 : 0.0, *U, (int)r);
        }
        for (size_t i = 0; i < k; i++)
          for (size_t j = 0; j < r; j++)
            (*V)[i * r + j] = Vt[j * k + i];
      }
      *rank = (int)r;
      return 0;
    }
    s0 = s;
    s *= 2; /* the sketch was too small for the rank: as many again */
  }
}

/* Adaptive cross approximation (ACA, partial pivoting): C ~ sum_l u_l
 * v_l^T from r rows and r columns of C itself, O((m + k) r^2) work
 * against the sketch's O(m k r) (both products read the whole block):
 * the Jacobian's block rows are a few rows of the kernel matrix each, so a
 * row or a column costs O(k) or O(m).  The first pivot row is the one
 * nearest the diagonal (where the log kernel and the Jacobian's band
 * corner are largest), each next one the largest entry of the last
 * column; it stops when |u| |v| <= ACA_TOL tol |C|_F (|C|_F estimated from
 * the terms).  ACA is a heuristic (a block's part that its rows and
 * columns never meet is missed), so the result is checked against the
 * block's product with PROBES random vectors and accepted only if that
 * residual is within PROBE_SLACK tol of the product; else the caller
 * sketches the block.  The terms are then recompressed to the sketch's
 * rank rule: QR of both factors, SVD of the small core.  Returns 0
 * (accepted), 1 (not accepted: sketch it) or -1 (failed allocation or
 * LAPACK). */
enum { ACA_MAX_RANK = 64, PROBES = 4 };
#define ACA_TOL 0.1
#define PROBE_SLACK 10.0

static int compress_aca(const ehl_hodlr_op *op, size_t i0, size_t m,
                        size_t j0, size_t k, double tol, uint64_t *seed,
                        scratch *w, double **U, double **V, int *rank)
{
  size_t full = m < k ? m : k, rmax = full < ACA_MAX_RANK ? full : ACA_MAX_RANK;
  size_t r = 0, ip = j0 > i0 ? m - 1 : 0, rk = 0;
  double norm2 = 0.0, *Ua, *Va, *row, *col, *used, *tau, *core, *sv, *Wl,
         *Zt, *om, *Y, *T;
  int rc = 1;
  *U = *V = NULL;
  *rank = 0;
  if (!(Ua = ehl_grow_buffer(&w->buf, &w->cap,
                             rmax * (m + k) + k + 2 * m + rmax +
                                 3 * rmax * rmax + rmax + k * PROBES +
                                 m * PROBES + rmax * PROBES)))
    return -1;
  Va = Ua + rmax * m;  /* the terms: column l of U at Ua + l m, of V at Va + l k */
  row = Va + rmax * k;
  col = row + k;
  used = col + m;      /* 1 where a row was a pivot */
  tau = used + m;
  core = tau + rmax;
  Wl = core + rmax * rmax;
  Zt = Wl + rmax * rmax;
  sv = Zt + rmax * rmax;
  om = sv + rmax;
  Y = om + k * PROBES;
  T = Y + m * PROBES;
  memset(used, 0, m * sizeof *used);
  for (;;) {
    size_t jp = 0;
    double big = 0.0, piv, uu = 0.0, vv = 0.0;
    if (r == rmax)
      return 1; /* no low rank within reach: sketch it */
    op->block(op->ctx, i0 + ip, 1, j0, k, row, k);
    for (size_t l = 0; l < r; l++)
      cblas_daxpy((int)k, -Ua[l * m + ip], Va + l * k, 1, row, 1);
    used[ip] = 1.0;
    for (size_t j = 0; j < k; j++)
      if (fabs(row[j]) > big) {
        big = fabs(row[j]);
        jp = j;
      }
    if (!(big > 0.0)) {
      /* this row is exhausted: try the next unused one, and stop when
       * there is none (the probes judge the result) */
      size_t next = m;
      if (!isfinite(big))
        return 1;
      for (size_t i = 0; i < m; i++)
        if (!used[i]) {
          next = i;
          break;
        }
      if (next == m || ++rk > 2)
        break;
      ip = next;
      continue;
    }
    rk = 0;
    piv = row[jp];
    op->block(op->ctx, i0, m, j0 + jp, 1, col, 1);
    for (size_t l = 0; l < r; l++)
      cblas_daxpy((int)m, -Va[l * k + jp], Ua + l * m, 1, col, 1);
    for (size_t j = 0; j < k; j++)
      Va[r * k + j] = row[j] / piv;
    memcpy(Ua + r * m, col, m * sizeof *col);
    uu = cblas_ddot((int)m, col, 1, col, 1);
    vv = cblas_ddot((int)k, Va + r * k, 1, Va + r * k, 1);
    for (size_t l = 0; l < r; l++)
      norm2 += 2.0 * cblas_ddot((int)m, Ua + l * m, 1, col, 1) *
               cblas_ddot((int)k, Va + l * k, 1, Va + r * k, 1);
    norm2 += uu * vv;
    r++;
    if (!isfinite(norm2))
      return 1;
    if (uu * vv <= ACA_TOL * ACA_TOL * tol * tol * norm2)
      break;
    /* the next pivot: the largest entry of this column among unused rows */
    big = -1.0;
    for (size_t i = 0; i < m; i++)
      if (!used[i] && fabs(col[i]) > big) {
        big = fabs(col[i]);
        ip = i;
      }
    if (big < 0.0)
      break; /* every row was a pivot: C is exact */
  }
  if (r > 0) {
    /* recompress: Ua = Qu Ru, Va = Qv Rv, Ru Rv^T = W diag(sv) Z^T */
    size_t keep = 0;
    if (LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)r, Ua,
                       (lapack_int)m, tau) != 0)
      return -1;
    memset(core, 0, r * r * sizeof *core);
    for (size_t j = 0; j < r; j++) /* core = Ru (col major, upper) */
      for (size_t i = 0; i <= j; i++)
        core[j * r + i] = Ua[j * m + i];
    if (LAPACKE_dorgqr(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)r,
                       (lapack_int)r, Ua, (lapack_int)m, tau) != 0 ||
        LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)k, (lapack_int)r, Va,
                       (lapack_int)k, tau) != 0)
      return -1;
    /* core <- Ru Rv^T (Rv upper, in Va's top r rows) */
    cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasTrans,
                CblasNonUnit, (int)r, (int)r, 1.0, Va, (int)k, core, (int)r);
    if (LAPACKE_dorgqr(LAPACK_COL_MAJOR, (lapack_int)k, (lapack_int)r,
                       (lapack_int)r, Va, (lapack_int)k, tau) != 0 ||
        LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'S', (lapack_int)r, (lapack_int)r,
                       core, (lapack_int)r, sv, Wl, (lapack_int)r, Zt,
                       (lapack_int)r) != 0)
      return -1;
    while (keep < r && sv[keep] > tol * sv[0])
      keep++;
    if (keep > 0) {
      *U = malloc(m * keep * sizeof **U);
      *V = malloc(k * keep * sizeof **V);
      if (!*U || !*V) {
        rc = -1;
        goto done;
      }
      for (size_t j = 0; j < keep; j++) /* W diag(sv), column j */
        cblas_dscal((int)r, sv[j], Wl + j * r, 1);
      /* U (row major m x keep) = Qu W: its transpose, keep x m col major */
      cblas_dgemm(CblasColMajor, CblasTrans, CblasTrans, (int)keep, (int)m,
                  (int)r, 1.0, Wl, (int)r, Ua, (int)m, 0.0, *U, (int)keep);
      /* V (row major k x keep) = Qv Z: Z^T's rows are Zt's (col major) */
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasTrans, (int)keep, (int)k,
                  (int)r, 1.0, Zt, (int)r, Va, (int)k, 0.0, *V, (int)keep);
    }
    r = keep;
  }
  /* the probes: Y = C om against U (V^T om) */
  {
    double ey = 0.0, yy = 0.0;
    for (size_t i = 0; i < k * PROBES; i++)
      om[i] = next_uniform(seed);
    op->apply(op->ctx, i0, m, j0, k, om, PROBES, Y);
    for (size_t i = 0; i < m * PROBES; i++)
      yy += Y[i] * Y[i];
    if (r > 0) {
      cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)r, PROBES,
                  (int)k, 1.0, *V, (int)r, om, PROBES, 0.0, T, PROBES);
      cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m, PROBES,
                  (int)r, -1.0, *U, (int)r, T, PROBES, 1.0, Y, PROBES);
    }
    for (size_t i = 0; i < m * PROBES; i++)
      ey += Y[i] * Y[i];
    rc = isfinite(ey) && ey <= PROBE_SLACK * PROBE_SLACK * tol * tol * yy
             ? 0
             : 1;
  }
done:
  if (rc != 0) {
    free(*U);
    free(*V);
    *U = *V = NULL;
    return rc;
  }
  *rank = (int)r;
  return 0;
}

/* B (m x nrhs, row major, rows ldb apart) <- A^{-1} B, lu the LU of A^T:
 * dgetrf on A's row-major storage read as column major (LAPACKE's row-major
 * calls transposed A on every solve, and the preconditioner solves once
 * per GMRES iteration).  One right-hand side is a column already; more
 * (the factorization's) are transposed into a column-major copy and back. */
static int lu_solve(const double *lu, const lapack_int *piv, size_t m,
                    double *B, size_t nrhs, size_t ldb)
{
  double *w;
  int rc;
  if (nrhs == 1 && ldb == 1)
    return LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)m, 1, lu,
                               (lapack_int)m, piv, B, (lapack_int)m) == 0
               ? 0
               : -1;
  if (!(w = malloc(m * nrhs * sizeof *w)))
    return -1;
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < nrhs; j++)
      w[j * m + i] = B[i * ldb + j];
  rc = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'T', (lapack_int)m,
                           (lapack_int)nrhs, lu, (lapack_int)m, piv, w,
                           (lapack_int)m) != 0
           ? -1
           : 0;
  for (size_t i = 0; i < m && rc == 0; i++)
    for (size_t j = 0; j < nrhs; j++)
      B[i * ldb + j] = w[j * m + i];
  free(w);
  return rc;
}

/* B (t->m x nrhs, row major, ldb) <- A_t^{-1} B */
static int node_solve(const node *t, double *B, size_t nrhs, size_t ldb)
{
  size_t m1, m2;
  int r;
  double *T, *top, *bot;
  if (!t->left)
    return lu_solve(t->lu, t->piv, t->m, B, nrhs, ldb);
  m1 = t->left->m;
  m2 = t->right->m;
  top = B;
  bot = B + m1 * ldb;
  if (node_solve(t->left, top, nrhs, ldb) || node_solve(t->right, bot, nrhs, ldb))
    return -1;
  r = t->r1 + t->r2;
  if (r == 0)
    return 0;
  T = malloc((size_t)r * nrhs * sizeof *T);
  if (!T)
    return -1;
  /* T = [V2^T z2; V1^T z1] */
  if (t->r1)
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, t->r1, (int)nrhs,
                (int)m2, 1.0, t->V2, t->r1, bot, (int)ldb, 0.0, T,
                (int)nrhs);
  if (t->r2)
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, t->r2, (int)nrhs,
                (int)m1, 1.0, t->V1, t->r2, top, (int)ldb, 0.0,
                T + (size_t)t->r1 * nrhs, (int)nrhs);
  if (lu_solve(t->S, t->spiv, (size_t)r, T, nrhs, nrhs) != 0) {
    free(T);
    return -1;
  }
  /* z1 -= Y1 w1, z2 -= Y2 w2 */
  if (t->r1)
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m1,
                (int)nrhs, t->r1, -1.0, t->Y1, t->r1, T, (int)nrhs, 1.0, top,
                (int)ldb);
  if (t->r2)
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m2,
                (int)nrhs, t->r2, -1.0, t->Y2, t->r2,
                T + (size_t)t->r1 * nrhs, (int)nrhs, 1.0, bot, (int)ldb);
  free(T);
  return 0;
}

/* A block by ACA if its probes accept it, else by the sketch */
static int compress_block(ehl_hodlr *h, const ehl_hodlr_op *op, size_t i0,
                          size_t m, size_t j0, size_t k, double tol,
                          uint64_t *seed, scratch *w, double **U, double **V,
                          int *rank)
{
  int rc = compress_aca(op, i0, m, j0, k, tol, seed, w, U, V, rank);
  if (rc <= 0)
    return rc;
  h->sketched++;
  return compress(op, i0, m, j0, k, tol, seed, w, U, V, rank);
}

static node *node_factor(ehl_hodlr *h, const ehl_hodlr_op *op, size_t lo,
                         size_t m, double tol, uint64_t *seed, scratch *w)
{
  size_t m1, m2, r;
  node *t = calloc(1, sizeof *t);
  if (!t)
    return NULL;
  t->lo = lo;
  t->m = m;
  if (m <= LEAF) {
    t->lu = malloc(m * m * sizeof *t->lu);
    t->piv = malloc(m * sizeof *t->piv);
    if (!t->lu || !t->piv)
      goto fail;
    op->block(op->ctx, lo, m, lo, m, t->lu, m);
    if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)m,
                            t->lu, (lapack_int)m, t->piv) != 0) /* A^T */
      goto fail;
    return t;
  }
  m1 = m / 2;
  m2 = m - m1;
  t->left = node_factor(h, op, lo, m1, tol, seed, w);
  t->right = node_factor(h, op, lo + m1, m2, tol, seed, w);
  if (!t->left || !t->right)
    goto fail;
  /* A12 = U1 V2^T, A21 = U2 V1^T; Yk = Akk^{-1} Uk in place */
  if (compress_block(h, op, lo, m1, lo + m1, m2, tol, seed, w, &t->Y1,
                     &t->V2, &t->r1) ||
      compress_block(h, op, lo + m1, m2, lo, m1, tol, seed, w, &t->Y2,
                     &t->V1, &t->r2))
    goto fail;
  if (t->r1 > h->max_rank)
    h->max_rank = t->r1;
  if (t->r2 > h->max_rank)
    h->max_rank = t->r2;
  if ((t->r1 && node_solve(t->left, t->Y1, (size_t)t->r1, (size_t)t->r1)) ||
      (t->r2 && node_solve(t->right, t->Y2, (size_t)t->r2, (size_t)t->r2)))
    goto fail;
  r = (size_t)(t->r1 + t->r2);
  if (r == 0)
    return t;
  t->S = calloc(r * r, sizeof *t->S);
  t->spiv = malloc(r * sizeof *t->spiv);
  if (!t->S || !t->spiv)
    goto fail;
  for (size_t i = 0; i < r; i++)
    t->S[i * r + i] = 1.0;
  /* S = [I  V2^T Y2; V1^T Y1  I] */
  if (t->r1 && t->r2) {
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, t->r1, t->r2,
                (int)m2, 1.0, t->V2, t->r1, t->Y2, t->r2, 0.0,
                t->S + t->r1, (int)r);
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, t->r2, t->r1,
                (int)m1, 1.0, t->V1, t->r2, t->Y1, t->r1, 0.0,
                t->S + (size_t)t->r1 * r, (int)r);
  }
  if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)r, (lapack_int)r,
                          t->S, (lapack_int)r, t->spiv) != 0) /* S^T */
    goto fail;
  return t;
fail:
  node_free(t);
  return NULL;
}

ehl_hodlr *ehl_hodlr_factor_op(size_t n, const ehl_hodlr_op *op, double tol)
{
  uint64_t seed = 0x9e3779b97f4a7c15ULL;
  scratch w = {NULL, NULL, NULL, 0, 0, 0};
  ehl_hodlr *h = calloc(1, sizeof *h);
  if (!h || n == 0)
    goto fail;
  h->n = n;
  h->root = node_factor(h, op, 0, n, tol, &seed, &w);
  free(w.buf);
  free(w.q);
  free(w.b);
  if (!h->root)
    goto fail;
  return h;
fail:
  free(h);
  return NULL;
}

/* ---- a dense row-major matrix as an operator ------------------------ */

typedef struct {
  const double *a;
  size_t lda;
} dense_op;

static void dense_block(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                        double *out, size_t ldo)
{
  const dense_op *d = ctx;
  for (size_t i = 0; i < m; i++)
    memcpy(out + i * ldo, d->a + (i0 + i) * d->lda + j0, k * sizeof *out);
}

static void dense_apply(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                        const double *X, size_t s, double *Y)
{
  const dense_op *d = ctx;
  cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)m, (int)s,
              (int)k, 1.0, d->a + i0 * d->lda + j0, (int)d->lda, X, (int)s,
              0.0, Y, (int)s);
}

static void dense_apply_t(void *ctx, size_t i0, size_t m, size_t j0,
                          size_t k, const double *Q, size_t s, double *B)
{
  const dense_op *d = ctx;
  cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)s, (int)k,
              (int)m, 1.0, Q, (int)s, d->a + i0 * d->lda + j0, (int)d->lda,
              0.0, B, (int)k);
}

ehl_hodlr *ehl_hodlr_factor(size_t n, const double *a, size_t lda,
                            double tol)
{
  dense_op d = {a, lda};
  ehl_hodlr_op op = {&d, dense_block, dense_apply, dense_apply_t};
  return ehl_hodlr_factor_op(n, &op, tol);
}

int ehl_hodlr_solve(const ehl_hodlr *h, double *b)
{
  return h ? node_solve(h->root, b, 1, 1) : -1;
}

int ehl_hodlr_max_rank(const ehl_hodlr *h) { return h ? h->max_rank : 0; }

int ehl_hodlr_sketched(const ehl_hodlr *h) { return h ? h->sketched : 0; }

void ehl_hodlr_free(ehl_hodlr *h)
{
  if (!h)
    return;
  node_free(h->root);
  free(h);
}
