/* ehl.h -- soft elastohydrodynamic lubrication of a sliding, spinning cylinder.
 *
 * This header is the manual of libehl.  The physics, the scales and the
 * equation labels (R), (E), (W), (L) are those of FORMULATION.md.
 *
 * Lifecycle (FFTW/FINUFFT style):
 *
 *     ehl_options o;  ehl_options_default(&o);  o.n = 4096;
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
 * calls fftw_cleanup() and never installs a GSL error handler.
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
                             was not reached within the grid limit       */
} ehl_status;

/** @brief Static text for a status code; never NULL. */
const char *ehl_strerror(int status);

/** @brief Library version string, e.g. "0.1.0". */
const char *ehl_version(void);

/** Substrate model. */
typedef enum {
  EHL_THICK = 0,   /**< elastic half-space, log kernel (E), load pi/2 */
  EHL_THIN = 1     /**< thin compressible coating, Winkler (W), load 4/3 */
} ehl_substrate;

/** Discretization of the Couette flux Lambda h at cell faces (eq. R). */
typedef enum {
  EHL_UPWIND2 = 0, /**< second-order upwind (default): stable where the
                        film is thin and the Couette term dominates     */
  EHL_CENTRAL = 1, /**< central: second order, oscillates for coarse
                        grids at small Lambda                           */
  EHL_UPWIND1 = 2  /**< first-order upwind: stable, O(dx) biased       */
} ehl_scheme;

/** Nonlinear solver. */
typedef enum {
  EHL_NEWTON_KRYLOV = 0, /**< KINSOL GMRES, FFT J*v, banded preconditioner
                              (default)                                  */
  EHL_DENSE = 1          /**< baseline: Newton with the full dense Jacobian
                              (exact influence coefficients) and LAPACKE
                              dgetrf/dgetrs; O(n^3) per step              */
} ehl_method;

/** Plain-data options: fill with ehl_options_default(), then change fields. */
typedef struct {
  ehl_substrate substrate; /**< EHL_THICK (default) or EHL_THIN            */
  size_t n;                /**< grid points; 0 (default): chosen from
                                Lambda and tol by ehl_compute()           */
  double x_min, x_max;     /**< domain; 0, 0 (default): chosen from
                                max(1, sqrt|c|) for the target Lambda     */
  double domain_factor;    /**< automatic domain is [-f L, f L] with
                                L = max(1, sqrt|c_estimate|); 0 (default):
                                f = 8 for Lambda < 0.05, 16 below 0.5,
                                32 above (the tails' corrections grow
                                with Lambda)                              */
  double tol;              /**< ehl_compute(): requested relative error of
                                c, A and B; default 1e-6                  */
  ehl_method method;       /**< default EHL_NEWTON_KRYLOV                  */
  ehl_scheme scheme;       /**< Couette flux scheme; default EHL_UPWIND2  */
  int farfield;            /**< 1 (default): the pressure tails beyond the
                                domain, p ~ -+Lambda/(3 x^3), enter the
                                boundary values, the deflection and the
                                integrals A, B, E; 0: plain p = 0 at the
                                ends and no tail terms                    */
  double rtol;             /**< Newton: scaled residual norm target;
                                default 1e-11                             */
  int max_newton;          /**< Newton steps per solve; default 50        */
  int krylov_dim;          /**< GMRES restart length; default 40          */
  int precond_band;        /**< half bandwidth of the near-field kernel in
                                the banded preconditioner; default 8;
                                0 disables the preconditioner             */
  int exact_jv;            /**< 1 (default): exact J*v through the FFT;
                                0: KINSOL's difference quotient           */
  size_t max_n;            /**< ehl_compute(): finest grid allowed;
                                default 1 << 20                           */
  unsigned fftw_flags;     /**< FFTW planner flags; default FFTW_ESTIMATE
                                (deterministic)                           */
  int verbose;             /**< 0 silent (default); 1 one line per Newton
                                solve on stderr; 2 per Newton step        */
} ehl_options;

/** @brief Fill *opts with the defaults documented above. */
void ehl_options_default(ehl_options *opts);

/** A value with its estimated absolute error (from grid refinement). */
typedef struct {
  double value;
  double error;
} ehl_estimate;

/** Everything a solve reports (FORMULATION.md section 3). */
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
  ehl_estimate Omega;      /**< rotation rate for torque T               */
  ehl_estimate lambda;     /**< sliding speed Lambda - Omega             */
  ehl_estimate D;          /**< drag D R / (L a) = k_E E + T             */
  double load_error;       /**< |Int p - load| / load                    */
  double flux_error;       /**< max |h^3 p' - Lambda (h - h_s)| / Lambda h_s */
  double x_min, x_max;     /**< domain used                              */
  size_t n;                /**< grid points of the (finest) solve        */
  int newton_iterations;   /**< total over the finest grid's solves      */
  int krylov_iterations;   /**< total over the finest grid's solves      */
  int continuation_steps;  /**< Lambda steps taken on the finest grid     */
  long convolutions;       /**< residual evaluations plus J*v products of
                                the finest grid's last solve (each one FFT
                                convolution on the thick substrate)       */
  double residual;         /**< final scaled residual norm (max norm)     */
  double observed_order;   /**< grid-refinement order of c (0: unknown)   */
  double wall_s;           /**< wall time of the whole call, seconds      */
  char message[256];       /**< why it failed, or "" on success          */
} ehl_result;

typedef struct ehl_solver ehl_solver;   /**< opaque */

/** @brief Make a solver for a fixed grid.
 * @param[in] opts  options (copied); NULL means defaults.  opts->n must be
 *                  >= 16 here (0 is replaced by 4096).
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

/** @brief Solve at Lambda with error estimates from grid refinement.
 *
 * Solves on grids of n, n/2 and n/4 points (n from opts, or, if opts->n
 * is 0, doubled from a starting size until the estimated relative error of
 * c, A and B is below opts->tol).  Reports the Richardson-extrapolated value
 * where the observed order supports it, with an error bar.
 * @param[out] finest  if not NULL, receives the finest grid's solver (for
 *                     profiles); the caller frees it.
 * @return EHL_SUCCESS, EHL_EINVAL, a negative code on failure
 *         (res->converged = 0 and res->message says why). */
int ehl_compute(const ehl_options *opts, double Lambda, double T,
                ehl_result *res, ehl_solver **finest);

/** @brief A sweep over a list of Lambda by continuation, on `threads`
 * threads.
 *
 * The list is split into `threads` contiguous segments of near-equal length
 * (at most `count`, at most 64); each segment has its own solver on the
 * fixed grid opts->n, reaches its first Lambda by continuation from the cold
 * start and each next Lambda from the previous solution.  All segments use
 * one domain: opts' x_min, x_max, or, if both are 0, the automatic domain
 * of the largest Lambda in the list.  Every point is converged to
 * opts->rtol on that grid, so the results equal the serial sweep's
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

/** @brief The coarsest grid (points) that resolves the edge boundary layers
 * at Lambda with the domain of opts: ehl_compute's automatic refinement
 * starts with n = 4 times this.  Useful to choose n for studies. */
size_t ehl_grid_size_hint(const ehl_options *opts, double Lambda);

/** @brief Post-processing of FORMULATION.md section 3: fill Omega, lambda
 * and D of res for torque T from its A, B, E (with propagated errors). */
void ehl_apply_torque(ehl_result *res, double T);


/* ---- studies (ehl_spectral --convergence, --boundary-layer) ------------ */

/** @brief Grid-refinement study: solve at Lambda on `levels` grids of
 * n0, 2 n0, 4 n0, ... points over one domain, each finer grid starting from
 * the coarser solution; rows[k] gets grid k's quantities (values only: the
 * differences between rows are the study).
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
} ehl_fit;

/** @brief Fit y = C x^k to m points with x > 0, y > 0 (m >= 3).
 * @return EHL_SUCCESS or EHL_EINVAL. */
int ehl_fit_power(size_t m, const double *x, const double *y, ehl_fit *fit);

#ifdef __cplusplus
}
#endif

#endif /* EHL_H */
