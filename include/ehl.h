/* ehl.h -- soft elastohydrodynamic lubrication of a sliding, spinning cylinder.
 *
 * This header is the manual of libehl.  The physics, the scales and the
 * equation labels (R), (E), (W), (L) are those of doc/model.md.
 *
 * Lifecycle (FFTW/FINUFFT style):
 *
 *     ehl_options o;  ehl_options_default(&o);  o.tuning.n = 4096;
 *     ehl_solver *s;  ehl_solver_create(&o, 0.5, &s);      plan once
 *     ehl_result r;   ehl_solve_continuation(s, 0.5, 0.0, &r);
 *     ehl_solve(s, 0.4, 0.0, &r);                          warm start
 *     ehl_solver_free(s);
 *
 * or, for a number with an error bar from grid refinement, ehl_compute().
 *
 * Status codes: 0 success; > 0 a bad call, nothing was changed; < 0 the solve
 * ran and failed (the solver object stays usable).
 *
 * Ownership: the caller owns every input; options are copied at creation.
 * Profile arrays are allocated by the caller with ehl_solver_size() entries.
 * The solver owns its FFTW plans, KINSOL memory and workspaces, made once in
 * ehl_solver_create().  Thread safety: ehl_solver_create() and
 * ehl_solver_free() plan and destroy FFTW plans, which FFTW does not allow
 * concurrently; they serialize on an internal lock.  Distinct solver objects
 * may then be used from distinct threads at the same time.  The library never
 * calls fftw_cleanup() and never installs a GSL error handler for good: the
 * statuses of GSL's routines are checked where they are called, and
 * GSL's default handler aborts on any error, so callers that do not want
 * that call gsl_set_error_handler_off() (as ehl-spectral does).  Where
 * the library expects GSL to report an error it handles (the layer's
 * Fourier quadratures, tabulated once per Poisson ratio and base) it turns
 * the handler off for that call and restores the caller's after; a thread
 * of the caller that uses GSL at that moment shares the switch.
 */
#ifndef EHL_H
#define EHL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Status codes.  The text of each is ehl_strerror(status). */
typedef enum {
  EHL_SUCCESS = 0,
  EHL_EINVAL = 1,       /**< argument out of range, NaN or inf          */
  EHL_ENOMEM = 2,       /**< allocation failed                          */
  EHL_EIO = 3,          /**< a file cannot be written                   */
  EHL_ENOCONV = -1,     /**< Newton missed the tolerance                */
  EHL_ELINSOLVE = -2,   /**< GMRES or the preconditioner failed         */
  EHL_ERESIDUAL = -3,   /**< residual undefined, e.g. h <= 0 everywhere */
  EHL_EEXTERNAL = -4,   /**< FFTW, KINSOL or LAPACKE error              */
  EHL_EACCURACY = -5    /**< converged, but the requested error bound
                             was not reached: the grid limit, or the next
                             finer grid did not converge                 */
} ehl_status;

/** @brief Static text for a status code; never NULL. */
const char *ehl_strerror(int status);

/** @brief Library version string, e.g. "0.1.0". */
const char *ehl_version(void);

/** The accepted inputs: 0 < Lambda <= EHL_LAMBDA_MAX, |T| <= EHL_TORQUE_MAX.
 * Beyond them the far-field expansion and the torque balance overflow or
 * lose meaning; the calls refuse them with EHL_EINVAL. */
#define EHL_LAMBDA_MAX 1e12
#define EHL_TORQUE_MAX 1e6
/** The largest ehl_problem.cavity_pressure (p + P must stay exact to a
 * few eps of p at the pressures of a solve) */
#define EHL_CAVITY_PRESSURE_MAX 1e12

/** The default work budget of one call (ehl_options.max_convolutions). */
#define EHL_DEFAULT_MAX_CONVOLUTIONS 200000L

/** Substrate model. */
typedef enum {
  EHL_THICK = 0,   /**< elastic half-space, log kernel (E), load pi/2 */
  EHL_THIN = 1,    /**< thin compressible coating, Winkler (W), load 4/3 */
  EHL_LAYER = 2    /**< an elastic layer of thickness D on a rigid base
                        (doc/model.md sec. 7), in the half-space's units
                        and load pi/2; every grid (the graded one places
                        its nodes by the layer's own contact; the
                        uniform ones pay for a domain of 8 D)          */
} ehl_substrate;

/** @brief "thick", "thin" or "layer" (NULL for no substrate). */
const char *ehl_substrate_name(ehl_substrate s);

/** The layer's base: bonded to the rigid base, or sliding on it without
 * friction. */
typedef enum {
  EHL_BASE_BONDED = 0, /**< bonded (default)                            */
  EHL_BASE_SLIP = 1    /**< frictionless                                */
} ehl_layer_base;

/** Discretization of the Couette flux Lambda h at cell faces (eq. R). */
typedef enum {
  EHL_UPWIND2 = 0, /**< second-order upwind (default): stable where the
                        film is thin and the Couette term dominates     */
  EHL_CENTRAL = 1, /**< central: second order, oscillates for coarse
                        grids at small Lambda                           */
  EHL_UPWIND1 = 2, /**< first-order upwind: stable, O(dx) biased       */
  EHL_MIDPOINT = 3,/**< central, with the face film hm = (h_i +
                        h_{i+1})/2 in both terms (H3 = hm^3): second
                        order; on graded grids 5-25x smaller errors in
                        A and B at equal n than UPWIND2              */
  EHL_SCHEME_AUTO = 4 /**< the default: EHL_MIDPOINT on EHL_GRID_GRADED
                        (which resolves the edge layers at every
                        Lambda), EHL_UPWIND2 on the others           */
} ehl_scheme;

/** Grid of the unknowns (the convolution always runs on a uniform grid). */
typedef enum {
  EHL_GRID_UNIFORM = 0,  /**< n equally spaced nodes                     */
  EHL_GRID_CLUSTERED = 1,/**< nodes taken from a uniform grid of n
                              intervals: every one in the two edge
                              boundary layers (width ~ Lambda^(2/5)),
                              spacing doubling away from them (every 2nd,
                              4th, ... node), capped in the contact and
                              in the far field.  The pressure is
                              piecewise linear on these nodes, so its
                              remap to the uniform grid and the
                              deflection's remap back are exact         */
  EHL_GRID_GRADED = 2    /**< n intervals between n + 1 nodes of a smooth
                              map: density 1/sqrt(1 + x^2) in the tails
                              plus two clusters of width Lambda^(2/5)/4
                              (thick) or Lambda^(1/2)/4 (thin) at the
                              contact edges, the same share of nodes in
                              each layer at every Lambda; the grid of n/2
                              is every other node.  No FFT: the deflection
                              is the dense product with the exact
                              influence coefficients of the hats on these
                              nodes, the preconditioner a factorization
                              of the whole Jacobian (thick: LU, or HODLR
                              from 1000 unknowns; at most
                              EHL_GRADED_MAX_N intervals); the thin
                              coating's Jacobian is banded and exact    */
} ehl_grid;

/** Most intervals of a thick EHL_GRID_GRADED grid (its kernel matrix is
 * dense: 512 MB at this size). */
#define EHL_GRADED_MAX_N 8192

/** Nonlinear solver. */
typedef enum {
  EHL_NEWTON_KRYLOV = 0, /**< KINSOL GMRES, FFT J*v, banded preconditioner
                              (default)                                  */
  EHL_DENSE = 1          /**< baseline: Newton with the full dense Jacobian
                              (exact influence coefficients) and LAPACKE
                              dgetrf/dgetrs; O(n^3) per step, (n+1)^2
                              doubles allocated per solve; the LU uses
                              the BLAS's threads (OPENBLAS_NUM_THREADS).
                              Same stopping test, results and failure
                              semantics as the default; thick and thin   */
} ehl_method;

/** The outlet condition of the film (doc/model.md sec. 8). */
typedef enum {
  EHL_CAVITATION_NONE = 0,    /**< full Sommerfeld (default): p may fall
                                   as low as the flow asks             */
  EHL_CAVITATION_REYNOLDS = 1 /**< Swift-Stieber (Reynolds) conditions:
                                   p >= -cavity_pressure, (R) where p is
                                   above it, p' = 0 at rupture; solved as
                                   a complementarity problem (the
                                   min-function) in the same Newton loop;
                                   EHL_GRID_GRADED only (ehl_solver_create
                                   and ehl_compute: EHL_EINVAL otherwise) */
} ehl_cavitation;

/** The problem: the substrate and the domain it is solved on. */
typedef struct {
  ehl_substrate substrate; /**< EHL_THICK (default) or EHL_THIN            */
  double x_min, x_max;     /**< domain; 0, 0 (default): chosen from
                                max(1, sqrt|c|) for the target Lambda     */
  double domain_factor;    /**< automatic domain is [-f L, f L] with
                                L = max(1, sqrt|c_estimate|); 0 (default):
                                f = 8 for Lambda < 0.05, 16 below 0.5,
                                32 above (the tails' corrections grow
                                with Lambda); the thin coating 2 below
                                1e-5 and 4 below 0.01; EHL_GRID_GRADED
                                (cheap tails) 16 below 0.5, 128 above    */
  int farfield;            /**< 1 (default): the pressure tails beyond the
                                domain, p ~ -+Lambda/(3 x^3), enter the
                                boundary values, the deflection and the
                                integrals A, B, E; 0: plain p = 0 at the
                                ends and no tail terms                    */
  double thickness;        /**< EHL_LAYER: D = d / a, the layer's
                                thickness over the half-space contact's
                                half-width (in (0, 1e4]); 0 (default):
                                unset, which EHL_LAYER refuses            */
  double poisson;          /**< EHL_LAYER: Poisson's ratio, in [0, 1/2]
                                (default 1/2, incompressible)             */
  ehl_layer_base base;     /**< EHL_LAYER: the base (default bonded)      */
  ehl_cavitation cavitation; /**< default EHL_CAVITATION_NONE            */
  double cavity_pressure;  /**< P >= 0: the bound p >= -P (units of
                                p_max; ambient minus cavity pressure);
                                default 0; must be 0 without cavitation.
                                P > 0 needs the cavity to close inside
                                the domain (else the solve fails with
                                EHL_ENOCONV and says so)                 */
} ehl_problem;

/** The discretization and the solver's tuning: how one grid is solved
 * (ehl_solver_create() reads these and the problem). */
typedef struct {
  ehl_grid grid;           /**< node placement; default EHL_GRID_UNIFORM.
                                EHL_GRID_CLUSTERED, thick, Lambda < 1/2:
                                if the grid of max(n, max_n) intervals
                                keeps at most 5000 nodes with a coarse
                                contact, and 1.25x fewer than with the
                                contact capped, every grid of these
                                options gets one and the dense
                                preconditioner (the
                                whole Jacobian, LAPACK dgetrf); otherwise
                                the contact spacing is capped at
                                2 Lambda^(4/5) for the band               */
  size_t n;                /**< grid points (graded, clustered: intervals);
                                0 (default): chosen from Lambda and tol by
                                ehl_compute(), which rounds a graded n up
                                to a multiple of 8 (nested n/2, n/4, n/8) */
  ehl_scheme scheme;       /**< flux scheme; default EHL_SCHEME_AUTO     */
  ehl_method method;       /**< default EHL_NEWTON_KRYLOV                  */
  double rtol;             /**< Newton: target of the relative residual
                                (each cell's flux imbalance over the size
                                of its flux terms, and the load); default
                                1e-10.  Near dry the round-off of the film
                                h = x^2 - c - delta alone can exceed it
                                (about 5e-10 at Lambda = 1e-8): the test
                                is then residual <= rtol plus that
                                round-off level (at most 1e-8)            */
  int max_newton;          /**< Newton steps per KINSOL call, at most
                                10000; default 30.  A continuation gives
                                up after 5 max_newton steps in failed
                                attempts                                  */
  int krylov_dim;          /**< GMRES restart length, 1 to 1000; default
                                40                                        */
  int precond_band;        /**< half bandwidth of the near-field kernel in
                                the banded preconditioner, 0 to 1000;
                                default 8; -1 disables the preconditioner
                                (thick; the thin one is always exact)     */
  int precond_coarse;      /**< hats of the two-level correction of the
                                banded preconditioner (thick): a Galerkin
                                coarse solve on the contact, which the
                                near-field band cannot see (about 6x
                                fewer Krylov iterations); -1 (default):
                                64 on the uniform grid, off on the
                                clustered grid (its solves need few
                                Krylov iterations, and each hat would
                                cost a convolution there); 0 or 1: off;
                                2 to 1024: that many                      */
  int precond_hodlr;       /**< thick graded grid, from 1000 nodes: 1
                                (default) the whole Jacobian factored as
                                a HODLR matrix (off-diagonal blocks
                                compressed to 1e-10; O(n^2 r) against
                                O(n^3)); 0: its LU by dgetrf.  The two
                                agree to the Newton tolerance            */
  int exact_jv;            /**< 1 (default): exact J*v through the FFT;
                                0: KINSOL's difference quotient           */
  long max_convolutions;   /**< work budget of one call of ehl_solve(),
                                ehl_solve_continuation() or ehl_compute():
                                residual evaluations plus J*v products
                                (each one FFT convolution on the thick
                                substrate), summed over all its grids and
                                continuation steps.  Once it is spent the
                                call ends with EHL_ENOCONV and says so, so
                                that no input runs unbounded; 0 (default):
                                EHL_DEFAULT_MAX_CONVOLUTIONS              */
  unsigned fftw_flags;     /**< FFTW planner flags; default FFTW_ESTIMATE
                                (deterministic)                           */
  int verbose;             /**< 0 silent (default); 1 one line per Newton
                                solve on stderr; 2 per Newton step        */
} ehl_tuning;

/** The driver of ehl_compute() and of a refinement family (ehl_family):
 * the error it aims at and the finest grid it may use. */
typedef struct {
  double tol;   /**< ehl_compute(): requested relative error of
                     c, A and B; default 1e-6                  */
  size_t max_n; /**< ehl_compute(): finest grid of the
                     automatic refinement; default 1 << 19 (a
                     thick solve there takes seconds; beyond,
                     refinement reports EHL_EACCURACY)         */
} ehl_driver;

/** Plain-data options: fill with ehl_options_default(), then change fields
 * of its three parts (opts.problem.substrate, opts.tuning.n,
 * opts.driver.tol). */
typedef struct {
  ehl_problem problem; /**< what is solved                          */
  ehl_tuning tuning;   /**< how one grid is solved                   */
  ehl_driver driver;   /**< what a refinement aims at                */
} ehl_options;

/** @brief Fill *opts with the defaults documented above. */
void ehl_options_default(ehl_options *opts);

/** A value with its estimated absolute error, and that error's budget
 * (ehl_compute(); a single solve reports no estimate: all 0).  error is
 * the sum of the three parts. */
typedef struct {
  double value;
  double error;          /**< discretization + domain + solver         */
  double discretization; /**< grid refinement: Richardson on n, n/2, ... */
  double domain;         /**< truncation of the domain: a solve on one 4x
                              longer at equal spacing in the overlap    */
  double solver;         /**< the finest grid's Newton tolerance and
                              round-off: one more Newton step's effect  */
} ehl_estimate;

/** Everything a solve reports (doc/model.md section 3). */
typedef struct {
  int converged;           /**< 1 only if our own residual test passed   */
  ehl_substrate substrate;
  double Lambda;           /**< entrainment speed                        */
  double T;                /**< applied torque (input)                   */
  ehl_estimate c;          /**< indentation                              */
  ehl_estimate A, B, E;    /**< torque integrals and pressure moment     */
  ehl_estimate h_min, x_h_min, h0, p_max, x_p_max;
  ehl_estimate outlet_offset; /**< x_h_min - 1: the outlet constriction's
                                   distance from the dry contact edge
                                   (thick; NAN thin: no constriction)     */
  ehl_estimate inlet_width;   /**< -1 - x_half, x_half < -1 the inlet
                                   point with p(x_half) = p(-1) / 2: the
                                   width of the inlet pressure rise; NAN
                                   where p has no such point             */
  ehl_estimate x_rupture;  /**< EHL_CAVITATION_REYNOLDS: the rupture
                                point, downstream, where p first reaches
                                -cavity_pressure: where the film equals
                                the full region's h_s (p' = 0), on the
                                film's local cubic between nodes; NAN
                                without cavitation or without a cavity.
                                With P = 0 every level has a node at the
                                rupture, and the bars extrapolate
                                (doc/model.md sec. 8)                   */
  ehl_estimate cavitated_length; /**< the cavity's length, rupture to
                                reformation; INFINITY (its bar too) where the
                                cavity reaches the domain's end and never
                                closes (P = 0 always: downstream the film
                                stays at the cavity pressure); NAN without
                                cavitation                                */
  ehl_estimate Omega;      /**< rotation rate for torque T               */
  ehl_estimate lambda;     /**< sliding speed Lambda - Omega             */
  ehl_estimate D;          /**< drag D R / (L a) = k_E E + T             */
  double load_error;       /**< |Int p - load| / load                    */
  double flux_error;       /**< max |h^3 p' - Lambda (h - h_s)| / Lambda h_s */
  double x_min, x_max;     /**< domain used                              */
  size_t n;                /**< grid points of the (finest) solve; for
                                EHL_GRID_CLUSTERED the intervals of its
                                uniform convolution grid, for
                                EHL_GRID_GRADED its intervals          */
  size_t nodes;            /**< unknown pressures of that grid (= n for
                                the uniform grid, n + 1 graded)        */
  ehl_grid grid;           /**< the node placement of that grid        */
  double dx_min;           /**< its finest spacing (in the edge layers) */
  int newton_iterations;   /**< total over the finest grid's solves      */
  int krylov_iterations;   /**< total over the finest grid's solves      */
  int continuation_steps;  /**< Lambda steps taken on the finest grid     */
  long convolutions;       /**< residual evaluations plus J*v products of
                                the finest grid's last solve (each one FFT
                                convolution on the thick substrate)       */
  long total_convolutions; /**< the same, over the whole call: all its
                                grids and continuation steps (what
                                max_convolutions bounds)                  */
  double residual;         /**< final relative residual (max norm); 1 if
                                it is undefined (a film h <= 0)           */
  double observed_order;   /**< grid-refinement order of c (0: unknown)   */
  int error_levels;        /**< grids behind the error estimates: n and
                                the next coarser ones, n/2, n/4, n/8 (up
                                to 4; 0: a single solve, no estimate)    */
  double wall_s;           /**< wall time of the whole call, seconds      */
  char message[256];       /**< why it failed, or "" on success          */
  double thickness;        /**< EHL_LAYER: its D and nu and base, as
                                solved (0, 0, bonded for the others)     */
  double poisson;
  ehl_layer_base base;
  double contact_halfwidth; /**< the dry contact's half-width: 1 (thick,
                                thin), a layer's b(D, nu) < 1            */
  int other_branch;        /**< ehl_compute, EHL_LAYER below Lambda = 0.1:
                                1 if a second solution was found at this
                                Lambda (near-dry starts continued up, the
                                branch between the folds of doc/model.md
                                sec. 7), on two of the call's coarsest
                                grids, both more than 10 tol from this
                                one; 0 if none was (no proof that this
                                one is unique)                           */
  size_t other_n;          /**< the finer of those grids (intervals)     */
  double other_c, other_A, other_B, other_h_min; /**< the second solution
                                on it (values of one grid, no estimate)  */
} ehl_result;

typedef struct ehl_solver ehl_solver;   /**< opaque */

/** @brief Make a solver for a fixed grid.
 * @param[in] opts  options (copied); NULL means defaults.  opts->tuning.n
 *                  must be >= 16 here (0 is replaced by 4096).
 * @param[in] Lambda_hint  target Lambda, used only to choose the automatic
 *                  domain when x_min = x_max = 0.
 * @param[out] out  the new solver.
 * @return EHL_SUCCESS, EHL_EINVAL, EHL_ENOMEM or EHL_EEXTERNAL. */
int ehl_solver_create(const ehl_options *opts, double Lambda_hint,
                      ehl_solver **out);

/** @brief Newton-Krylov solve at Lambda, starting from the solver's current
 * state (the previous solution, or the built-in initial guess).
 * On failure the previous state is restored. */
int ehl_solve(ehl_solver *s, double Lambda, double T, ehl_result *res);

/** @brief Reach Lambda from a cold start (or the current state) by
 * continuation in Lambda with adaptive steps. */
int ehl_solve_continuation(ehl_solver *s, double Lambda, double T,
                           ehl_result *res);

/** @brief Copy the current profiles; any pointer may be NULL.
 * Arrays have ehl_solver_size(s) entries. delta is the deflection term
 * (2/pi) Int ln|x-s| p ds (thick) or -p (thin), so h = -c + x^2 - delta. */
int ehl_solver_profile(const ehl_solver *s, double *x, double *p, double *h,
                       double *delta);

/** @brief Number of grid points. */
size_t ehl_solver_size(const ehl_solver *s);

/** @brief Detail of the last failure, or "" ; never NULL. */
const char *ehl_solver_last_error(const ehl_solver *s);

/** @brief Free a solver; NULL is allowed. */
void ehl_solver_free(ehl_solver *s);

/** Work counters of a solver since it was made, and the preconditioner it
 * chose (for benchmarks: what a solve cost and why). */
typedef struct {
  long residual_evals; /**< residual evaluations (each one deflection)   */
  long jv_evals;       /**< J*v products (each one deflection, thick)    */
  long pc_setups;      /**< preconditioner set-ups                       */
  int dense_pc;        /**< 1: the whole Jacobian preconditions (LU or
                            HODLR); 0: the near-field band              */
  int coarse_pc;       /**< 1: the band has the two-level coarse
                            correction on the contact                   */
} ehl_solver_stats;

/** @brief The counters of s into *st. */
int ehl_solver_get_stats(const ehl_solver *s, ehl_solver_stats *st);

/** The operators of one Newton step, one at a time (for benchmarks and
 * verification; a solve calls them itself).  Vectors have
 * ehl_solver_size() + 1 entries (p, then c), a pressure alone
 * ehl_solver_size(). */
typedef enum {
  EHL_OP_RESIDUAL = 0,      /**< out = F(u): (R), (E)/(W), (L)            */
  EHL_OP_DEFLECTION = 1,    /**< out = K in, in a pressure: the elastic
                                 operator alone (FFT, remap or dense
                                 product, as the grid has it); thick     */
  EHL_OP_JTIMES = 2,        /**< out = J(u) in                           */
  EHL_OP_PRECOND_SETUP = 3, /**< set the preconditioner up at u (in and
                                 out unused)                             */
  EHL_OP_PRECOND_SOLVE = 4  /**< out = P(u)^-1 in, after a set-up at u   */
} ehl_operator;

/** @brief Apply op at the state u.  EHL_EINVAL for a NULL argument, an
 * unknown op, or EHL_OP_DEFLECTION on the thin coating (no kernel). */
int ehl_solver_apply(ehl_solver *s, ehl_operator op, const double *u,
                     const double *in, double *out);

/** @brief Copy the current state (ehl_solver_size() + 1 values: p, then
 * c) into u. */
int ehl_solver_get_state(const ehl_solver *s, double *u);

/** @brief The cold-start state of s at Lambda (the dry or the rigid limit,
 * doc/model.md sec. 4) into u; s's own state is unchanged. */
int ehl_solver_cold_state(ehl_solver *s, double Lambda, double *u);

/** @brief Solve at Lambda with error estimates from grid refinement.
 *
 * Solves on grids of n, n/2, n/4 and n/8 points (n from
 * opts->tuning.n, or, if that is 0, doubled from a starting size until the
 * estimated relative error of c, A and B is below opts->driver.tol).
 * Reports the Richardson-extrapolated value where the observed order
 * supports it, with an error bar from the convergence of the
 * extrapolations (ehl-spectral(1), ACCURACY; res->error_levels says how
 * many grids it rests on).  One call of a refinement family made and freed
 * for it (ehl_family_create()); keep a family to read its finest grid or
 * to ask again at another torque.
 * @return EHL_SUCCESS, EHL_EINVAL, a negative code on failure
 *         (res->converged = 0 and res->message says why). */
int ehl_compute(const ehl_options *opts, double Lambda, double T,
                ehl_result *res);

/** @brief The layer's local compliance s = 2 D T'(0) ((1 - 2nu) D / (1 -
 * nu)^2 bonded, D slipping) and the coating's contact scale alpha, alpha^3
 * = 3 pi s / 8 (doc/model.md sec. 7); EHL_EINVAL outside D > 0, nu in [0,
 * 1/2]. */
int ehl_layer_compliance(double D, double nu, ehl_layer_base base,
                         double *s, double *alpha);

/** @brief The thin layer's Winkler limit in the layer's own units: the
 * coating solved by ehl_compute() at Lambda_thin = Lambda s / alpha^5 (opts
 * with the coating's substrate), its c, h_min, h0 times alpha^2, places
 * times alpha, p_max times alpha^2 / s, A, B, E times alpha^4 / s, bars
 * alike, and the torque balance of the layer at T (doc/model.md sec. 7).
 * opts->problem holds the layer's thickness, poisson and base; EHL_EINVAL
 * where s = 0 (the incompressible bonded layer has no Winkler limit). */
int ehl_layer_winkler_limit(const ehl_options *opts, double Lambda, double T,
                            ehl_result *res);

/** A refinement family: the driver context of ehl_compute().  It owns the
 * solvers of its grids n, n/2, n/4, n/8 (their nodes, kernel matrices or
 * FFTW plans, KINSOL and preconditioner), the domain's truncation pair,
 * and the work budget of a call (opts->tuning.max_convolutions).  The
 * levels of the last call are kept until the next one: its finest solver
 * stays readable, and a call at the same Lambda with another torque solves
 * nothing (T enters no solve: it re-applies the torque, doc/model.md sec.
 * 3, and gives what a new family would, bit for bit).  A new Lambda solves
 * afresh: the graded nodes and the domain depend on Lambda, so no plan of
 * one Lambda serves another, and a call's result never depends on the
 * calls before it. */
typedef struct ehl_family ehl_family; /**< opaque */

/** @brief A family of these options (copied; NULL: the defaults). */
int ehl_family_create(const ehl_options *opts, ehl_family **out);

/** @brief ehl_compute() with this family: the same result, bit for bit.
 * A call that fails (not EHL_SUCCESS or EHL_EACCURACY) keeps no levels. */
int ehl_family_compute(ehl_family *f, double Lambda, double T,
                       ehl_result *res);

/** @brief The finest grid's solver of the last call (for
 * ehl_solver_profile()), owned by the family: valid until its next call
 * or ehl_family_free(); NULL if the last call kept no levels. */
const ehl_solver *ehl_family_finest(const ehl_family *f);

/** @brief Free a family and its solvers; NULL is allowed. */
void ehl_family_free(ehl_family *f);

/** @brief A sweep over a list of Lambda by continuation, on `threads`
 * threads.
 *
 * The list is split into `threads` contiguous segments of near-equal length
 * (at most `count`, at most 64); each segment has its own solver on the
 * fixed grid opts->tuning.n, reaches its first Lambda by continuation from
 * the cold start and each next Lambda from the previous solution.  All
 * segments use one domain: opts' x_min, x_max, or, if both are 0, the
 * automatic domain
 * of the largest Lambda in the list.  Every point is converged to
 * opts->tuning.rtol on that grid, so the results equal the serial sweep's
 * (threads = 1) to solver tolerance, whatever the thread count.  The values
 * carry no error bars (error = 0; use ehl_compute() per point for them);
 * results[i].wall_s is the time spent on point i.
 *
 * A point that fails gets results[i].converged = 0 and a message; its
 * segment goes on from the last point that converged.
 * @param[in] opts     options (n > 0 required), copied
 * @param[in] Lambda   count values > 0, any order (sorted is cheapest)
 * @param[in] T        applied torque for Omega, lambda and D
 * @param[in] threads  >= 1
 * @param[out] results count entries, all filled
 * @return EHL_SUCCESS if every point converged; EHL_EINVAL (a bad
 *         argument), EHL_ENOMEM or EHL_EEXTERNAL (a solver could not be
 *         made): nothing solved, results untouched; otherwise the (negative)
 *         status of the lowest-index point that failed. */
int ehl_sweep(const ehl_options *opts, const double *Lambda, size_t count,
              double T, int threads, ehl_result *results);

/** @brief The library's parallel map: body(i, data) for every i in 0 ..
 * count-1, each exactly once, on up to `threads` threads (<= 0: the online
 * cores), the next index to the next free thread.  Given a commit,
 * commit(i, data) runs on the calling thread for i = 0, 1, 2, ... in
 * order, each as soon as body(i) has returned (so that results can be
 * written in order while the rest run); a nonzero return stops the map:
 * the threads finish the indices they hold and take no more, and
 * ehl_parallel_map returns that value.  Without a commit the calling
 * thread runs bodies too.  The worker threads block every signal, so that
 * signals reach the calling thread.  If no thread can be started,
 * everything runs on the calling thread, in order.
 * @return 0 once every index has run (and been committed), the nonzero
 *         commit that stopped it, or EHL_EINVAL (body NULL). */
int ehl_parallel_map(size_t count, int threads,
                     void (*body)(size_t i, void *data),
                     int (*commit)(size_t i, void *data), void *data);

/** @brief The coarsest grid (points) that resolves the edge boundary layers
 * at Lambda with the domain of opts: ehl_compute's automatic refinement
 * starts with n = 4 times this.  Useful to choose n for studies. */
size_t ehl_grid_size_hint(const ehl_options *opts, double Lambda);

/** @brief Post-processing of doc/model.md section 3: fill Omega, lambda
 * and D of res for torque T from its A, B, E (with propagated errors). */
void ehl_apply_torque(ehl_result *res, double T);


/* ---- studies (ehl_spectral --convergence, --boundary-layer) ------------ */

/** @brief Grid-refinement study: solve at Lambda on `levels` grids of
 * n0, 2 n0, 4 n0, ... points over one domain, each finer grid starting from
 * the coarser solution; rows[k] gets grid k's quantities (values only: the
 * differences between rows are the study).  With the Reynolds outlet on
 * the graded grid the levels are solved again with the finest one's
 * rupture (and reformation) pinned on a node of each (study.c), unless a
 * pinned level fails.
 * @return EHL_SUCCESS, or the status of the first grid that failed (its row
 * has converged = 0 and a message; later rows are left zero). */
int ehl_convergence_study(const ehl_options *opts, double Lambda, double T,
                          size_t n0, int levels, ehl_result *rows);

/** A power law y = prefactor x^exponent fitted by least squares in log-log
 * (GSL gsl_fit_linear); the _ci fields are half-widths of 95% confidence
 * intervals from the fit's covariance and Student's t with points - 2
 * degrees of freedom (the prefactor's by the delta method). */
typedef struct {
  double exponent, exponent_ci;
  double prefactor, prefactor_ci;
  double rms_log_residual;  /**< scatter of ln y about the fitted line     */
  size_t points;
  int corrections;          /**< ehl_fit_power_corrected(): the correction
                                 terms fitted (0 for ehl_fit_power())    */
  double correction_exponent; /**< their variable s = x^this (0: none)     */
} ehl_fit;

/** @brief Fit y = C x^k to m points with x > 0, y > 0 (m >= 3).
 * @return EHL_SUCCESS or EHL_EINVAL. */
int ehl_fit_power(size_t m, const double *x, const double *y, ehl_fit *fit);

/** @brief Fit y = C x^k (1 + q1 s + q2 s^2 + ...) as x -> 0, s = x^sp:
 * ln y = ln C + k ln x + sum_j b_j s^j, least squares (GSL
 * gsl_multifit_linear), with up to max_corrections terms, as many as
 * leave 2 degrees of freedom (m - 4 for two).  A power law whose first
 * corrections are left out biases k by their trend over the range, which
 * no scatter interval sees; so the _ci fields are the 95% intervals of
 * the fit (Student's t) plus the change of k and C from the fit with one
 * correction less, a bound on what the next term moves.  C and k are the
 * limit's (s -> 0).  With no room for a correction (m < 5) it is
 * ehl_fit_power().  fit->corrections says how many were fitted.
 * @return EHL_SUCCESS, EHL_EINVAL (m < 3, x or y not > 0, sp <= 0) or
 * EHL_ENOMEM. */
int ehl_fit_power_corrected(size_t m, const double *x, const double *y,
                            double sp, int max_corrections, ehl_fit *fit);



/* ---- physical units (doc/model.md sec. 1, 2; lib/units.c) ------------ */

/** The dimensional problem, SI units, per unit length of the cylinder. */
typedef struct {
  ehl_substrate substrate; /**< EHL_THICK or EHL_THIN                      */
  double radius;           /**< R [m], > 0                                 */
  double load;             /**< L [N/m], normal load per unit length, > 0  */
  double shear_modulus;    /**< G [Pa], > 0                                */
  double poisson;          /**< nu, in (-1, 1/2]; thin: in (-1, 1/2)       */
  double viscosity;        /**< mu [Pa s], > 0                             */
  double thickness;        /**< d [m], thin coating only (> 0); ignored
                                for the thick substrate                    */
} ehl_si_params;

/** The scales that make the problem dimensionless; every dimensionless
 * quantity q of ehl_result is q * (its scale) in SI. */
typedef struct {
  double a;          /**< contact half-width [m]: thick
                          sqrt(2 (1-nu) R L / (pi G)); thin
                          (3 L d R (1-2nu) / (4 G (1-nu)))^(1/3)          */
  double p_max;      /**< dry peak pressure [Pa]: 2 L/(pi a) thick,
                          3 L/(4 a) thin                                   */
  double film;       /**< film thickness and indentation scale a^2/(2R) [m] */
  double speed;      /**< speed scale [m/s]: Lambda = (v_w + R omega) /
                          speed; thick (1-nu) L^2 / (6 pi^2 mu G R), thin
                          L a^2 / (32 mu R^2)                              */
  double rotation;   /**< rotation-rate scale speed / R [rad/s]: omega =
                          Omega * rotation                                 */
  double torque;     /**< torque scale L a [N m / m]: T = torque / (L a)   */
  double force;      /**< horizontal force scale L a / R [N/m]: D_SI =
                          D * force                                        */
  double thickness_ratio; /**< d / a (thin; 0 thick): the Winkler model
                          needs d << a                                      */
} ehl_scales;

/** @brief The scales of the problem *p.
 * @return EHL_SUCCESS, or EHL_EINVAL (nothing written to *s) when a length,
 * modulus or viscosity is not positive and finite, nu is outside (-1, 1/2],
 * or nu = 1/2 with the thin coating (incompressible: no Winkler response).
 * If why is not NULL it receives a static text naming the bad field
 * ("" on success). */
int ehl_units_scales(const ehl_si_params *p, ehl_scales *s, const char **why);

/** What a dimensionless value measures (its scale in ehl_scales). */
typedef enum {
  EHL_UNIT_LENGTH = 0,   /**< x, contact positions: a                      */
  EHL_UNIT_FILM = 1,     /**< h, c: a^2 / (2R)                             */
  EHL_UNIT_PRESSURE = 2, /**< p: p_max                                     */
  EHL_UNIT_SPEED = 3,    /**< Lambda, lambda (v_w), Omega (R omega): speed  */
  EHL_UNIT_ROTATION = 4, /**< Omega as a rotation rate omega [rad/s]       */
  EHL_UNIT_TORQUE = 5,   /**< T: L a                                       */
  EHL_UNIT_FORCE = 6     /**< D: L a / R                                   */
} ehl_unit;

/** @brief Dimensionless value -> SI (value times the scale); NAN for an
 * unknown unit. */
double ehl_units_to_si(const ehl_scales *s, ehl_unit unit, double value);

/** @brief SI value -> dimensionless (value divided by the scale); the
 * inverse of ehl_units_to_si(). */
double ehl_units_from_si(const ehl_scales *s, ehl_unit unit, double value);


/* ---- rotation-translation coupling (doc/model.md sec. 3; coupling.c) - */

/** @brief k_T of the torque balance Omega = (Lambda/2)(1 - (3A - k_T T)/B):
 * 6 pi (thick), 16 (thin). */
double ehl_torque_factor(ehl_substrate substrate);

/** @brief The sliding speed lambda = Lambda - Omega(Lambda; T)
 * = (Lambda/2)(1 + (3A - k_T T)/B) of a solution with torque integrals
 * A, B (values only). */
double ehl_sliding_speed(ehl_substrate substrate, double Lambda, double A,
                         double B, double T);

/** Options of ehl_sliding_states(); fill with ehl_sliding_options_default(). */
typedef struct {
  double Lambda_min;   /**< search range; default 1e-3                    */
  double Lambda_max;   /**< default 1e4                                   */
  size_t points;       /**< log-spaced scan points of the range (>= 2);
                            default 36 (5 per decade)                    */
  double xtol;         /**< Brent: relative width of the final bracket in
                            Lambda on the fixed grid; default 1e-10      */
  int max_iter;        /**< Brent iterations per root; default 100        */
} ehl_sliding_options;

/** @brief Fill *so with the defaults documented above. */
void ehl_sliding_options_default(ehl_sliding_options *so);

/** One state with sliding speed lambda_s under torque T. */
typedef struct {
  ehl_estimate Lambda;     /**< the root of Lambda - Omega(Lambda; T) =
                                lambda_s, with its error bar: the error of
                                lambda at fixed Lambda divided by the slope */
  double slope;            /**< d lambda / d Lambda at the state: > 0 on a
                                rising branch, < 0 on a falling one       */
  int iterations;          /**< Brent iterations on the fixed grid        */
  ehl_result result;       /**< everything at Lambda.value, torque T: the
                                film data with error bars that include the
                                uncertainty of Lambda; Omega = Lambda -
                                lambda_s (its error is Lambda's), lambda =
                                lambda_s (error 0), D = k_E E + T          */
} ehl_state;

/** Most states ehl_sliding_states() reports. */
#define EHL_STATES_MAX 8

/** What ehl_sliding_states() found. */
typedef struct {
  size_t count;            /**< states found in the range, by Lambda       */
  ehl_state state[EHL_STATES_MAX];
  int below;               /**< 1: lambda_s lies strictly between 0 and
                                lambda(Lambda_min), so (lambda -> 0 as
                                Lambda -> 0) at least one more state has
                                Lambda < Lambda_min                       */
  int above;               /**< 1: lambda_s > lambda(Lambda_max), so
                                (lambda -> +inf) at least one more state
                                has Lambda > Lambda_max                   */
  double lambda_at_min;    /**< lambda of the scan at Lambda_min           */
  double lambda_at_max;    /**< and at Lambda_max                          */
  double lambda_extremum;  /**< the smallest lambda in the range (T > 0:
                                the most reversed sliding reachable):
                                refined and solved with error bars where
                                the minimum is interior, else the scan's  */
  double lambda_extremum_error; /**< its error bar; NAN: scan value only  */
  double Lambda_extremum;  /**< where it is (0 if not refined)            */
  size_t scan_points;      /**< points of the scan table used              */
  double wall_s;
  char message[256];       /**< why it failed, or ""                       */
} ehl_states;

/** @brief Scan table for ehl_sliding_states(): at each Lambda[i] a solve on
 * a fixed grid (opts->tuning.n if set and smaller, else twice
 * ehl_grid_size_hint()) with the automatic domain of that Lambda, from a
 * cold start; values only (error 0).  rows[i] is filled even on failure
 * (converged = 0).
 * @return EHL_SUCCESS, EHL_EINVAL, or the status of the first failure. */
int ehl_scan_table(const ehl_options *opts, const double *Lambda,
                   size_t count, ehl_result *rows);

/** @brief Every state with Lambda - Omega(Lambda; T) = lambda_s in
 * [so->Lambda_min, so->Lambda_max].
 *
 * g(Lambda) = lambda(Lambda; T) - lambda_s is scanned on a table (given, or
 * built with ehl_scan_table() on so->points log-spaced Lambda) for sign
 * changes; each bracket is refined by GSL's Brent method
 * (gsl_root_fsolver_brent, in ln Lambda) on warm-started solves on one
 * fixed grid; the root is then solved with ehl_compute() (error bars from
 * grid refinement) and corrected by one Newton step with the fixed grid's
 * slope.  Roots closer together than the table spacing (at a fold of
 * lambda(Lambda)) can be missed; the table's local extrema of lambda are
 * refined (GSL Brent minimizer) so that a fold inside a table interval is
 * split into its two brackets.  With opts->problem.cavitation the solves
 * have the Reynolds outlet (graded grid) and the torque balance its A and B
 * (doc/model.md sec. 8); a given table must come from solves with the same
 * outlet.
 * @param[in] table  NULL (build one), or count rows sorted by Lambda with
 *                   Lambda, A, B and converged set (e.g. from a sweep)
 * @return EHL_SUCCESS (out->count may be 0: no state in the range),
 *         EHL_EINVAL, or the negative status of a failed solve (out->message
 *         says where; states found before it are kept). */
int ehl_sliding_states(const ehl_options *opts, const ehl_sliding_options *so,
                       double lambda_s, double T, const ehl_result *table,
                       size_t count, ehl_states *out);

/** Interpolation of a table of solutions in ln Lambda (opaque). */
typedef struct ehl_table_interp ehl_table_interp;

/** @brief Interpolate rows (sorted by Lambda, converged ones only are used,
 * at least 5) with GSL's Akima spline (gsl_interp_akima: local, C1; it
 * beat Steffen and the natural cubic spline by 5x at 5 points per decade)
 * in ln Lambda: ln A, ln B, ln h_min, ln h0, ln p_max, and c, E directly;
 * their error bars linearly.  The rows are copied.
 * @return EHL_SUCCESS, EHL_EINVAL (fewer than 5 usable rows, unsorted, or
 * A, B, h_min, h0, p_max not positive) or EHL_ENOMEM. */
int ehl_table_interp_create(const ehl_result *rows, size_t count,
                            ehl_table_interp **out);

/** @brief The interpolated result at Lambda inside the table's range: c, A,
 * B, E, h_min, h0, p_max with errors: the rows' own, interpolated
 * linearly, plus the interpolation error, bounded by 4 w (1 - w) times the
 * largest leave-one-out error of the interval's four nearest rows (each
 * row's value against the interpolant through the others: the error of a
 * table twice as coarse; w the place in the interval), then Omega, lambda,
 * D for torque T (ehl_apply_torque()).  Other fields are zero; converged
 * = 1.
 * @return EHL_SUCCESS or EHL_EINVAL (Lambda outside the table). */
int ehl_table_interp_eval(const ehl_table_interp *t, double Lambda, double T,
                          ehl_result *r);

/** @brief The table's Lambda range. */
void ehl_table_interp_range(const ehl_table_interp *t, double *Lambda_min,
                            double *Lambda_max);

/** @brief Free; NULL is allowed. */
void ehl_table_interp_free(ehl_table_interp *t);

/* ---- constants (ehl-spectral --constants; lib/constants.c) ------------- */

/** A limit extrapolated to s = 0 from samples y(s_i). */
typedef struct {
  ehl_estimate limit;  /**< value: the degree-d fit at s = 0; error:
                            |high - low| + data_error                     */
  double high;         /**< degree-d least-squares polynomial at s = 0    */
  double low;          /**< degree-(d-1) polynomial (same points) at 0    */
  double data_error;   /**< sum |w_i| yerr_i, w the degree-d fit's weights */
  int converged;       /**< 0 if the error exceeds 10 % of the value      */
} ehl_limit;

/** @brief Extrapolate samples y_i at s_i > 0 (m of them, degree + 2 <= m
 * <= 64; yerr may be NULL) to s = 0 with polynomials in s of degree d and
 * d - 1 (1 <= d <= 6): the spread between the extrapolations with and
 * without the last correction term is the error bar.
 * @return EHL_SUCCESS or EHL_EINVAL. */
int ehl_extrapolate_limit(size_t m, const double *s, const double *y,
                          const double *yerr, int degree, ehl_limit *out);

/** One term s^power (ln s)^log_power of ehl_extrapolate_limit_terms(). */
typedef struct {
  double power;  /**< > 0, except the first term's 0 (the limit itself) */
  int log_power; /**< 0 to 4 */
} ehl_limit_term;

/** @brief Extrapolate samples y_i at s_i > 0 (nterms + 1 <= m <= 64) to
 * s = 0 by least squares on the given terms (2 <= nterms <= 16; terms[0]
 * = {0, 0}, every other power > 0): the fit by all terms against the fit
 * without the last is the error bar, as in ehl_extrapolate_limit(), which
 * is this with the terms s^0 .. s^degree.  For expansions with logs, e.g.
 * the thin coating's rolling ratio: 1, s, s^(3/2) ln s, s^(3/2), s^2.
 * @return EHL_SUCCESS or EHL_EINVAL. */
int ehl_extrapolate_limit_terms(size_t m, const double *s, const double *y,
                                const double *yerr, size_t nterms,
                                const ehl_limit_term *terms, ehl_limit *out);

/** @brief The boundary-layer study's local prefactors of A and B near dry
 * (thick): C_A = A / Lambda^(4/5) and K_B = (B - 2 Lambda / h0) /
 * Lambda^(4/5), their errors propagated from r's bars (the other fields of
 * the estimates are 0). */
void ehl_boundary_layer_prefactors(const ehl_result *r, ehl_estimate *C_A,
                          ehl_estimate *K_B);

/** The small-Lambda models of a prefactor q(Lambda) (s = Lambda^(1/5)). */
typedef enum {
  EHL_LIMIT_POWER = 0, /**< q0 + q1 s + q2 s^2: corrections in powers of
                            the layers' pressure scale                   */
  EHL_LIMIT_LOG = 1    /**< q0 + qL ln(1/Lambda) + q1 s: the contact's
                            h - h_s = h^3 p' / Lambda with the Hertz slope
                            gives A a term (2/5) H^3 Lambda^(4/5)
                            ln(1/Lambda), H = h0 / Lambda^(3/5)          */
} ehl_limit_model;

/** A least-squares fit of ehl_fit_prefactor(): coef[0..2] in the model's
 * order, with 95% intervals (Student t on the residual scatter). */
typedef struct {
  ehl_limit_model model;
  double coef[3], ci[3];
  double max_residual; /**< the largest |q_i - model(Lambda_i)|          */
  size_t points;
} ehl_limit_fit;

/** @brief Fit the model to m >= 5 samples q_i at Lambda_i > 0 (GSL
 * multifit).
 * @return EHL_SUCCESS, EHL_EINVAL (m < 5, a bad argument) or EHL_ENOMEM. */
int ehl_fit_prefactor(ehl_limit_model model, size_t m, const double *Lambda,
                      const double *q, ehl_limit_fit *fit);

/** @brief The model's formula, e.g. "q0 + q1 Lambda^(1/5) + q2
 * Lambda^(2/5)". */
const char *ehl_limit_form(ehl_limit_model model);

/** The closed form of the torque-free rotation rate over the whole range
 * (thick): Omega = lambda / (1 + 2 s), s = a lambda^p (1 + (lambda /
 * lc)^w)^((2/3 - p)/w), a = lc^(2/3 - p) / (2 K_third).  For any p, w, lc
 * it has both limits: Omega/lambda -> 1 as lambda -> 0 and Omega ->
 * K_third lambda^(1/3) as lambda -> inf. */
typedef struct {
  double p, w, lc, K_third;
  double max_rel_error; /**< of the fit, over its data                   */
  int iterations;       /**< GSL Nelder-Mead's                           */
  size_t points;
} ehl_omega_form;

/** @brief The closed form's Omega at lambda > 0. */
double ehl_omega_form_at(const ehl_omega_form *f, double lambda);

/** @brief Fit p, w and lc (least squares in ln Omega, GSL's Nelder-Mead
 * simplex from p = 1/2, w = lc = 1) to m >= 6 samples Omega_i > 0 at
 * lambda_i > 0, K_third > 0 given.
 * @return EHL_SUCCESS, EHL_EINVAL or EHL_ENOMEM. */
int ehl_fit_omega_form(size_t m, const double *lambda, const double *Omega,
                       double K_third, ehl_omega_form *form);

/** @brief (3A - B)/k_T: the torque below which Omega(Lambda; T) < 0 at a
 * solution with torque integrals A, B (doc/model.md sec. 3). */
double ehl_back_spin_torque(ehl_substrate substrate, double A, double B);

/** The rigid cylinder's film h = h0 + x^2 with the Reynolds outlet at
 * P = 0 (doc/model.md sec. 8), in X = x / sqrt(h0): the pressure
 * Lambda h0^(-3/2) Int_-inf^X (t^2 - X_r^2) / (1 + t^2)^3 dt up to the
 * rupture X_r where it returns to 0, its load (Lambda / h0) K, and the
 * torque integrals A = Lambda h0^(-1/2) a, B = Lambda h0^(-1/2) b over the
 * whole film (the cavity's full gap in B).  Their large-Lambda laws:
 * h0 / Lambda -> K / load (2K/pi thick, 3K/4 thin), x_r / sqrt(h0) -> X_r,
 * and the torque-free Omega / lambda -> (1 - r) / (1 + r), r = 3a / b, on
 * either substrate. */
typedef struct {
  double X_r;           /**< the rupture point, 0.4751299               */
  double K;             /**< the load's constant, 0.2039570             */
  double a, b;          /**< A and B per Lambda h0^(-1/2); b = pi        */
  double rolling_ratio; /**< (1 - r) / (1 + r), r = 3a / b               */
} ehl_rigid_cavity;

/** @brief The numbers of ehl_rigid_cavity from the closed antiderivatives
 * of (1 + t^2)^-n (n = 1, 2, 3) and X_r by GSL Brent to 1e-15.
 * @return EHL_SUCCESS, or EHL_EINVAL for a NULL out. */
int ehl_rigid_cavity_constants(ehl_rigid_cavity *out);

/** @brief The Lambda in [lo, hi] at which c (torque-free) crosses zero:
 * GSL Brent (gsl_root_fsolver_brent, in ln Lambda) on ehl_compute(opts)
 * solves; c(lo) and c(hi) must differ in sign.  root->error = (c's error
 * bar + |c|) at the root over |dc/dLambda|, plus the final bracket's
 * half-width.  slope (dc/dLambda) and solves (ehl_compute() calls) may be
 * NULL.
 * @return EHL_SUCCESS, EHL_EINVAL (not a bracket), or a solve's status. */
int ehl_c_zero(const ehl_options *opts, double lo, double hi,
               ehl_estimate *root, double *slope, int *solves);

#ifdef __cplusplus
}
#endif

#endif /* EHL_H */
