/* hodlr.h -- a hierarchical off-diagonal low-rank (HODLR) factorization of
 * a dense matrix: the preconditioner of the graded grid's Jacobian, whose
 * LU costs O(n^3) (hodlr.c says why the Jacobian compresses). */
#ifndef EHL_HODLR_H
#define EHL_HODLR_H

#include <stddef.h>

typedef struct ehl_hodlr ehl_hodlr;

/* A matrix known by its blocks: rows i0 .. i0+m-1, columns j0 .. j0+k-1.
 * block writes the block (row major, rows ldo apart); apply computes
 * Y = A_blk X (X k x s, Y m x s); apply_t computes B = Q^T A_blk (Q m x s,
 * B s x k), all row major and contiguous.  The compression uses only the
 * products, the leaves only block: a matrix that is cheaper to apply than
 * to store (the Jacobian: a kernel matrix times a banded one) is never
 * formed. */
typedef struct {
  void *ctx;
  void (*block)(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                double *out, size_t ldo);
  void (*apply)(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                const double *X, size_t s, double *Y);
  void (*apply_t)(void *ctx, size_t i0, size_t m, size_t j0, size_t k,
                  const double *Q, size_t s, double *B);
} ehl_hodlr_op;

/* Factor the n x n matrix of op, as ehl_hodlr_factor does. */
ehl_hodlr *ehl_hodlr_factor_op(size_t n, const ehl_hodlr_op *op, double tol);

/* Factor the n x n row-major matrix a (rows lda apart; not modified): each
 * off-diagonal block is compressed to relative accuracy tol of its largest
 * singular value, and the whole is inverted by nested Sherman-Morrison-
 * Woodbury updates of LU-factorized diagonal leaves.  Returns NULL on a
 * failed allocation or a singular leaf or update. */
ehl_hodlr *ehl_hodlr_factor(size_t n, const double *a, size_t lda,
                            double tol);

/* b <- A^{-1} b, approximately (to about tol times the condition).
 * Returns 0, or -1 on a LAPACK failure. */
int ehl_hodlr_solve(const ehl_hodlr *h, double *b);

/* The largest rank of the compressed blocks (diagnostics, tests). */
int ehl_hodlr_max_rank(const ehl_hodlr *h);

/* How many blocks the randomized sketch compressed, their cross
 * approximation refused by its probes (diagnostics, tests). */
int ehl_hodlr_sketched(const ehl_hodlr *h);

void ehl_hodlr_free(ehl_hodlr *h);

#endif
