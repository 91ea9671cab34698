/* solver_impl.h -- the solver object and the internal interfaces between
 * reynolds.c (residual, J*v, integrals), precond.c (banded preconditioner),
 * solver.c (KINSOL glue), continuation.c and estimate.c. */
#ifndef EHL_SOLVER_IMPL_H
#define EHL_SOLVER_IMPL_H

#include <stddef.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>

#include "ehl.h"
#include "ehl_kernel.h"
#include "model.h"

/* The banded preconditioner of precond.c. */
typedef struct {
  int kl, ku, ldab;   /* LAPACK band storage (dgbtrf layout)         */
  double *ab;         /* ldab x n, column major                      */
  int *ipiv;
  double *col_c;      /* A^{-1} (dF/dc) for the bordered solve       */
  double schur;       /* w . A^{-1} (dF/dc): the bordered pivot      */
  double *kband;      /* clustered thick: K(m, m - band .. m + band) */
  int factored;
  /* dense variant (clustered grids with a coarse contact): the whole
   * Jacobian of dense.c, LU-factorized by dgetrf */
  int dense;
  double *a;          /* (n+1) x (n+1), row major                    */
  /* ... or, from HODLR_FROM unknowns, its HODLR factorization (hodlr.c)
   * with the rows scaled by rowscale */
  struct ehl_hodlr *hodlr;
  double *rowscale;   /* n + 1                                       */
  double *rowd;       /* n x 7: each row's Fp, Fh, scaled            */
  double *kmax;       /* n: max_j |K(m, j)|, for the row scales      */
  double *opbuf;      /* work of the block products                  */
  size_t opcap;
} ehl_precond;

/* The two-level correction of coarse.c (thick, banded preconditioner). */
typedef struct {
  int m;              /* coarse hats; 0: off                          */
  size_t *node;       /* m + 2 fine node indices: hat a rises from
                         node[a], peaks at node[a+1], ends at node[a+2] */
  size_t rlo, rhi;    /* fine rows inside the hats' support           */
  size_t klo, khi, nk;/* rows of K P kept (rlo - 2 .. rhi + 1)        */
  double *kp;         /* K hat_a on rows klo..khi, nk per hat; with a
                         stride, K of one hat centred at n/2 (n)      */
  double *rowd;       /* Fp[3], Fh[4] of rows rlo..rhi (band setup)   */
  double *jc;         /* (m+1)^2, column major: LU of R J P           */
  int *ipiv;
  double *t, *z, *jz; /* work: m + 1, n + 1, n + 1                    */
  size_t stride;      /* uniform grid: hats are translates (else 0)   */
  int kp_ready, factored;
  int off;            /* this solve retries with the band alone        */
} ehl_coarse;

struct ehl_solver {
  ehl_options opt;
  size_t grid_ref_n;   /* ehl_solver_create_on */
  size_t n;            /* nodes; unknowns are p[0..n-1] and c         */
  double x_min, x_max;
  double dx;           /* spacing of the uniform (convolution) grid   */
  size_t nu;           /* points of the uniform grid                  */
  size_t *iu;          /* clustered: node i is uniform point iu[i];
                          NULL for the uniform grid (iu[i] = i)       */
  double *pu;          /* clustered: nu work values for the remap     */
  double *dxf;         /* face widths x[i+1] - x[i], n - 1            */
  double *wcell;       /* cell widths (x[i+1] - x[i-1]) / 2; the ends
                          get half cells (trapezoid weights of (L))  */
  double *wload;       /* weights of the load integral (L): wcell, or
                          Simpson's on the thin graded grid            */
  double load;         /* pi/2 (thick) or 4/3 (thin), eq. L           */
  double *x;           /* nodes                                        */
  double *x2;          /* x^2                                          */
  double *tail_shape;  /* deflection of the unit far-field tails       */
  double c_ref;        /* c = c_ref + u[n]: the state holds c - c_dry,
                          resolved to eps of the near-dry film (reynolds.c,
                          ehl_film) where c itself is ~1e8 times larger */
  double *p_ref;       /* the film's reference pressure: the dry contact's
                          (ehl_film_reference)                          */
  double *defl_ref;    /* its deflection, to extended precision         */
  double *gap_ref;     /* x^2 - c_ref - defl_ref, to extended precision */
  double *q;           /* work: p - p_ref                               */

  /* Work arrays of the residual (state of the last evaluation). */
  double *delta, *h;   /* at the last residual evaluation; delta is the
                          deflection by p - p_ref (and the far tails)  */
  double *deltaj, *hj; /* at the point J*v and the preconditioner use */
  double *dh, *dtmp;   /* J*v work                                     */
  int hj_valid;        /* 1: (deltaj, hj) are the film at the J*v point;
                          2: and the cavity rows below are its too      */
  size_t *cav_row;     /* J*v's cavity rows at that point (ehl_jtimes): */
  double *cav_d;       /* their D and dD by h_{i-1..i+1}, 4 a row       */
  size_t cav_rows;     /* how many                                      */
  /* the last product of ehl_deflection, its pressure and its deflection
   * (NULL until the first): the same state is asked for again */
  double *defl_in, *defl_out;
  int defl_cached;
  double *source;      /* manufactured source of (R), NULL normally   */

  const ehl_model *model; /* the substrate's constants and operations */
  void *model_data;    /* its parameters' object (model->create), or NULL */
  int kernel;          /* model->nonlocal: the deflection is a kernel over
                        * the grid (dense or FFT); 0: local, banded     */
  int graded;          /* EHL_GRID_GRADED: nodes of graded.c, no FFT   */
  double grid_Lambda;  /* the Lambda the nodes were placed for         */
  double pin;          /* graded: the node pinned (ehl_grid_spec) ...   */
  size_t pin_N;        /* ... on the grid of pin_N intervals (0: none)  */
  int pin2_set;        /* 1: pin2 is pinned as well (the reformation)   */
  double pin2;
  ehl_conv *conv;      /* FFT convolution: uniform and clustered thick */
  double *kmat;        /* clustered with a coarse contact: every K(m, j)
                          (ehl_kernel_entry), n x n row major, for the
                          dense Jacobian (dense.c) and preconditioner  */
  int kmat_deflection; /* 1: delta = kmat p (BLAS dgemv) is cheaper than
                          the FFT convolution on the n_u-point grid    */
  const double *K;     /* influence coefficients (thick)               */

  double Lambda;       /* Lambda of the current residual               */
  int have_solution;   /* state holds a converged solution             */
  double sol_Lambda;   /* its Lambda                                   */

  /* KINSOL */
  SUNContext ctx;
  void *kmem;
  N_Vector u, uscale, fscale, usave;
  N_Vector uprev;      /* the solution before the current one          */
  double prev_Lambda;  /* its Lambda                                   */
  int have_prev;
  SUNLinearSolver ls;

  ehl_precond pc;
  ehl_coarse coarse;
  long pc_reuse;       /* Newton steps per preconditioner setup         */

  /* counts since creation; a solve reports its share in ehl_result */
  long residual_evals, jv_evals, pc_setups;
  /* The work budget of the current public call (ehl_solve,
   * ehl_solve_continuation, ehl_compute): convolutions it may still spend,
   * shared by all the grids of that call; NULL outside a call.  KINSOL's
   * residual and J*v callbacks spend it and fail once it is gone. */
  long *budget;
  int budget_hit;      /* the current call ran out of it               */
  char errmsg[256];
};

/* The stopping test is residual <= rtol + its round-off level
 * (ehl_residual_floor), which near-dry films raise above small rtol (the
 * film h ~ Lambda^(3/5) is the difference of x^2 and c + delta, both ~1:
 * about 5e-10 at Lambda = 1e-8, 2e-8 at 1e-12); a level above this is not
 * accepted (the state is round-off dominated). */
#define EHL_ROUNDOFF_MAX 1e-7

/* 1 if Lambda and T are accepted inputs (ehl.h: EHL_LAMBDA_MAX, ...). */
static inline int ehl_inputs_valid(double Lambda, double T)
{
  return Lambda > 0 && Lambda <= EHL_LAMBDA_MAX && T >= -EHL_TORQUE_MAX &&
         T <= EHL_TORQUE_MAX;
}

/* solver.c: half-width of the automatic domain, f max(1, sqrt|c|). */
double ehl_domain_halfwidth(const ehl_options *o, double Lambda);

/* solver.c: options.max_convolutions, or its default. */
long ehl_work_limit(const ehl_options *o);
/* 1 (and budget_hit set) if the current call's budget is spent, else
 * spend one convolution of it and return 0. */
static inline int ehl_budget_spend(ehl_solver *s)
{
  if (!s->budget)
    return 0;
  if (*s->budget <= 0) {
    s->budget_hit = 1;
    return 1;
  }
  --*s->budget;
  return 0;
}

/* solver.c: f(s, Lambda, T, res) within the work budget of s's options,
 * unless it runs inside a call that has set one (continuation steps, the
 * grids of ehl_compute); res->total_convolutions is what f spent. */
typedef int (*ehl_call)(ehl_solver *s, double Lambda, double T,
                        ehl_result *res);
int ehl_budgeted_call(ehl_solver *s, ehl_call f, double Lambda, double T,
                      ehl_result *res);

/* status.c */
/* malloc for the n x n matrices (status.c): huge pages where allowed */
void *ehl_big_alloc(size_t bytes);
/* *buf with room for count values, grown by realloc (NULL: no memory;
 * *buf is then unchanged) */
double *ehl_grow_buffer(double **buf, size_t *cap, size_t count);
int ehl_fail(ehl_solver *s, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* reynolds.c: the problem's own fields of a result (substrate, a layer's
 * D, nu and base, the dry contact's half-width) */
void ehl_result_problem(const ehl_solver *s, ehl_result *res);
/* reynolds.c: eq. (R), (E)/(W), (L) on the grid. */
int ehl_residual(ehl_solver *s, const double *u, double *F);
void ehl_jtimes(ehl_solver *s, const double *u, const double *v, double *Jv);
void ehl_boundary_pressure(const ehl_solver *s, double Lambda, double c,
                           double *p_left, double *p_right, double *dleft_dc,
                           double *dright_dc);
void ehl_tail_shape(size_t n, const double *x, double x_min, double x_max,
                    int right, double *shape);
/* Cavitation with P = 0: the outlet tail beyond x_max is a cavity at
 * p = 0 (the boundary value, no tail load, deflection, A or E there) */
int ehl_right_cavity(const ehl_solver *s);
/* 1 if node i of (p, h) is cavitated: its row in the complementarity's
 * cavity branch (the outlet boundary node: ehl_right_cavity) */
int ehl_cavity_node(const ehl_solver *s, const double *p, const double *h,
                    size_t i);
/* The load of the far-field tails beyond the domain */
double ehl_tail_load(const ehl_solver *s, double Lambda);
/* 1 if the state u's cavity closes inside the domain or reaches it at
 * p = 0 (P = 0); 0 if a cavity at P > 0 would continue beyond x_max */
int ehl_cavity_in_domain(ehl_solver *s, const double *u);
/* 1 if u's far-field outlet value lies below -P (P > 0): no cavity of
 * this domain can close before x_max */
int ehl_cavity_past_end(const ehl_solver *s, const double *u);
/* The horizontal length of the problem: ehl_horizontal_length, or with
 * cavitation sqrt of the rigid cavitating film (doc/model.md sec. 8) */
double ehl_problem_length(const ehl_problem *pb, double Lambda);
/* Film h = x^2 - c - delta(p) (eq. E or W) of the state (p, dc = u[n] =
 * c - c_ref), evaluated as (gap_ref - dc) - delta(p - p_ref); fills h and
 * delta = delta(p - p_ref) plus the far tails. */
void ehl_film(ehl_solver *s, const double *p, double dc, double *delta,
              double *h);
/* The indentation c of a state u */
static inline double ehl_state_c(const ehl_solver *s, const double *u)
{
  return s->c_ref + u[s->n];
}
/* The reference of ehl_film: p_ref, defl_ref and gap_ref (allocated here,
 * once the nodes and the deflection's operator are planned). */
int ehl_film_reference(ehl_solver *s);
/* Couette face weights: face i (between nodes i and i+1) carries
 * Lambda * (a[0] h[i-1] + a[1] h[i] + a[2] h[i+1]). */
void ehl_face_weights(const ehl_solver *s, size_t i, double a[3]);
/* The film cube H3 of face i and its derivatives by h_i, h_{i+1}. */
void ehl_face_h3(const ehl_solver *s, const double *h, size_t i, double *H3,
                 double dH3[2]);
/* The two parts of the flux through face i: h^3 p' and Lambda hc. */
void ehl_face_terms(const ehl_solver *s, const double *p, const double *h,
                    size_t i, double *poiseuille, double *couette);
/* Relative residual per cell and load, max norm (the convergence test). */
double ehl_relative_residual(ehl_solver *s, const double *u);
/* Its round-off level at the film of its last call (the stopping test is
 * residual <= rtol + this). */
double ehl_residual_floor(const ehl_solver *s, const double *u);
/* The convergence test's measure: the relative residual with each flux
 * row's own round-off level (at most cap) taken off, so that a row is
 * allowed no more than its own round-off (a global level, the largest of
 * any row, let rows near the graded grid's finest cells hide residuals of
 * rows elsewhere); converged when <= rtol.  Uses s->dtmp. */
double ehl_residual_excess(ehl_solver *s, const double *u, double cap);
/* The same with each row's level at least its noise: what one unit in the
 * last place of every component of u moves it by (the state's own
 * precision; reynolds.c).  Four more films: the stopping test's second
 * reading, where Newton stalled above the first. */
double ehl_residual_excess_noise(ehl_solver *s, const double *u, double cap);
/* The stopping test's measure: ehl_residual_excess, and where that is
 * above rtol with a relative residual below EHL_ROUNDOFF_MAX, the reading
 * with noise (the Newton-Krylov and the dense Newton alike). */
double ehl_stopping_excess(ehl_solver *s, const double *u);
/* Fill the quantities of res from the state u (no error bars). */
void ehl_quantities(ehl_solver *s, const double *u, ehl_result *res);
/* estimate.c: a quantity's value and error bar from its values on grids n,
 * n/2, n/4, n/8 (q[0..levels-1], 2 <= levels <= 4); returns the observed
 * order of (n, n/2, n/4), 0 if unknown. */
double ehl_richardson(const double *q, int levels, ehl_estimate *out);
double ehl_richardson_capped(const double *q, int levels, double r_cap,
                             ehl_estimate *out);
/* The same as the graded grid's levels read it (its steady ratios reach
 * 32; opposite signs are no steady convergence). */
double ehl_richardson_graded(const double *q, int levels, double r_cap,
                             ehl_estimate *out);

/* Tests only: F_i -= source[i] in the flux rows (manufactured solutions:
 * source[i] = Q'(x_i) / Lambda of the exact solution).  NULL removes it;
 * the array is copied. */
int ehl_solver_set_source(ehl_solver *s, const double *source);
/* Tests only: the state vector (n + 1 values: p, c), to read or to write a
 * starting state (the next ehl_solve starts from it). */
double *ehl_solver_state(ehl_solver *s);

/* grid.c: the clustered nodes as indices iu[0..count-1] into a uniform
 * grid of N intervals on [x_min, x_max] (iu NULL: count only), with the
 * level caps of the reference grid of N_ref intervals. */
typedef struct {
  double Lambda;        /* the grid's target Lambda                  */
  double Lh;            /* horizontal length max(1, sqrt|c|)         */
  const ehl_model *model; /* the substrate: its layers' exponents     */
  double x_min, x_max;
  size_t N, N_ref;
  int free_contact;     /* 1: the spacing keeps growing into the
                           contact (no cap there; dense preconditioner) */
  /* graded only: ext_left and ext_right more steps of the map beyond
   * x_min and x_max, each cut into ext_refine intervals (0: none) */
  size_t ext_left, ext_right;
  int ext_refine;
  /* graded only: pin_N > 0 bends the map smoothly so that the point pin
   * is a node of the grid of pin_N intervals, hence of every grid whose N
   * is a multiple of it (a free boundary's place, doc/model.md sec. 8) */
  double pin;
  size_t pin_N;
  /* and, if pin2_set, the point pin2 too (a cavity's reformation, a
   * second free boundary downstream of pin): two bends, on the same grid */
  int pin2_set;
  double pin2;
} ehl_grid_spec;
size_t ehl_grid_cluster(const ehl_grid_spec *g, size_t *iu);
/* graded.c: the N + 1 graded nodes x[0..N] of g (EHL_SUCCESS, EHL_ENOMEM,
 * or EHL_EINVAL where double precision cannot separate them); the map's
 * parameters (node density 1/sqrt(L^2 + x^2) + alpha edge clusters of
 * width d at +-b); the exact hat integrals G0 and G0 - G1 at xi; and the n x n
 * row-major matrix K(m, j) of the hats on arbitrary nodes x. */
int ehl_grid_graded(const ehl_grid_spec *g, double *x);
void ehl_graded_params(const ehl_grid_spec *g, double *L, double *d,
                       double *alpha, double *b);
void ehl_hat_integrals(double xi, double *g0, double *g01);

/* A kernel matrix on nodes symmetric about 0 is centrosymmetric, K(m, j) =
 * K(n-1-m, n-1-j): ehl_centro_rows is how many rows need computing (n / 2
 * + 1, or n if the nodes are not symmetric), ehl_centro_complete fills the
 * others from them. */
size_t ehl_centro_rows(size_t n, const double *x);
void ehl_centro_complete(size_t n, size_t rows, double *kmat);
/* graded.c: within begin .. end (nested: the outermost pair counts) the
 * calling thread's graded grids share the nodes they have in common, bit
 * for bit those they would solve; end frees them. */
void ehl_nodes_scope_begin(void);
void ehl_nodes_scope_end(void);
/* graded.c: the range of the map F(x_max) - F(x_min): node i of N sits at
 * the fraction i/N of it, so a boundary layer holds about 1.76 N / range
 * nodes (the edge cluster's 2 asinh(1) of F). */
double ehl_graded_range(const ehl_grid_spec *g);
/* graded.c: the grid out that extends g's domain by whole steps of its
 * map, to at least factor times each end's distance from 0, with refine
 * nodes per step beyond g's ends (their discretization error then falls
 * refine^2 times below that of g's own tails): its nodes in g's domain are
 * g's, so a solve on it differs from one on g by the domain's truncation
 * and that small error.  ehl_graded_intervals: the intervals of a grid
 * with such an extension (g->N without). */
int ehl_graded_extend(const ehl_grid_spec *g, double factor, int refine,
                      ehl_grid_spec *out);
size_t ehl_graded_intervals(const ehl_grid_spec *g);
/* The deflection (2/pi) Int ln|xq - s| p(s) ds of the piecewise-linear p on
 * the nodes x, at any point xq (the row of K at xq: O(n)). */
double ehl_hat_deflection_at(size_t n, const double *x, const double *p,
                             double xq);
/* solver.c: ehl_solver_create, with the graded nodes of `nodes` if not
 * NULL (opts->tuning.grid EHL_GRID_GRADED, opts->tuning.n its intervals)
 * and, on the clustered grid, the intervals grid_ref_n of the reference
 * grid whose spacing caps the contact's coarsening (a refinement family's
 * coarsest, so that its grids share one node pattern; 0: n / 4). */
int ehl_solver_create_on(const ehl_options *opts, double Lambda_hint,
                         const ehl_grid_spec *nodes, size_t grid_ref_n,
                         ehl_solver **out);
/* solver.c: ehl_solver_create_on without nodes, on the graded grid whose
 * map is bent to put pin on a node of the grid of pin_N intervals (and of
 * every multiple: ehl_grid_spec's pin). */
int ehl_solver_create_pinned(const ehl_options *opts, double Lambda_hint,
                             size_t grid_ref_n, double pin, size_t pin_N,
                             ehl_solver **out);
/* solver.c: ehl_solver_create_pinned with a second pin pin2 > pin as well
 * (both nodes of the grid of pin_N intervals: a cavity that closes in the
 * domain, its rupture pin and its reformation pin2). */
int ehl_solver_create_pinned2(const ehl_options *opts, double Lambda_hint,
                              size_t grid_ref_n, double pin, double pin2,
                              size_t pin_N, ehl_solver **out);
/* solver.c: 1 if x is one of s's nodes (to rounding): a pin's check. */
int ehl_solver_has_node(const ehl_solver *s, double x);
/* solver.c: max(1, sqrt|c|) from the large-Lambda laws. */
double ehl_horizontal_length(ehl_substrate sub, double Lambda);
/* delta = K p at the nodes (thick): the FFT convolution, through the exact
 * remap to the uniform grid for the clustered grid. */
void ehl_deflection(ehl_solver *s, const double *p, double *delta);
/* The same product summed in long double where it is the dense matrix
 * (once per grid: the film's reference) */
void ehl_deflection_extended(ehl_solver *s, const double *p, double *delta);
/* d delta_m / d p_j (thick). */
double ehl_kernel_entry(const ehl_solver *s, size_t m, size_t j);
/* Every ehl_kernel_entry of a clustered grid, n x n row major (BLAS dot
 * products over each hat; uses s->pu as work). */
void ehl_kernel_matrix(const ehl_solver *s, double *kmat);

/* precond.c; dense: the whole Jacobian block (thick clustered only) */
int ehl_precond_alloc(ehl_precond *pc, size_t n, int band, int thick,
                      int dense);
void ehl_precond_free(ehl_precond *pc);
int ehl_precond_setup(ehl_solver *s, const double *u);
int ehl_precond_solve(ehl_solver *s, const double *u, double *v);
/* hodlr_jacobian.c: the thick graded grid's whole Jacobian at u, factored
 * by HODLR without forming it (0, 1 recoverable, -1 no memory), and the
 * solve of J v = rhs in place */
int ehl_hodlr_jacobian_setup(ehl_solver *s, const double *u, double tol);
int ehl_hodlr_jacobian_solve(const ehl_solver *s, double *v);

/* coarse.c: hats on the nodes in [xa, xb] (m < 2: off); the band setup
 * stores its rows, then ehl_coarse_setup forms and factorizes R J P;
 * ehl_coarse_pre (v -= J Q v, keeping Q v) and ehl_coarse_post (v += Q v)
 * wrap the band solve. */
int ehl_coarse_plan(ehl_solver *s, double xa, double xb, int m);
void ehl_coarse_free(ehl_coarse *cs);
void ehl_coarse_store_row(ehl_solver *s, size_t i, const double Fp[3],
                          const double Fh[4]);
int ehl_coarse_setup(ehl_solver *s);
int ehl_coarse_pre(ehl_solver *s, const double *u, double *v);
void ehl_coarse_post(ehl_solver *s, double *v);

/* budget.c: the error budget beyond discretization.  The options of the
 * graded domain EHL_DOMAIN_FACTOR times longer with s's nodes where they
 * overlap and refine nodes per step of the map beyond (ehl_tail_refine:
 * the first of the two refinements);
 * the quantities one more Newton step from s's state would give; and the
 * domain, solver and total parts of res from those. */
#define EHL_DOMAIN_FACTOR 4.0
/* the scale of c below which its tolerance is absolute */
#define EHL_C_SCALE 1.0
int ehl_tail_refine(const ehl_solver *s);
int ehl_extended_options(const ehl_solver *s, int refine, ehl_options *o,
                         ehl_grid_spec *nodes);
int ehl_solver_step_effect(ehl_solver *s, ehl_result *next);
void ehl_budget_domain(ehl_result *res, const ehl_result *base,
                       const ehl_result *ext, const ehl_result *ext2);
/* state: the raw quantities of the solver's state; next: those one Newton
 * step on (ehl_solver_step_effect) */
void ehl_budget_solver(ehl_result *res, const ehl_result *state,
                       const ehl_result *next);
void ehl_budget_total(ehl_result *res);

/* continuation.c: initial guesses and the state of another grid. */
void ehl_initial_guess(ehl_solver *s, double Lambda, double *u);
int ehl_solver_guess_from(ehl_solver *s, const ehl_solver *src);
/* continuation.c: the model's other branch near dry (dry_branches):
 * cold starts from the near-dry guess at Lambda, 10 and 100 times lower,
 * each continued up to Lambda, below Lambda = 0.1; EHL_SUCCESS with *res
 * the state reached (which may be the one continued down, or another),
 * EHL_ENOCONV if none converged, EHL_EINVAL where none is looked for */
int ehl_near_dry_branch(ehl_solver *s, double Lambda, double T,
                        ehl_result *res);
/* continuation.c: solve s at Lambda from the solution of the coarser grid
 * `coarse` there; if Newton fails from it (near dry), hand over at 10, 100,
 * 1000 Lambda instead and continue down on s.  No cold start. */
int ehl_handover(ehl_solver *s, ehl_solver *coarse, double Lambda, double T,
                 ehl_result *res);

#endif /* EHL_SOLVER_IMPL_H */
