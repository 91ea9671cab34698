/* coarse.c -- two-level correction of the banded preconditioner (thick).
 *
 * The band of precond.c keeps the kernel's near field only.  What it
 * misses lives on the contact: the eigenvalues of B^-1 J that stay away
 * from 1 belong to modes a few tenths of the contact wide (at Lambda =
 * 1e-2, n = 1024: 17 with |lambda - 1| > 0.5, the farthest at 1.7).  A
 * coarse space of m piecewise-linear hats on the contact nodes, with the
 * Galerkin operator Jc = R J P (R = P^T, c and the load row kept), removes
 * them: the multiplicative correction
 *
 *     z = Q r + B^-1 (r - J Q r),   Q = P Jc^-1 R,
 *
 * puts every eigenvalue within 0.32 of 1 there (m = 64), at one extra J*v
 * (one convolution) per application.
 *
 * A warm 5% step at n = 2^18 then takes 14 Krylov iterations instead of
 * 84 (t-coarse, ehl-bench's preconditioner table).
 *
 * Jc is assembled from the band's own row derivatives (Fp, Fh of
 * ehl_row_derivatives) and the deflection of each hat, K P, which depends
 * on the grid alone and is computed once per solver: one convolution on
 * the uniform grid, where the hats are translates of one (K is Toeplitz),
 * m on the clustered grid. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver_impl.h"

void ehl_coarse_free(ehl_coarse *cs)
{
  free(cs->node);
  free(cs->kp);
  free(cs->rowd);
  free(cs->jc);
  free(cs->ipiv);
  free(cs->t);
  free(cs->z);
  free(cs->jz);
  memset(cs, 0, sizeof *cs);
}

/* Weight of hat a (coarse node node[a + 1]) at fine node i. */
static double hat(const ehl_solver *s, const ehl_coarse *cs, int a, size_t i)
{
  size_t l = cs->node[a], c = cs->node[a + 1], r = cs->node[a + 2];
  const double *x = s->x;
  if (i <= l || i >= r)
    return 0.0;
  return i <= c ? (x[i] - x[l]) / (x[c] - x[l]) : (x[r] - x[i]) / (x[r] - x[c]);
}

int ehl_coarse_plan(ehl_solver *s, double xa, double xb, int m)
{
  ehl_coarse *cs = &s->coarse;
  size_t n = s->n, ia = 0, ib, span;
  memset(cs, 0, sizeof *cs);
  if (m < 2 || !s->conv || n < 16)
    return EHL_SUCCESS;
  while (ia + 1 < n && s->x[ia] < xa)
    ia++;
  ib = ia;
  while (ib + 1 < n && s->x[ib + 1] <= xb)
    ib++;
  if (ia < 2)
    ia = 2;
  if (ib + 3 > n)
    ib = n - 3;
  if (ib <= ia + 4)
    return EHL_SUCCESS; /* no contact to speak of: band alone */
  span = ib - ia;
  if ((size_t)m > span / 2)
    m = (int)(span / 2);
  cs->m = m;
  cs->node = malloc((size_t)(m + 2) * sizeof(size_t));
  if (!cs->node)
    return EHL_ENOMEM;
  if (!s->iu) {
    /* uniform grid: equal strides, so every hat is a translate of one and
     * K P is one deflection read at offsets (Toeplitz K) */
    size_t r = span / (size_t)(m - 1);
    if (ia < r + 1)
      ia = r + 1;
    if (ia + (size_t)(m - 1) * r + r + 2 > n || r < 1) {
      free(cs->node);
      memset(cs, 0, sizeof *cs);
      return EHL_SUCCESS;
    }
    for (int a = 0; a <= m + 1; a++)
      cs->node[a] = ia - r + (size_t)a * r;
    cs->stride = r;
  } else {
    for (int a = 0; a < m; a++)
      cs->node[a + 1] =
          ia + (size_t)llround((double)a * (double)span / (m - 1));
    /* the end hats fall to zero one coarse spacing beyond, inside
     * 1..n-2 */
    size_t d0 = cs->node[2] - cs->node[1], d1 = cs->node[m] - cs->node[m - 1];
    cs->node[0] = cs->node[1] > d0 + 1 ? cs->node[1] - d0 : 1;
    cs->node[m + 1] = cs->node[m] + d1 <= n - 2 ? cs->node[m] + d1 : n - 2;
  }
  cs->rlo = cs->node[0] + 1;
  cs->rhi = cs->node[m + 1] - 1;
  cs->klo = cs->rlo - 2;
  cs->khi = cs->rhi + 1;
  cs->nk = cs->khi - cs->klo + 1;
  /* the translate's deflection is read at i - node[a+1] in -nk..nk */
  if (cs->stride && (n / 2 < cs->nk + 2 * cs->stride ||
                     n / 2 + cs->nk + 2 * cs->stride >= n))
    cs->stride = 0;
  cs->kp = malloc((cs->stride ? n : cs->nk * (size_t)m) * sizeof(double));
  cs->rowd = malloc((cs->rhi - cs->rlo + 1) * 7 * sizeof(double));
  cs->jc = malloc((size_t)(m + 1) * (size_t)(m + 1) * sizeof(double));
  cs->ipiv = malloc((size_t)(m + 1) * sizeof(int));
  cs->t = malloc((size_t)(m + 1) * sizeof(double));
  cs->z = malloc((n + 1) * sizeof(double));
  cs->jz = malloc((n + 1) * sizeof(double));
  if (!cs->kp || !cs->rowd || !cs->jc || !cs->ipiv || !cs->t || !cs->z ||
      !cs->jz) {
    ehl_coarse_free(cs);
    return EHL_ENOMEM;
  }
  cs->kp_ready = 0;
  return EHL_SUCCESS;
}

/* K P on rows klo..khi: one deflection per hat, or of one translate on
 * the uniform grid (grid only, once). */
static int coarse_kp(ehl_solver *s)
{
  ehl_coarse *cs = &s->coarse;
  size_t n = s->n;
  if (ehl_budget_spend(s))
    return 1;
  if (cs->stride) {
    size_t c = n / 2, r = cs->stride;
    memset(cs->z, 0, (n + 1) * sizeof(double));
    for (size_t k = 1; k < r; k++)
      cs->z[c - k] = cs->z[c + k] = (double)(r - k) / (double)r;
    cs->z[c] = 1.0;
    ehl_deflection(s, cs->z, cs->kp);
    s->jv_evals++; /* a convolution, counted with the J*v products */
  } else
    for (int a = 0; a < cs->m; a++) {
      if (a > 0 && ehl_budget_spend(s))
        return 1;
      memset(cs->z, 0, (n + 1) * sizeof(double));
      for (size_t i = cs->node[a] + 1; i < cs->node[a + 2]; i++)
        cs->z[i] = hat(s, cs, a, i);
      ehl_deflection(s, cs->z, cs->jz);
      memcpy(cs->kp + (size_t)a * cs->nk, cs->jz + cs->klo,
             cs->nk * sizeof(double));
      s->jv_evals++;
    }
  /* coarse_apply relies on z being zero off the hats' support */
  memset(cs->z, 0, (n + 1) * sizeof(double));
  cs->kp_ready = 1;
  return 0;
}


/* (K hat_a) at fine node i, klo <= i <= khi. */
static double kp_at(const ehl_solver *s, const ehl_coarse *cs, int a,
                    size_t i)
{
  if (cs->stride)
    return cs->kp[s->n / 2 + i - cs->node[a + 1]];
  return cs->kp[(size_t)a * cs->nk + i - cs->klo];
}

void ehl_coarse_store_row(ehl_solver *s, size_t i, const double Fp[3],
                          const double Fh[4])
{
  ehl_coarse *cs = &s->coarse;
  double *d;
  if (!cs->m || i < cs->rlo || i > cs->rhi)
    return;
  d = cs->rowd + (i - cs->rlo) * 7;
  memcpy(d, Fp, 3 * sizeof(double));
  memcpy(d + 3, Fh, 4 * sizeof(double));
}

int ehl_coarse_setup(ehl_solver *s)
{
  ehl_coarse *cs = &s->coarse;
  int m = cs->m;
  lapack_int M = m + 1;
  cs->factored = 0;
  if (!m || cs->off)
    return 0;
  if (!cs->kp_ready && coarse_kp(s))
    return 1;
  memset(cs->jc, 0, (size_t)M * (size_t)M * sizeof(double));
  for (int b = 0; b <= m; b++) {
    double *col = cs->jc + (size_t)b * (size_t)M, *jp = cs->jz, load = 0.0;
    /* (J P_b)[i] on the rows of the hats' support ... */
    for (size_t i = cs->rlo; i <= cs->rhi; i++) {
      const double *d = cs->rowd + (i - cs->rlo) * 7;
      double jv = 0.0;
      for (int k = 0; k < 4; k++) {
        long mm = (long)i - 2 + k;
        if (d[3 + k] == 0.0 || mm < 0)
          continue;
        /* dh = -K P_b (hat) or -1 (the c column) */
        jv -= d[3 + k] * (b < m ? kp_at(s, cs, b, (size_t)mm) : 1.0);
      }
      if (b < m)
        for (int k = 0; k < 3; k++)
          jv += d[k] * hat(s, cs, b, i - 1 + (size_t)k);
      jp[i] = jv;
    }
    /* ... then R = P^T */
    for (int a = 0; a < m; a++)
      for (size_t i = cs->node[a] + 1; i < cs->node[a + 2]; i++)
        col[a] += hat(s, cs, a, i) * jp[i];
    if (b < m)
      for (size_t i = cs->node[b] + 1; i < cs->node[b + 2]; i++)
        load += s->wcell[i] * hat(s, cs, b, i);
    col[m] = load / s->load; /* the load row; J[n][n] = 0 */
  }
  if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, M, M, cs->jc, M, cs->ipiv) != 0)
    return 1;
  cs->factored = 1;
  return 0;
}

/* z = Q v: restrict, solve, prolong (n + 1 values; zero off the contact). */
static int coarse_apply(ehl_solver *s, const double *v, double *z)
{
  ehl_coarse *cs = &s->coarse;
  int m = cs->m;
  size_t n = s->n;
  for (int a = 0; a < m; a++) {
    double sum = 0.0;
    for (size_t i = cs->node[a] + 1; i < cs->node[a + 2]; i++)
      sum += hat(s, cs, a, i) * v[i];
    cs->t[a] = sum;
  }
  cs->t[m] = v[n];
  if (LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', m + 1, 1, cs->jc, m + 1,
                          cs->ipiv, cs->t, m + 1) != 0)
    return -1;
  /* z is zero off the support (coarse_kp), so only that part is reset */
  memset(z + cs->node[0], 0,
         (cs->node[m + 1] - cs->node[0] + 1) * sizeof(double));
  for (int a = 0; a < m; a++)
    for (size_t i = cs->node[a] + 1; i < cs->node[a + 2]; i++)
      z[i] += hat(s, cs, a, i) * cs->t[a];
  z[n] = cs->t[m];
  return 0;
}

int ehl_coarse_pre(ehl_solver *s, const double *u, double *v)
{
  ehl_coarse *cs = &s->coarse;
  size_t n = s->n;
  if (!cs->factored)
    return 0;
  if (coarse_apply(s, v, cs->z))
    return -1;
  if (ehl_budget_spend(s))
    return -1;
  ehl_jtimes(s, u, cs->z, cs->jz);
  for (size_t i = 0; i <= n; i++)
    v[i] -= cs->jz[i];
  return 0;
}

void ehl_coarse_post(ehl_solver *s, double *v)
{
  ehl_coarse *cs = &s->coarse;
  if (!cs->factored)
    return;
  for (size_t i = 0; i <= s->n; i++)
    v[i] += cs->z[i];
}
