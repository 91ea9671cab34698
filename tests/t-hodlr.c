/* t-hodlr.c -- the HODLR factorization of hodlr.c and the preconditioner
 * built on it (precond.c).
 *
 *  (a) exp(-|x_i - x_j|) on any nodes is semiseparable: every block off
 *      the diagonal has rank exactly 1.  HODLR must find rank 1 and solve
 *      as LAPACK's dgesv does, to round-off, every block by the cross
 *      approximation.  With one entry added where the cross approximation
 *      cannot see it, its probes must refuse it: rank 2, by the sketch.
 *  (b) the log kernel matrix of graded.c (plus a diagonal shift) on the
 *      graded nodes of Lambda = 1e-8: the blocks touch, yet their rank at
 *      1e-10 stays far below the block size, and the solve agrees with
 *      dgesv to the compression's accuracy times the condition; the cross
 *      approximation compresses every block.
 *  (c) the solver's Jacobian at Lambda = 1e-4, 1e-8 and 1e-12 (graded,
 *      1601 nodes): the preconditioner is the HODLR one, and J M^{-1} b
 *      returns b to 1e-6 per row (measured 2e-8 to 5e-8; GMRES then needs a
 *      step or two), checked by the
 *      direct O(n^2) product with the dense Jacobian.
 *  (d) ehl_compute at Lambda = 1e-8, n = 2400, with the HODLR and with the
 *      LU preconditioner (precond_hodlr = 0): c, A and B agree within a
 *      tenth of their bars (both solve the same discrete system to the
 *      Newton tolerance).
 *  (e) n I + U V^T with U, V n x 60 of uniform random entries: every
 *      block off the diagonal at least 60 wide has rank exactly 60; HODLR
 *      must find rank 60 and solve as dgesv does, to round-off.  With one
 *      entry the cross approximation misses, the top blocks go to the
 *      sketch, whose rank 61 is more than its first 22 columns hold: it
 *      must grow twice (22, 44, then capped by the block). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hodlr.h"
#include "jacobian.h"
#include "solver_impl.h"
#include "tap.h"

/* max |x - y| / max |y| */
static double rel_diff(size_t n, const double *x, const double *y)
{
  double d = 0.0, m = 0.0;
  for (size_t i = 0; i < n; i++) {
    d = fmax(d, fabs(x[i] - y[i]));
    m = fmax(m, fabs(y[i]));
  }
  return d / m;
}

/* x = A^{-1} b by HODLR and by dgesv; returns their relative difference,
 * the HODLR's largest rank in *rank and in *sketched how many blocks it
 * compressed by the sketch (their cross approximation refused) */
static int sketched_blocks;
static double against_dgesv(size_t n, const double *a, double tol,
                            int *rank)
{
  double *lu = malloc(n * n * sizeof *lu), *x = malloc(n * sizeof *x),
         *y = malloc(n * sizeof *y), d = INFINITY;
  lapack_int *piv = malloc(n * sizeof *piv);
  ehl_hodlr *h = ehl_hodlr_factor(n, a, n, tol);
  *rank = -1;
  if (lu && x && y && piv && h) {
    for (size_t i = 0; i < n; i++)
      x[i] = y[i] = cos(0.37 * (double)i) + 0.25;
    memcpy(lu, a, n * n * sizeof *lu);
    if (ehl_hodlr_solve(h, x) == 0 &&
        LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 1, lu, (lapack_int)n,
                      piv, y, 1) == 0)
      d = rel_diff(n, x, y);
    *rank = ehl_hodlr_max_rank(h);
  }
  sketched_blocks = h ? ehl_hodlr_sketched(h) : -1;
  ehl_hodlr_free(h);
  free(lu);
  free(x);
  free(y);
  free(piv);
  return d;
}

static void semiseparable(void)
{
  size_t n = 1000;
  double *a = malloc(n * n * sizeof *a), *x = malloc(n * sizeof *x), d;
  int rank;
  for (size_t i = 0; i < n; i++) /* uneven nodes: x_i = i + sin(i) / 2 */
    x[i] = (double)i / 50 + 0.01 * sin((double)i);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      a[i * n + j] = exp(-fabs(x[i] - x[j])) + (i == j ? 1.0 : 0.0);
  d = against_dgesv(n, a, 1e-13, &rank);
  ok(rank == 1 && d < 1e-12 && sketched_blocks == 0,
     "exp(-|x - y|) + I, n = %zu: off-diagonal rank %d (exactly 1), HODLR "
     "against dgesv %.1e < 1e-12 (round-off), %d blocks sketched (0: the "
     "cross approximation's probes accept every block)", n, rank, d,
     sketched_blocks);
  /* one entry in the middle of the top right block, whose rows and columns
   * the cross approximation (pivots next to the diagonal, the rest exact
   * after one term) never visits: its probes must see the miss, and the
   * sketch take the block */
  a[250 * n + 750] += 1.0;
  d = against_dgesv(n, a, 1e-13, &rank);
  ok(rank == 2 && d < 1e-12 && sketched_blocks >= 1,
     "the same plus 1 at (250, 750): rank %d (exactly 2), against dgesv %.1e "
     "< 1e-12, %d block(s) sketched (>= 1: the probes refused the cross "
     "approximation that missed the entry)", rank, d, sketched_blocks);
  free(a);
  free(x);
}

/* uniform in [-1, 1) from a 64-bit LCG: reproducible test data */
static double lcg(unsigned long long *state)
{
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*state >> 11) * 0x1p-52 - 1.0;
}

static void growing_sketch(void)
{
  enum { R = 60 };
  size_t n = 1000;
  double *a = calloc(n * n, sizeof *a), *U = malloc(n * R * sizeof *U),
         *V = malloc(n * R * sizeof *V), d = INFINITY;
  unsigned long long seed = 12345;
  int rank = -1;
  if (a && U && V) {
    for (size_t i = 0; i < n * R; i++) {
      U[i] = lcg(&seed);
      V[i] = lcg(&seed);
    }
    for (size_t i = 0; i < n; i++) {
      for (size_t j = 0; j < n; j++) {
        double sum = 0.0;
        for (int k = 0; k < R; k++)
          sum += U[i * R + k] * V[j * R + k];
        a[i * n + j] = sum;
      }
      a[i * n + i] += (double)n;
    }
    d = against_dgesv(n, a, 1e-13, &rank);
  }
  ok(rank == R && d < 1e-12,
     "n I + U V^T, n = %zu, U and V %d columns: off-diagonal rank %d "
     "(exactly %d), HODLR against dgesv %.1e < 1e-12 (round-off), %d "
     "blocks sketched", n, R, rank, R, d, sketched_blocks);
  /* an entry the cross approximation misses (a row and a column none of
   * its pivots meet) leaves the block to the sketch, which must grow past
   * its first 22 columns to rank 61 */
  rank = -1;
  d = INFINITY;
  if (a) {
    a[250 * n + 750] += 100.0;
    d = against_dgesv(n, a, 1e-13, &rank);
  }
  ok(rank == R + 1 && d < 1e-12 && sketched_blocks >= 1,
     "the same plus 100 at (250, 750): rank %d (exactly %d, past the first "
     "sketch of 22), against dgesv %.1e < 1e-12, %d block(s) sketched (>= 1)",
     rank, R + 1, d, sketched_blocks);
  free(a);
  free(U);
  free(V);
}

static void log_kernel(void)
{
  ehl_grid_spec g = {0};
  size_t N = 2000, n = N + 1;
  g.model = ehl_model_of(EHL_THICK);
  double *x = malloc(n * sizeof *x), *a = malloc(n * n * sizeof *a), d;
  int rank;
  g.Lambda = 1e-8;
  g.Lh = 1.0;
  g.x_min = -16;
  g.x_max = 16;
  g.N = N;
  if (ehl_grid_graded(&g, x) || ehl_hat_kernel_matrix(n, x, a)) {
    ok(0, "log kernel: graded nodes and kernel matrix");
    return;
  }
  /* -K is positive on these scales; the shift keeps the test about the
   * compression, not about K's conditioning */
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < n; j++)
      a[i * n + j] = -a[i * n + j];
    a[i * n + i] += 0.1;
  }
  d = against_dgesv(n, a, 1e-10, &rank);
  ok(rank > 1 && rank <= 40 && d < 1e-7 && sketched_blocks == 0,
     "log kernel on %zu graded nodes (Lambda = 1e-8): largest rank %d <= 40 "
     "of blocks up to %zu wide, HODLR at 1e-10 against dgesv %.1e < 1e-7, "
     "every block by cross approximation (%d sketched)",
     n, rank, n / 2, d, sketched_blocks);
  free(x);
  free(a);
}

static void jacobian(double Lambda)
{
  ehl_options o;
  ehl_solver *s = NULL;
  ehl_result r;
  size_t N;
  double *J = NULL, *b = NULL, *v = NULL, *Jv = NULL, d = INFINITY;
  int used = 0, rc;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_GRADED;
  o.tuning.n = 1600;
  o.driver.max_n = 1600;
  rc = ehl_solver_create(&o, Lambda, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(s, Lambda, 0.0, &r);
  if (rc != EHL_SUCCESS) {
    ok(0, "Lambda = %g: the solve on 1601 graded nodes (status %d)", Lambda,
       rc);
    ehl_solver_free(s);
    return;
  }
  N = s->n + 1;
  J = malloc(N * N * sizeof *J);
  b = malloc(N * sizeof *b);
  v = malloc(N * sizeof *v);
  Jv = malloc(N * sizeof *Jv);
  if (J && b && v && Jv) {
    const double *u = N_VGetArrayPointer(s->u);
    s->pc.factored = 0;
    if (ehl_precond_setup(s, u) == 0) {
      used = s->pc.hodlr != NULL;
      ehl_dense_jacobian(s, u, J);
      for (size_t i = 0; i < N; i++)
        b[i] = v[i] = sin(0.11 * (double)i) + 0.5;
      if (ehl_precond_solve(s, u, v) == 0) {
        for (size_t i = 0; i < N; i++) { /* J v, the direct product */
          double sum = 0.0;
          for (size_t j = 0; j < N; j++)
            sum += J[i * N + j] * v[j];
          Jv[i] = sum;
        }
        /* row by row, relative to each row's scale (the rows' sizes
         * span many decades) */
        d = 0.0;
        for (size_t i = 0; i < N; i++) {
          double big = 0.0;
          for (size_t j = 0; j < N; j++)
            big = fmax(big, fabs(J[i * N + j] * v[j]));
          d = fmax(d, fabs(Jv[i] - b[i]) / fmax(big, fabs(b[i])));
        }
      }
    }
  }
  ok(used && d < 1e-6,
     "Lambda = %g, %zu graded nodes: HODLR preconditioner (%s, largest "
     "rank %d), J M^-1 b = b to %.1e < 1e-6 per row", Lambda, N - 1,
     used ? "used" : "NOT used", ehl_hodlr_max_rank(s->pc.hodlr), d);
  free(J);
  free(b);
  free(v);
  free(Jv);
  ehl_solver_free(s);
}

static void same_solution(void)
{
  ehl_result r[2];
  int rc[2];
  for (int h = 0; h < 2; h++) {
    ehl_options o;
    ehl_options_default(&o);
    o.tuning.grid = EHL_GRID_GRADED;
    o.tuning.n = 2400;
    o.tuning.precond_hodlr = h;
    rc[h] = ehl_compute(&o, 1e-8, 0.0, &r[h]);
  }
  for (int q = 0; q < 3; q++) {
    const ehl_estimate *a = q == 0 ? &r[0].c : q == 1 ? &r[0].A : &r[0].B;
    const ehl_estimate *b = q == 0 ? &r[1].c : q == 1 ? &r[1].A : &r[1].B;
    double diff = fabs(a->value - b->value);
    ok(rc[0] == EHL_SUCCESS && rc[1] == EHL_SUCCESS && a->error > 0 &&
           diff <= 0.1 * a->error,
       "Lambda = 1e-8, n = 2400: %s by LU %.15g, by HODLR %.15g: difference "
       "%.1e <= a tenth of the bar %.1e (status %d, %d)",
       q == 0 ? "c" : q == 1 ? "A" : "B", a->value, b->value, diff,
       a->error, rc[0], rc[1]);
  }
}

int main(void)
{
  semiseparable();
  growing_sketch();
  log_kernel();
  jacobian(1e-4);
  jacobian(1e-8);
  jacobian(1e-12);
  same_solution();
  return tap_done();
}
