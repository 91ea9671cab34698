/* estimate.c -- numbers with error bars: solves on grids n, n/2, n/4, n/8
 * of one domain, the observed order, Richardson extrapolation, automatic
 * refinement to a requested tolerance, and the torque post-processing of
 * doc/model.md section 3. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "solver_impl.h"

#define LEVELS 4
/* The first grid of the automatic refinement on the graded grid where its
 * layers are thickest (graded_start below scales it for thinner ones): its
 * n/8 level, 200 intervals, is the coarsest whose error is in the
 * asymptotic range (observed orders of A at 1e-12 from 200, 400, 800: 2.07;
 * from 100: 3.1).  With EHL_MIDPOINT it meets tol 1e-6 on c, A and B down
 * to Lambda ~ 1e-6 (worst bar 2.9e-7 there). */
#define GRADED_START ((size_t)1600)

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Raw differences d and d_coarse (= q(n/2) - q(n/4) for d = q(n) - q(n/2))
 * that behave like a second-order scheme in its asymptotic range: same
 * sign and an observed order between 1.6 and 3.5 (a third-order term still
 * contributes at the coarser grids). */
static int asymptotic_pair(double d, double d_coarse)
{
  double order;
  if (d == 0 || d_coarse == 0 || d * d_coarse < 0)
    return 0;
  order = log2(fabs(d_coarse / d));
  return order > 1.6 && order < 3.5;
}

/* The largest ratio |e2 / e1| of successive Richardson differences
 * (below) read as steady convergence rather than a cancellation in e1: on
 * the graded grid, and on the others (uniform and clustered). */
#define R_STEADY_GRADED 32.0
#define R_STEADY_OTHER 16.0

/* Combine a quantity from grids n (q[0]), n/2 (q[1]), n/4 (q[2]) and, when
 * there are four levels, n/8 (q[3]).  A second-order scheme has error
 * C2 dx^2 + C3 dx^3 + ...: the Richardson value R(n) = q0 + (q0 - q1)/3
 * removes the first term.
 *
 * Four levels give three Richardson values R(n), R(n/2), R(n/4), with
 * differences e1 = R(n) - R(n/2) and e2 = R(n/2) - R(n/4).  When the raw
 * differences are in the asymptotic range and the R converge geometrically
 * at a plausible rate, 4 <= r = |e2 / e1| <= R_STEADY_OTHER (16), the
 * limit lies within |e1| / (r - 1) of R(n), r capped at 8 (the dx^3 term
 * Richardson leaves behind).  A larger ratio may be a chance cancellation
 * (Lambda = 100, A at n = 8192: e1 = 6e-6 and e2 = 4e-4, while the true
 * error is 4.8e-5): the error is then the next difference if the ratio were
 * 8, |e2| / 8.  The factor 1.25 is the usual safety factor of three-grid
 * estimates.  Measured against the Richardson limits of grids 4x to 16x
 * finer (c, A and B at 123 grids: thick and thin, clustered and uniform,
 * Lambda = 1e-8 to 100), this error is a median 1.6x the true one and
 * 0.98x at the least; the three-level rule below, alone, was a median 8x
 * above the true error and 7.4x below it at worst.
 *
 * On the graded grid (its nodes a smooth map of i / N) ratios from 16 to
 * R_STEADY_GRADED (32) of one sign are steady convergence: its R(n)
 * converge like dx^4 (ratio 16) on the thin coating, and near dry
 * (thick) at 20 to 60 before they settle at 8 (B at Lambda = 1e-12,
 * R(800) .. R(6400): 58, 29, 18).  Read as cancellations, their bars were
 * 25 to 200 times the true error (B at 1e-12 on n = 3200: 1.5e-5 relative
 * against 1.9e-7, which sent the default refinement to 6400 nodes); as
 * steady convergence capped at 8 they were 1.8x to 10.6x the true error in
 * all 25 such cases measured (thick, Lambda = 1e-12 .. 100 on n = 1600,
 * thin, 1e-10 .. 1e6 on n = 1600 .. 12800, against R of grids 4x finer;
 * doc/performance-graded.md).  There e1 and e2 of opposite signs are no
 * geometric convergence at any ratio: thick, Lambda = 3e-11, A on n = 1600
 * had e2 / e1 = -15.8, the R(n) crossing the limit, and the bar of ratio 8
 * was 0.76 of the true error; as a cancellation it is 10x (and the two
 * such cases of doc/audit.md, finding 4, thin Lambda = 0.3 x_h_min and
 * 4.398901512 h_min, 1.36x and 1.35x beyond their bars, are 6.2x and 2.9x
 * inside them).  The uniform
 * and clustered grids keep 16, sign or not: with 32 there, t-estimate's
 * clustered A at Lambda = 1 and 0.01 had bars of 0.90 and 0.96 of the
 * difference to grids 8x finer.
 *
 * Otherwise, with an observed order near 2, R(n) is reported and its error
 * bar is |R(n) - R(n/2)|; else q0 with the full difference.  Returns the
 * observed order of (n, n/2, n/4).
 *
 * ehl_richardson_capped takes the cap of r: 8 above, 4 for the quantities
 * read at a discrete extremum or crossing (h_min, p_max, their positions,
 * outlet_offset, inlet_width).  Where that point falls between the nodes
 * changes with n, so their dx^3 term is not smooth in n, and their R(n)
 * converge at no steady ratio: Lambda = 4.62, h_min from n = 200 to 6400,
 * e2/e1 = 8.5, 5.3, 7.7, and the cap 8 left R(1600)'s true error 1.1e-7
 * above its bar 9.7e-8.  With the cap 4 only R's second-order convergence
 * is assumed. */
double ehl_richardson(const double *q, int levels, ehl_estimate *out)
{
  return ehl_richardson_capped(q, levels, 8.0, out);
}

static double richardson(const double *q, int levels, double r_cap,
                         int place, int steady, int graded,
                         ehl_estimate *out);

double ehl_richardson_capped(const double *q, int levels, double r_cap,
                             ehl_estimate *out)
{
  return richardson(q, levels, r_cap, 0, 1, 0, out);
}

double ehl_richardson_graded(const double *q, int levels, double r_cap,
                             ehl_estimate *out)
{
  return richardson(q, levels, r_cap, 0, 1, 1, out);
}

/* place = 1: a place read between the nodes (x_h_min, x_p_max,
 * outlet_offset, inlet_width), with the cap 4.  Without the n/8 level's
 * evidence of a steady ratio its R(n) need not converge monotonically (R(1600) of
 * x_p_max at Lambda = 1 was 2.2x farther from the limit than R(800), 1.9x
 * its bar): its bar is then no less than its own correction d01 / 3.  The
 * values there (h_min, p_max) converge cleanly at order 2 and keep the
 * plain cap (with the floor h_min's bars were 2e-4 relative at 1e-3 to
 * 1e-5, 20x their differences). */
static double richardson(const double *q, int levels, double r_cap,
                         int place, int steady, int graded,
                         ehl_estimate *out)
{
  double d01 = q[0] - q[1], order = 0.0;
  if (levels >= 3) {
    double d12 = q[1] - q[2];
    if (d01 != 0 && d12 != 0 && d01 * d12 > 0)
      order = log2(fabs(d12 / d01));
  }
  if (levels >= 4 && asymptotic_pair(d01, q[1] - q[2]) &&
      asymptotic_pair(q[1] - q[2], q[2] - q[3])) {
    double e1 = (4 * d01 - (q[1] - q[2])) / 3;           /* R(n) - R(n/2) */
    double e2 = (4 * (q[1] - q[2]) - (q[2] - q[3])) / 3; /* R(n/2) - R(n/4) */
    if (fabs(e2) >= 4 * fabs(e1)) {
      /* graded: e1 and e2 of one sign, up to R_STEADY_GRADED (above) */
      double r_max = graded ? R_STEADY_GRADED : R_STEADY_OTHER;
      int monotone = graded ? e1 * e2 > 0 : e1 != 0;
      double r = monotone && fabs(e2) <= r_max * fabs(e1) ? fabs(e2 / e1)
                                                          : INFINITY;
      out->value = q[0] + d01 / 3;
      out->discretization =
          1.25 * (isfinite(r) ? fabs(e1) / (fmin(r, r_cap) - 1)
                              : fmax(fabs(e1), fabs(e2) / r_cap));
      /* steady = 0 (a pinned family, combine_levels): no steady ratio is
       * assumed, only that R(n) is at least 4x nearer than R(n/2) */
      if (steady != 1)
        out->discretization = fmax(out->discretization, 1.25 * fabs(e2) / 4);
      out->error = out->discretization + 1e-13 * fabs(q[0]);
      return order;
    }
  }
  if (order > 1.6 && order < 2.6) {
    /* Richardson on (n, n/2) and on (n/2, n/4): their difference,
     * (4 d01 - d12) / 3, is the error of the coarser extrapolation and so
     * bounds that of the finer one */
    double d12 = q[1] - q[2];
    out->value = q[0] + d01 / 3;
    out->discretization = fabs(4 * d01 - d12) / 3;
    if (place) /* a place: see above */
      out->discretization = fmax(out->discretization, fabs(d01) / 3);
    /* steady = 2 (a family with both free boundaries pinned): R(n) not
     * seen 4x nearer than R(n/2), and |R(n) - R(n/2)| bounds its error only
     * for a ratio of 2 or more; thick Lambda = 1e-3, P = 0.01, h0: R(400),
     * R(800), R(1600) off by -4e-11, -6.5e-10, -3.1e-10 (a ratio of 2.1),
     * the bar 3.4e-10 1.03x short.  1.25 |R(n) - R(n/2)| covers a ratio
     * down to 1.8 */
    if (steady == 2 && levels >= 4)
      out->discretization *= 1.25;
  } else {
    out->value = q[0];
    out->discretization = levels >= 3
                              ? fmax(fabs(d01), 0.5 * fabs(q[1] - q[2]))
                              : fabs(d01);
  }
  /* the solver tolerance and round-off bound what refinement can show
   * (ehl_compute replaces this by the budget of budget.c) */
  out->error = out->discretization + 1e-13 * fabs(q[0]);
  return order;
}

/* With a cavity (doc/model.md sec. 8) the discrete rupture sits at a node,
 * and the error carries a part whose sign and size follow the rupture's
 * place in its cell: thin, Lambda = 1, A's differences fell 4x per
 * doubling to n = 102400 (3.5e-9), then turned (-1.3e-9), and the
 * extrapolation from n = 12800 .. 1600 missed the limit by 1.9e-9 with a
 * bar of 4.5e-10.  Extrapolation is not trusted there: the finest value,
 * with the bar of its last differences, max(|d01|, |d12| / 2) (2.2e-7,
 * covering the 7.2e-8 that n = 12800 is off). */
static double richardson_free_boundary(const double *q, int levels,
                                       ehl_estimate *out)
{
  double d01 = q[0] - q[1], order = 0.0;
  if (levels >= 3 && d01 * (q[1] - q[2]) > 0)
    order = log2(fabs((q[1] - q[2]) / d01));
  out->value = q[0];
  out->discretization = levels >= 3 ? fmax(fabs(d01), 0.5 * fabs(q[1] - q[2]))
                                    : fabs(d01);
  out->error = out->discretization + 1e-13 * fabs(q[0]);
  return order;
}

/* The rupture pinned on a node of every level (pin_rupture below): the
 * pin's place x1, the first pin's x0, and one level (2N; 4N for two
 * pins) solved on both pins, probe on x0 and level on x1.  A cavity that
 * closes in the domain (two = 1) pins its reformation too, at x1f (first
 * x0f): probe on both first pins, probe_r on the first rupture pin x0 with
 * x1f, level on x1 and x1f, so that each pin's part is seen alone
 * (pin_bias). */
typedef struct {
  double x0, x1;
  ehl_result probe, level;
  size_t probe_n; /* the probe's intervals: 2N, or 4N for two pins */
  int two;
  double x0f, x1f;
  ehl_result probe_r;
} rupture_pin;

/* A level's reformation, rupture plus cavitated length (NAN: none) */
static double reformation(const ehl_result *r)
{
  return r->x_rupture.value + r->cavitated_length.value;
}

/* A pinned family's Richardson values converge at no steady ratio (thick
 * Lambda = 1, B on levels 200 .. 6400: e2/e1 = 7.4, 4.4, 6.8, and the cap
 * 8 left R(1600) 1.33x beyond its bar; Lambda = 0.3, h_min: R(400),
 * R(800), R(1600) off by 7.2e-8, -2.7e-8, -9.0e-9; Lambda = 0.03, h_min:
 * 5.1e-8, -4.0e-9, -3.8e-9, a plateau that the ratio rule took for
 * convergence, bar 2.4e-10 against 3.8e-9): there every quantity takes the
 * cap 4, and its bar is at least 1.25 |e2| / 4, R's second-order
 * convergence from R(n/2) alone (richardson's steady = 0).
 *
 * The pin's own part of a bar.  A pin off the rupture by e leaves the
 * rupture at the fraction e / dx of its cell, and the error's part that
 * follows that fraction is even in it (the pressure meets -P with a
 * double root): a bias g e^2 that does not shrink with n (thick Lambda =
 * 1e-3, levels 200 .. 6400: pins 2.4e-5 and 9e-7 off moved A's
 * extrapolation by 4.4e-10 and 6.2e-13, the ratio of e^2).  The probe's
 * change between the pins, at least g (e0^2 - e1^2), scaled by (e1 /
 * e0)^2 and doubled, bounds it at e1 = |x_rupture - x1| + its
 * discretization bar. */
static double pin_bias(const rupture_pin *pin, const ehl_result *out,
                       const ehl_estimate *reform, double probe,
                       double probe_r, double level)
{
  double e1 = fabs(out->x_rupture.value - pin->x1) +
              out->x_rupture.discretization; /* the domain's part moves the
                                                discrete rupture and the
                                                pin's reference alike */
  double e0 = fabs(out->x_rupture.value - pin->x0);
  double r = e0 > e1 ? e1 / e0 : 1.0;
  double b;
  if (!pin->two) {
    b = 2 * fabs(probe - level) * r * r;
  } else {
    /* Two pins, each bounded alone: a bias g_r e_r^2 + g_f e_f^2, and
     * probe_r - level moves the rupture pin only (x0 against x1, both on
     * x1f), probe - probe_r the reformation pin only (x0f against x1f, both
     * on x0).  One probe moving both pins would see g_r (e0^2 - e1^2) + g_f
     * (e0f^2 - e1f^2), whose terms may cancel (g_r and g_f of either
     * sign); the two bounds, added in absolute value, cannot.  The cross
     * term, of the rupture pin's move times the reformation's, is of the
     * order of their product and the change of g_f with the rupture pin:
     * bounded too by probe - probe_r, measured at x0 rather than x1. */
    double e1f = fabs(reform->value - pin->x1f) + reform->discretization;
    double e0f = fabs(reform->value - pin->x0f);
    double rf = e0f > e1f ? e1f / e0f : 1.0;
    b = 2 * fabs(probe_r - level) * r * r +
        2 * fabs(probe - probe_r) * rf * rf;
  }
  return isfinite(b) ? b : INFINITY;
}

static void combine_levels(ehl_result *lv, int levels,
                           const rupture_pin *pin, int graded,
                           ehl_result *out)
{
  double q[LEVELS] = {0};
  /* a free boundary that is no node (pin NULL): no extrapolation */
  int cavity = isfinite(lv[0].x_rupture.value) && !pin;
  /* the reformation, pinned (pin->two): its estimate without its pin's
   * part, for pin_bias's distance of the pin x1f from it */
  ehl_estimate reform = {0};
  if (pin && pin->two) {
    for (int k = 0; k < levels; k++)
      q[k] = reformation(&lv[k]);
    richardson(q, levels, 4.0, 1, 2, 0, &reform);
  }
/* richardson's steady: 1 plain, 0 pinned, 2 both free boundaries pinned */
#define STEADY (pin == NULL ? 1 : pin->two ? 2 : 0)
/* place: a place read between the nodes (place in richardson) */
#define COMBINE(field, r_cap, place)                                         \
  do {                                                                       \
    for (int k = 0; k < levels; k++)                                         \
      q[k] = lv[k].field.value;                                              \
    if (cavity)                                                              \
      richardson_free_boundary(q, levels, &out->field);                      \
    else                                                                     \
      richardson(q, levels, pin ? 4.0 : r_cap, place, STEADY,                \
                 graded && !pin, &out->field);                               \
    if (pin) {                                                               \
      double b_ = pin_bias(pin, out, &reform, pin->probe.field.value,        \
                           pin->probe_r.field.value,                         \
                           pin->level.field.value);                          \
      out->field.discretization += b_;                                       \
      out->field.error += b_;                                                \
    }                                                                        \
  } while (0)
  COMBINE(x_rupture, 4.0, 1); /* first: the others' pin_bias reads it */
  COMBINE(A, 8.0, 0);
  COMBINE(B, 8.0, 0);
  COMBINE(E, 8.0, 0);
  /* h0: the exact film at 0, which is no node above Lambda = 1/2 (the
   * domain is not symmetric there): its R(n) converged at a ratio of 6.4
   * at Lambda = 0.7, and the cap 8 left R(1600) 1.1x beyond its bar */
  COMBINE(h0, 4.0, 0);
  /* at an extremum or crossing (see above): their R(n) converge at no
   * steady ratio, and it fell to 2.9 (thin Lambda = 4, h_min: 1.29x beyond
   * the cap 4's bar; doc/audit.md, finding 4), so the cap 2, a bar of
   * 1.25 |R(n) - R(n/2)| (replayed over 242 thin values, it covered all 61
   * that references resolve) */
  COMBINE(h_min, 2.0, 0);
  COMBINE(p_max, 2.0, 0);
  COMBINE(x_h_min, 2.0, 1);
  COMBINE(x_p_max, 2.0, 1);
  COMBINE(outlet_offset, 2.0, 1);
  COMBINE(inlet_width, 2.0, 1);
  COMBINE(cavitated_length, 4.0, 1);
#undef COMBINE
  for (int k = 0; k < levels; k++)
    q[k] = lv[k].c.value;
  out->observed_order =
      cavity ? richardson_free_boundary(q, levels, &out->c)
             : richardson(q, levels, pin ? 4.0 : 8.0, 0, STEADY,
                          graded && !pin, &out->c);
  if (pin) {
    double b = pin_bias(pin, out, &reform, pin->probe.c.value,
                        pin->probe_r.c.value, pin->level.c.value);
    out->c.discretization += b;
    out->c.error += b;
  }
#undef STEADY
}

/* The error that tol bounds: relative to max(|q|, q_scale), with q_scale 1
 * for c (its size in both limits: c_dry = 1.19 thick, 1 thin; so that
 * its zero near Lambda = 4.62 asks for an absolute 1e-6 there) and 0 for A
 * and B, which never vanish. */
static double relative_error(const ehl_result *r, double ec, double eA,
                             double eB)
{
  double e = ec / fmax(fabs(r->c.value), EHL_C_SCALE);
  e = fmax(e, eA / fabs(r->A.value));
  e = fmax(e, eB / fabs(r->B.value));
  return isfinite(e) ? e : INFINITY;
}

static double worst_relative_error(const ehl_result *r)
{
  return relative_error(r, r->c.error, r->A.error, r->B.error);
}

/* the part of it that refinement cannot reduce */
static double fixed_relative_error(const ehl_result *r)
{
  return relative_error(r, r->c.domain + r->c.solver,
                        r->A.domain + r->A.solver, r->B.domain + r->B.solver);
}


/* The graded grid's first n.  A boundary layer holds a share 2 asinh(1) /
 * range of the nodes, and the map's range grows like ln(1/d) as the
 * layers thin (ehl_graded_range on the default domain: 1.18 at Lambda =
 * 1e-6, 1.36 at 1e-8, 1.54 at 1e-10, 1.72 at 1e-12 times that of 1e-4),
 * so the first n
 * grows with it, in steps whose n/8 level is in the asymptotic range:
 * measured worst relative bars of c, A and B at tol 1e-6, n = 2400: 1.9e-7
 * at 1e-9, 4.6e-6 at 1e-10; n = 3200: 1.0e-7 at 1e-10.  (Scaling n with
 * the range exactly, rounded to 200, started 1e-10 at 2600, which missed
 * tol and refined to 5200: 3.5 s against 1.3 s.) */
static size_t graded_start(const ehl_options *o, double Lambda)
{
  ehl_grid_spec g = {0}, ref;
  double X = ehl_domain_halfwidth(o, Lambda), ratio;
  g.Lambda = Lambda;
  g.Lh = ehl_problem_length(&o->problem, Lambda);
  g.model = ehl_model_of(o->problem.substrate);
  g.x_min =
      o->problem.x_min != 0 || o->problem.x_max != 0 ? o->problem.x_min : -X;
  g.x_max =
      o->problem.x_min != 0 || o->problem.x_max != 0 ? o->problem.x_max : X;
  ref = g;
  ref.Lambda = 1e-4;
  ref.Lh = ehl_horizontal_length(o->problem.substrate, 1e-4);
  X = ehl_domain_halfwidth(o, 1e-4);
  ref.x_min = -X;
  ref.x_max = X;
  ratio = ehl_graded_range(&g) / ehl_graded_range(&ref);
  /* beyond 1.75 (Lambda below about 5e-13) the refinement must end on
   * EHL_GRADED_MAX_N itself, the doublings of 1600 stopping at 6400:
   * Lambda = 1e-13 missed tol there (1.5e-6) and meets it on 8192 */
  return ratio <= 1.25 ? GRADED_START
         : ratio <= 1.5  ? 3 * GRADED_START / 2
         : ratio <= 1.75 ? 2 * GRADED_START
                         : EHL_GRADED_MAX_N / 2;
}

/* The first grid of the automatic refinement: its coarsest level (n/4)
 * must resolve the edge boundary layers, of width ~ Lambda^(2/5) (thick) or
 * Lambda^(1/2) (thin) (doc/model.md sec. 4), with about eight points. */
static size_t starting_size(const ehl_options *o, double Lambda)
{
  size_t n = o->tuning.grid == EHL_GRID_GRADED
                 ? graded_start(o, Lambda)
                 : 4 * ehl_grid_size_hint(o, Lambda);
  return n < o->driver.max_n ? n : o->driver.max_n;
}

size_t ehl_grid_size_hint(const ehl_options *opts, double Lambda)
{
  ehl_options o;
  const ehl_model *m;
  double width, coarse;
  size_t n;
  if (opts)
    o = *opts;
  else
    ehl_options_default(&o);
  m = ehl_model_of(o.problem.substrate);
  if (!(Lambda > 0) || !isfinite(Lambda) || !m)
    return 0;
  if (o.tuning.grid == EHL_GRID_GRADED)
    return graded_start(&o, Lambda) / 4; /* as many nodes in every layer */
  width = fmin(1.0, pow(Lambda, m->layer_exponent));
  coarse = 2 * ehl_domain_halfwidth(&o, Lambda) / (width / 8);
  n = m->uniform_start;
  while (n < coarse && n < ((size_t)1 << 24))
    n *= 2;
  return n;
}

/* Solve on s: from the next coarser grid's state if given, else (or if that
 * fails) by continuation from a cold start. */
static int solve_level(ehl_solver *s, ehl_solver *coarse, double Lambda,
                       double T, ehl_result *res)
{
  if (coarse && ehl_handover(s, coarse, Lambda, T, res) == EHL_SUCCESS)
    return EHL_SUCCESS;
  if (s->budget_hit || (coarse && coarse->budget_hit))
    return EHL_ENOCONV; /* res holds the message of the spent budget */
  s->have_solution = 0;
  return ehl_solve_continuation(s, Lambda, T, res);
}

/* The truncation pair of budget.c: a graded grid's solution on the
 * domain of the call (base) against one on the extended domain from it
 * (ext).  The truncation is a property of the continuous problem on that
 * domain, so the pair is graded whatever the call's grid: its nodes
 * coincide on the overlap (a uniform or clustered pair at the coarsest
 * level differed by the coarse grid's own boundary error: thin, Lambda =
 * 0.01, uniform n = 1024, B by 1.4e-4 against 5e-10 at n = 8192).  On a
 * graded call the base is its coarsest level.  A failed solve leaves the
 * truncation unknown, and the call fails. */
static int domain_truncation(const ehl_options *o, ehl_solver *coarse,
                             const ehl_result *coarse_res, double Lambda,
                             double T, ehl_result *base, ehl_result ext[2],
                             int *steps)
{
  ehl_options oe, og = *o;
  ehl_grid_spec nodes;
  ehl_solver *g = coarse, *e = NULL;
  int rc = EHL_SUCCESS, k;
  memset(ext, 0, 2 * sizeof *ext);
  if (coarse->graded) {
    *base = *coarse_res;
  } else {
    og.tuning.grid = EHL_GRID_GRADED;
    og.tuning.scheme = EHL_SCHEME_AUTO;
    og.problem.x_min = coarse->x_min;
    og.problem.x_max = coarse->x_max;
    og.tuning.n = graded_start(&og, Lambda) / 8;
    og.driver.max_n = og.tuning.n;
    rc = ehl_solver_create(&og, Lambda, &g);
    if (rc == EHL_SUCCESS) {
      g->budget = coarse->budget;
      rc = ehl_solve_continuation(g, Lambda, T, base);
      *steps += base->continuation_steps;
    }
  }
  for (k = 0; k < 2 && rc == EHL_SUCCESS; k++) {
    rc = ehl_extended_options(g, ehl_tail_refine(g) << k, &oe, &nodes);
    if (rc == EHL_SUCCESS)
      rc = ehl_solver_create_on(&oe, Lambda, &nodes, 0, &e);
    if (rc == EHL_SUCCESS) {
      e->budget = coarse->budget;
      rc = solve_level(e, g, Lambda, T, &ext[k]);
      *steps += ext[k].continuation_steps;
    }
    ehl_solver_free(e);
    e = NULL;
  }
  if (rc != EHL_SUCCESS) {
    const char *m = k > 0 && ext[k - 1].message[0] ? ext[k - 1].message
                    : base->message[0] && !coarse->graded ? base->message
                                                          : ehl_strerror(rc);
    char why[sizeof ext->message];
    snprintf(why, sizeof why, "%s", m);
    snprintf(ext->message, sizeof ext->message,
             "the truncation estimate on a %gx longer domain failed: %.180s",
             EHL_DOMAIN_FACTOR, why);
    if (rc > 0)
      rc = EHL_EACCURACY;
  }
  if (g != coarse)
    ehl_solver_free(g);
  return rc;
}

/* A refinement family: the solvers of the levels n, n/2, n/4 (n/8), finest
 * first, their results, the domain's truncation pair and the finest
 * level's one more Newton step (the budget's two fixed parts), and the one
 * work budget they all draw on. */
typedef struct {
  ehl_options o;
  double Lambda, T;
  ehl_solver *s[LEVELS];
  ehl_result lv[LEVELS];
  ehl_result dom_base, dom_ext[2], next;
  int levels, steps, next_ok;
  size_t n, grid_ref_n; /* grid_ref_n: the clustered grids' node pattern */
  long budget;
  size_t pin_N;     /* > 0: the rupture pinned on every level (pin_rupture) */
  rupture_pin pin;
  ehl_result other; /* a second solution (probe_branch); other.n = 0: none */
} family;

/* The public refinement family: one family's levels, kept after a call
 * with the result they gave.  T enters no solve (doc/model.md sec. 3), so
 * a call at the same Lambda re-applies the torque to them. */
struct ehl_family {
  ehl_options o; /* as given: each call starts from these */
  family f;
  int kept, kept_rc;
  ehl_result kept_res;
};

static const char *compute_args_error(const ehl_options *o, double Lambda,
                                      double T)
{
  return !ehl_inputs_valid(Lambda, 0.0) ? "Lambda must be in (0, 1e12]"
         : !ehl_inputs_valid(1.0, T)    ? "T must be in [-1e6, 1e6]"
         : !(o->driver.tol > 0) || !(o->driver.tol < 1)
             ? "tol must be in (0, 1)"
         : o->tuning.n != 0 && o->tuning.n < 32 ? "n must be 0 or >= 32"
         : o->driver.max_n < 64                 ? "max_n must be >= 64"
         : o->tuning.max_convolutions < 0 ? "max_convolutions must be >= 0"
                                          : NULL;
}

static void family_free(family *f)
{
  for (int k = 0; k < f->levels; k++) {
    ehl_solver_free(f->s[k]);
    f->s[k] = NULL;
  }
}

/* A level's solver, on the map pinned at pin if pin_N (else plain), and
 * at pin2 too unless it is NAN (a reformation). */
static int level_create_at(const family *f, const ehl_options *ok,
                           double pin, double pin2, size_t pin_N,
                           ehl_solver **s)
{
  if (pin_N && !isnan(pin2))
    return ehl_solver_create_pinned2(ok, f->Lambda, f->grid_ref_n, pin, pin2,
                                     pin_N, s);
  return pin_N ? ehl_solver_create_pinned(ok, f->Lambda, f->grid_ref_n, pin,
                                          pin_N, s)
               : ehl_solver_create_on(ok, f->Lambda, NULL, f->grid_ref_n, s);
}

/* A level's solver: on the pinned map if the rupture is pinned. */
static int level_create(const family *f, const ehl_options *ok,
                        ehl_solver **s)
{
  return level_create_at(f, ok, f->pin.x1, f->pin.two ? f->pin.x1f : NAN,
                         f->pin_N, s);
}

/* One level of N intervals for pin_rupture: from `from` (NULL: a cold
 * start), on the map pinned at pin if pin_N.  EHL_SUCCESS or the status;
 * *s the solver or NULL. */
static int pin_level(family *f, size_t N, double pin, double pin2,
                     size_t pin_N, ehl_solver *from, ehl_solver **s,
                     ehl_result *r)
{
  ehl_options ok = f->o;
  int rc;
  ok.tuning.n = N;
  rc = level_create_at(f, &ok, pin, pin2, pin_N, s);
  if (rc == EHL_SUCCESS && pin_N &&
      (!ehl_solver_has_node(*s, pin) ||
       (!isnan(pin2) && !ehl_solver_has_node(*s, pin2)))) {
    ehl_solver_free(*s); /* the map could not be bent (pin_map2): the
                            caller falls back to no pin */
    *s = NULL;
    return EHL_EINVAL;
  }
  if (rc != EHL_SUCCESS) {
    *s = NULL;
    return rc;
  }
  (*s)->budget = &f->budget;
  rc = solve_level(*s, from, f->Lambda, f->T, r);
  f->steps += r->continuation_steps;
  if (rc != EHL_SUCCESS) {
    ehl_solver_free(*s);
    *s = NULL;
  }
  return rc;
}

/* The free boundary on the nodes (doc/model.md sec. 8).  Where the
 * rupture x_r falls in its cell changes from level to level, and with it
 * the coefficient of the O(dx^2) error: A's and x_r's differences turn
 * sign and no extrapolation holds.  With a node at x_r on every level
 * (the graded map bent to put it there: ehl_grid_spec's pin) the error is
 * regular again: thick Lambda = 1e-3, levels 200 .. 6400, the ratios of
 * successive differences of A, E, h_min and x_r are 4.00 +- 0.01 from n =
 * 800 on (unpinned: 1.46 .. 24.6), thin Lambda = 1, 200 .. 12800: 3.95 ..
 * 4.02 (unpinned: -14.8 .. 41).  x_r is found by the coarsest levels:
 * unpinned N and 2N (x0, the finer's), then N and 2N pinned at x0, whose
 * Richardson value is the pin x1; the levels N .. n are pinned at x1.  The
 * pin's own error leaves a bias even in its distance from x_r (pin_bias),
 * whose probe is 2N on both pins.  (Found on N/2 and N instead, the pin
 * search costs half, but N/2 = 100 is short of the asymptotic range near
 * dry: at Lambda = 1e-4 x1 was off enough for h0 to move by 3.6e-5
 * relative, its pin_bias bar 5.6e-5; from N and 2N, 1.4e-7.)  A cavity
 * that closes inside the domain (P > 0) has a second free boundary, its
 * reformation x_f = x_r + cavitated_length, with the same double root of
 * p + P: it is pinned as well (two bends of the map, graded.c's pin_map2),
 * found like x_r (x0f from unpinned 2N), but x1 and x1f are the
 * Richardson values of 2N and 4N pinned at x0 and x0f (N and 2N left the
 * reformation's pin 2.6e-4 off at thin Lambda = 3, P = 0.3, N = 200, a
 * bias bar of 2.5e-5 in A that no refinement shrinks: the run went to n =
 * 409600 and failed), and one more probe, 4N on x0 and x1f, lets pin_bias
 * bound each pin's part alone.  Pinned both, thick Lambda = 1, P = 0.1,
 * levels 200 .. 6400: the ratios of successive differences of A, B,
 * h_min, x_r and the cavitated length are 3.90 .. 4.02 (plain: -89 .. 28;
 * pinned at x_r alone: -6.4 .. 6.2).  A family without a cavity, or whose
 * pins cannot be placed, keeps the plain map and the finest level's value
 * (richardson_free_boundary).  Returns a status only for a spent budget;
 * *seed: the state for the family's coarsest level (NULL: a cold start). */
static int pin_rupture(family *f, ehl_solver **seed)
{
  size_t N = f->n >> (f->levels - 1); /* the family's coarsest */
  size_t M; /* the pinned pair's coarser: N, or 2N for two pins */
  ehl_solver *u1 = NULL, *u2 = NULL, *q1 = NULL, *q2 = NULL, *q3 = NULL;
  ehl_result r1, r2, p1, p2, p3;
  double x0, x1, x0f = NAN, x1f = NAN;
  int rc, two = f->o.problem.cavity_pressure != 0;
  *seed = NULL;
  if (f->o.problem.cavitation != EHL_CAVITATION_REYNOLDS || f->levels < 3)
    return EHL_SUCCESS;
  rc = pin_level(f, N, 0.0, NAN, 0, NULL, &u1, &r1);
  if (rc == EHL_SUCCESS && isfinite(r1.x_rupture.value))
    rc = pin_level(f, 2 * N, 0.0, NAN, 0, u1, &u2, &r2);
  if (rc != EHL_SUCCESS || !isfinite(r1.x_rupture.value) ||
      !isfinite(r2.x_rupture.value) ||
      (two && !(isfinite(reformation(&r1)) && isfinite(reformation(&r2))))) {
    ehl_solver_free(u2);
    *seed = u1; /* the coarsest level's state, or a cold start */
    return u1 && u1->budget_hit ? EHL_ENOCONV : EHL_SUCCESS;
  }
  ehl_solver_free(u1);
  x0 = r2.x_rupture.value;
  if (two)
    x0f = reformation(&r2);
  M = two ? 2 * N : N;
  rc = pin_level(f, M, x0, x0f, N, u2, &q1, &p1);
  while (rc == EHL_EINVAL && two && f->o.tuning.n == 0 &&
         2 * f->n <= f->o.driver.max_n) {
    /* a cavity too short for two pins on the coarsest level (thick
     * Lambda = 0.3, P = 0.3: 0.31 of its step at N = 200, where the
     * stretch to one step leaves the bent map's slope below 1/2): an
     * automatic family starts one doubling finer */
    N *= 2;
    M *= 2;
    f->n *= 2;
    f->grid_ref_n *= 2;
    rc = pin_level(f, M, x0, x0f, N, u2, &q1, &p1);
  }
  if (rc == EHL_SUCCESS)
    rc = pin_level(f, 2 * M, x0, x0f, N, q1, &q2, &p2);
  ehl_solver_free(q1);
  if (rc != EHL_SUCCESS || !isfinite(p1.x_rupture.value) ||
      !isfinite(p2.x_rupture.value) ||
      (two && !(isfinite(reformation(&p1)) && isfinite(reformation(&p2))))) {
    ehl_solver_free(q2);
    *seed = u2;
    return f->budget <= 0 ? EHL_ENOCONV : EHL_SUCCESS;
  }
  x1 = p2.x_rupture.value + (p2.x_rupture.value - p1.x_rupture.value) / 3;
  if (two) {
    /* the reformation like the rupture, and the probe that moves the
     * rupture's pin alone (pin_bias): 4N on x0 and x1f */
    x1f = reformation(&p2) + (reformation(&p2) - reformation(&p1)) / 3;
    rc = x1f > x1 ? pin_level(f, 2 * M, x0, x1f, N, q2, &q3, &p3)
                  : EHL_EINVAL;
    if (rc != EHL_SUCCESS || !isfinite(p3.x_rupture.value) ||
        !isfinite(reformation(&p3))) {
      ehl_solver_free(q2);
      ehl_solver_free(q3);
      *seed = u2;
      return f->budget <= 0 ? EHL_ENOCONV : EHL_SUCCESS;
    }
    ehl_solver_free(q3);
    f->pin.probe_r = p3;
  }
  ehl_solver_free(u2);
  f->pin_N = N;
  f->pin.x0 = x0;
  f->pin.x1 = x1;
  f->pin.probe = p2;
  f->pin.probe_n = 2 * M;
  f->pin.two = two;
  f->pin.x0f = x0f;
  f->pin.x1f = x1f;
  *seed = q2;
  return EHL_SUCCESS;
}

/* The first levels, coarsest first: each finer grid starts from the
 * coarser solution.  A coarse level that does not converge (too few points
 * for the boundary layers) is dropped with everything coarser; the
 * estimate then rests on the levels left, and on none if only the finest
 * remains.  On failure *res is the failed level's. */
static int family_start(family *f, ehl_result *res)
{
  const ehl_options *o = &f->o;
  ehl_solver *seed = NULL;
  int rc = EHL_SUCCESS;
  /* n, n/2, n/4, each with >= 16 points; n/8 (below) only checks that the
   * Richardson values converge.  The graded grids are nested and their
   * hand-over exact, so the coarsest, n/8, comes first there, and each
   * finer one starts from it */
  f->levels = o->tuning.grid == EHL_GRID_GRADED && f->n / 8 >= 16 ? 4
              : f->n / 4 >= 16                                    ? 3
                                                                  : 2;
  /* one node pattern for the whole refinement, that of n/4 (coarsening it
   * to the n/8 level would put more nodes on every finer grid) */
  f->grid_ref_n = f->n >> (f->levels - 1);
  if ((rc = pin_rupture(f, &seed)) != EHL_SUCCESS) {
    ehl_solver_free(seed);
    snprintf(res->message, sizeof res->message, "%s",
             "the work budget was spent placing the rupture on a node");
    return rc;
  }
  for (int k = f->levels - 1; k >= 0; k--) {
    ehl_options ok = *o;
    ok.tuning.n = f->n >> k;
    rc = level_create(f, &ok, &f->s[k]);
    if (rc != EHL_SUCCESS) {
      ehl_solver_free(seed);
      return rc;
    }
    f->s[k]->budget = &f->budget;
    rc = solve_level(f->s[k], k + 1 < f->levels ? f->s[k + 1] : seed,
                     f->Lambda, f->T, &f->lv[k]);
    f->steps += f->lv[k].continuation_steps;
    if (k + 1 == f->levels) {
      ehl_solver_free(seed);
      seed = NULL;
    }
    if (f->pin_N && (f->n >> k) == f->pin.probe_n)
      f->pin.level = f->lv[k]; /* the probe's grid on the pin x1: pin_bias */
    if (rc != EHL_SUCCESS && k > 0 && rc < 0 && !f->s[k]->budget_hit) {
      for (int j = k; j < f->levels; j++) {
        ehl_solver_free(f->s[j]);
        f->s[j] = NULL;
      }
      f->levels = k;
      continue;
    }
    if (rc != EHL_SUCCESS) {
      *res = f->lv[k];
      return rc;
    }
  }
  return EHL_SUCCESS;
}

/* The relative difference of two solutions in c, A, B (c on the scale
 * max(|c|, 1), as the tolerance takes it) */
static double branch_distance(const ehl_result *a, const ehl_result *b)
{
  double d = fabs(a->c.value - b->c.value) /
             fmax(fabs(b->c.value), EHL_C_SCALE);
  d = fmax(d, fabs(a->A.value - b->A.value) / fabs(b->A.value));
  d = fmax(d, fabs(a->B.value - b->B.value) / fabs(b->B.value));
  return isfinite(d) ? d : 0.0;
}

/* A second branch (the model's dry_branches, below Lambda = 0.1): at
 * D = 1e-2, nu = 1/2 the branch continued down from 0.1 turns at Lambda =
 * 1.158e-6 and the one from the dry limit at 1.93e-6, and between them the
 * run returns the first (doc/model.md sec. 7).  Near-dry starts continued
 * up on the coarsest level's grid (ehl_near_dry_branch), within
 * BRANCH_WORK convolutions, and if they reach a state more than
 * BRANCH_APART tol from the level's own, that state handed to the next
 * finer level's grid by Newton alone: found only if it is as far from that
 * level's there, two converged states on each of two nested grids.  A
 * probe that finds nothing says nothing (the warning is no proof either
 * way of the branches of the continuous problem, only of two discrete
 * solutions on both grids).  It draws on the call's budget, at most
 * BRANCH_WORK of it (a probe that finds the branch takes 150 to 300 at D =
 * 1e-2, one that fails at 1e-5 took 7500 uncapped, 0.4 s of 1.1). */
#define BRANCH_APART 10.0
#define BRANCH_WORK 1000L

static void probe_branch(family *f)
{
  ehl_options ok = f->o;
  ehl_solver *p[2] = {NULL, NULL};
  ehl_result r[2];
  /* at most a quarter of what the call has left: the diagnosis must not
   * take the work the domain pair and the bars still need */
  long work = f->budget / 4 < BRANCH_WORK ? f->budget / 4 : BRANCH_WORK, start;
  const ehl_model *m = ehl_model_of(f->o.problem.substrate);
  int k = f->levels - 1, found = 0;
  memset(&f->other, 0, sizeof f->other);
  /* 0.1: continuation.c's lowest cold start, below which the branches
   * fold (ehl_near_dry_branch refuses the others) */
  if (!m || !m->dry_branches || !(f->Lambda < 0.1) || f->levels < 2 ||
      f->pin_N || work <= 0)
    return;
  start = work;
  for (int j = 0; j < 2; j++, k--) {
    memset(&r[j], 0, sizeof r[j]);
    ok.tuning.n = f->n >> k;
    if (level_create(f, &ok, &p[j]) != EHL_SUCCESS)
      break;
    p[j]->budget = &work;
    if ((j == 0 ? ehl_near_dry_branch(p[0], f->Lambda, f->T, &r[0])
                : ehl_solver_guess_from(p[1], p[0]) == EHL_SUCCESS
                      ? ehl_solve(p[1], f->Lambda, f->T, &r[1])
                      : EHL_ENOCONV) != EHL_SUCCESS ||
        !(branch_distance(&r[j], &f->lv[k]) >
          BRANCH_APART * f->o.driver.tol))
      break;
    found = j == 1;
  }
  if (found) {
    f->other = r[1];
    f->other.n = f->n >> (f->levels - 2);
  }
  f->budget -= start - work;
  ehl_solver_free(p[0]);
  ehl_solver_free(p[1]);
}

/* n/8 from the n/4 solution, Newton only (uniform and clustered grids):
 * too coarse for the boundary layers it fails fast, and the estimate keeps
 * three levels.  Fails only if it spent the budget. */
static int family_add_eighth(family *f, ehl_result *res)
{
  ehl_options ok = f->o;
  ok.tuning.n = f->n / 8;
  if (ehl_solver_create_on(&ok, f->Lambda, NULL, f->grid_ref_n, &f->s[3]) !=
      EHL_SUCCESS)
    return EHL_SUCCESS;
  f->s[3]->budget = &f->budget;
  if (ehl_solver_guess_from(f->s[3], f->s[2]) == EHL_SUCCESS &&
      ehl_solve(f->s[3], f->Lambda, f->T, &f->lv[3]) == EHL_SUCCESS) {
    f->levels = 4;
  } else {
    int spent = f->s[3]->budget_hit;
    ehl_solver_free(f->s[3]);
    f->s[3] = NULL;
    if (spent) {
      *res = f->lv[3]; /* the message of the spent budget */
      return EHL_ENOCONV;
    }
  }
  return EHL_SUCCESS;
}

/* The finest level's one more Newton step, for the solver's part of the
 * budget (once per finest level: its state does not change after). */
static void family_step_effect(family *f)
{
  f->next_ok = ehl_solver_step_effect(f->s[0], &f->next) == EHL_SUCCESS;
}

/* The widest of the two intervals of s's grid about x (0 outside it). */
static double spacing_at(const ehl_solver *s, double x)
{
  size_t i = 1;
  if (!s || s->n < 2 || !(x >= s->x[0] && x <= s->x[s->n - 1]))
    return 0;
  while (i + 1 < s->n && s->x[i] < x)
    i++;
  return fmax(s->x[i] - s->x[i - 1],
              i + 1 < s->n ? s->x[i + 1] - s->x[i] : 0);
}

/* A place on two levels alone moves with the nodes, and both may put it
 * on one node (thin Lambda = 1, --n 200: x_h_min 1.06135 +- 1.1e-13, the
 * limit 1.04166), so their difference bounds nothing: its bar takes the
 * coarser grid's spacing there as well. */
static void two_level_places(const family *f, ehl_result *res)
{
  const ehl_solver *s = f->s[1];
  struct { ehl_estimate *q; double x; } p[] = {
    {&res->x_h_min, res->x_h_min.value},
    {&res->outlet_offset, res->x_h_min.value},
    {&res->x_p_max, res->x_p_max.value},
    {&res->inlet_width, -1 - res->inlet_width.value},
    {&res->x_rupture, res->x_rupture.value},
  };
  if (f->levels != 2)
    return;
  for (size_t k = 0; k < sizeof p / sizeof p[0]; k++)
    if (isfinite(p[k].q->value)) {
      double h = spacing_at(s, p[k].x);
      p[k].q->discretization += h;
      p[k].q->error += h;
    }
}

/* The estimate of the family's levels into res: Richardson values and
 * their discretization bars, the torque's quantities, the domain's and the
 * solver's parts of the budget, their total. */
static void family_estimate(family *f, ehl_result *res)
{
  *res = f->lv[0];
  /* the graded reading of the Richardson ratios (richardson), but for a
   * pinned family's, which has its own */
  combine_levels(f->lv, f->levels, f->pin_N ? &f->pin : NULL,
                 f->o.tuning.grid == EHL_GRID_GRADED, res);
  res->error_levels = f->levels;
  two_level_places(f, res);
  ehl_apply_torque(res, f->T); /* Omega, lambda, D and their discretization */
  ehl_budget_domain(res, &f->dom_base, &f->dom_ext[0], &f->dom_ext[1]);
  if (f->next_ok) {
    ehl_result next = f->next;
    ehl_apply_torque(&next, f->T);
    ehl_budget_solver(res, &f->lv[0], &next);
  } else { /* unknown: NAN makes the call fail */
    ehl_budget_solver(res, &f->lv[0], &(ehl_result){.c = {NAN, 0, 0, 0, 0}});
  }
  ehl_budget_total(res);
}

/* The kept levels' estimate at another torque: the torque's quantities of
 * every level and of the truncation pair follow from their A, B and E
 * (ehl_apply_torque), and the estimate is then the one a new call at T
 * would make of the same solves. */
static void family_retorque(family *f, double T)
{
  f->T = T;
  for (int k = 0; k < f->levels; k++)
    ehl_apply_torque(&f->lv[k], T);
  ehl_apply_torque(&f->dom_base, T);
  ehl_apply_torque(&f->dom_ext[0], T);
  ehl_apply_torque(&f->dom_ext[1], T);
}

/* One refinement: 2n from the n solution; the coarsest level is dropped
 * when all are in use.  If 2n does not converge, the estimate on n
 * stands, reported as short of the tolerance (EHL_EACCURACY, message in
 * res); a spent budget or a refusal fails the call (*res the level's). */
static int family_refine(family *f, ehl_result *res)
{
  ehl_options ok = f->o;
  ehl_solver *next = NULL;
  ehl_result lv_next;
  int rc;
  ok.tuning.n = 2 * f->n;
  rc = level_create(f, &ok, &next);
  if (rc != EHL_SUCCESS)
    return rc;
  next->budget = &f->budget;
  rc = solve_level(next, f->s[0], f->Lambda, f->T, &lv_next);
  f->steps += lv_next.continuation_steps;
  if (rc != EHL_SUCCESS) {
    int spent = next->budget_hit;
    ehl_solver_free(next);
    if (spent || rc > 0) {
      *res = lv_next;
      return rc;
    }
    snprintf(res->message, sizeof res->message,
             "estimated relative error %.1e > tol %.1e on n = %zu: the "
             "refinement to n = %zu did not converge",
             worst_relative_error(res), f->o.driver.tol, f->n, 2 * f->n);
    return EHL_EACCURACY;
  }
  if (f->levels == LEVELS)
    ehl_solver_free(f->s[--f->levels]);
  for (int k = f->levels; k > 0; k--) {
    f->s[k] = f->s[k - 1];
    f->lv[k] = f->lv[k - 1];
  }
  f->levels++;
  f->n *= 2;
  f->s[0] = next;
  f->lv[0] = lv_next;
  return EHL_SUCCESS;
}

/* Why the refinement stops short of tol, if it must: the domain's and the
 * solver's parts alone exceed it, or 2n is beyond max_n (message in res);
 * else 0. */
static int family_cannot_refine(const family *f, ehl_result *res)
{
  if (fixed_relative_error(res) > f->o.driver.tol) {
    snprintf(res->message, sizeof res->message,
             "estimated relative error %.1e > tol %.1e, of which the "
             "domain's truncation and the solver's tolerance are %.1e "
             "whatever n: use a longer domain or a smaller rtol",
             worst_relative_error(res), f->o.driver.tol,
             fixed_relative_error(res));
    return 1;
  }
  if (2 * f->n > f->o.driver.max_n) {
    snprintf(res->message, sizeof res->message,
             "estimated relative error %.1e > tol %.1e on the finest "
             "allowed grid n = %zu",
             worst_relative_error(res), f->o.driver.tol, f->n);
    return 1;
  }
  return 0;
}

/* One call of the family on f (zeroed, f->o its options): the levels,
 * the truncation pair, the refinement to tol. */
static int family_run(family *f, double Lambda, double T, ehl_result *res)
{
  double t0 = now_s();
  int rc = EHL_SUCCESS, automatic;
  long limit;
  const char *bad;

  memset(res, 0, sizeof *res);
  if ((bad = compute_args_error(&f->o, Lambda, T)) != NULL) {
    snprintf(res->message, sizeof res->message, "%s", bad);
    return EHL_EINVAL;
  }
  f->Lambda = Lambda;
  f->T = T;
  f->budget = limit = ehl_work_limit(&f->o); /* one budget for every grid */
  if (f->o.tuning.grid == EHL_GRID_GRADED && ehl_model_of(f->o.problem.substrate) &&
      ehl_model_of(f->o.problem.substrate)->nonlocal &&
      f->o.driver.max_n > EHL_GRADED_MAX_N)
    f->o.driver.max_n = EHL_GRADED_MAX_N; /* a dense n x n kernel per grid */
  automatic = f->o.tuning.n == 0;
  f->n = automatic ? starting_size(&f->o, Lambda) : f->o.tuning.n;
  /* the graded levels n/2, n/4, n/8 must be nested in n: a level of odd
   * N (no node at 0: the centre cell straddles it) has another error
   * constant than one of even N, and Richardson across them fails (n =
   * 8001: levels 8001, 4000, 2000, 1000, E off by 1.6e-5 where 8000 and
   * 8008 agree to 1e-8; n = 16124 on a 4x domain: E's bar 3.7x short) */
  if (!automatic && f->o.tuning.grid == EHL_GRID_GRADED && f->n % 8 != 0)
    f->n += 8 - f->n % 8;
  if (!automatic)
    f->o.driver.max_n = f->n; /* the call's finest grid: its solvers plan
                                 for it */

  if ((rc = family_start(f, res)) != EHL_SUCCESS)
    goto fail;
  probe_branch(f);
  if (f->levels == 3 && f->n / 8 >= 16 && f->o.tuning.grid != EHL_GRID_GRADED &&
      (rc = family_add_eighth(f, res)) != EHL_SUCCESS)
    goto fail;
  if (f->levels < 2) {
    *res = f->lv[0];
    rc = EHL_ENOCONV;
    snprintf(res->message, sizeof res->message,
             "the grid n/2 = %zu for the error estimate did not converge: "
             "use a larger n", f->n / 2);
    goto fail;
  }
  /* the domain's truncation, once: it does not shrink with n */
  rc = domain_truncation(&f->o, f->s[f->levels - 1], &f->lv[f->levels - 1],
                         Lambda, T, &f->dom_base, f->dom_ext, &f->steps);
  if (rc != EHL_SUCCESS) {
    *res = f->dom_ext[0];
    goto fail;
  }
  for (;;) {
    family_step_effect(f);
    family_estimate(f, res);
    if (!automatic || worst_relative_error(res) <= f->o.driver.tol)
      break;
    if (family_cannot_refine(f, res)) {
      rc = EHL_EACCURACY;
      break;
    }
    rc = family_refine(f, res);
    if (rc == EHL_EACCURACY)
      break;
    if (rc != EHL_SUCCESS)
      goto fail;
  }
  res->converged = 1;
  res->continuation_steps = f->steps;
  res->n = f->n;
  if ((res->other_branch = f->other.n > 0)) {
    res->other_n = f->other.n;
    res->other_c = f->other.c.value;
    res->other_A = f->other.A.value;
    res->other_B = f->other.B.value;
    res->other_h_min = f->other.h_min.value;
  }
  res->wall_s = now_s() - t0;
  res->total_convolutions = limit - f->budget;
  return rc;
fail:
  res->converged = 0;
  res->substrate = f->o.problem.substrate; /* the call's, not a step's */
  res->Lambda = Lambda;
  res->T = T;
  res->wall_s = now_s() - t0;
  res->total_convolutions = limit - f->budget;
  if (!res->message[0])
    snprintf(res->message, sizeof res->message, "%s", ehl_strerror(rc));
  return rc;
}

int ehl_family_create(const ehl_options *opts, ehl_family **out)
{
  ehl_family *F;
  if (!out)
    return EHL_EINVAL;
  *out = NULL;
  if (!(F = calloc(1, sizeof *F)))
    return EHL_ENOMEM;
  if (opts)
    F->o = *opts;
  else
    ehl_options_default(&F->o);
  *out = F;
  return EHL_SUCCESS;
}

/* What is wrong with the cavitation options, or NULL (ehl_solver_create
 * refuses the same, without a message) */
static const char *cavitation_refusal(const ehl_options *o)
{
  const ehl_problem *pb = &o->problem;
  if (pb->cavitation != EHL_CAVITATION_NONE &&
      pb->cavitation != EHL_CAVITATION_REYNOLDS)
    return "cavitation: not an ehl_cavitation";
  if (!(pb->cavity_pressure >= 0 &&
        pb->cavity_pressure <= EHL_CAVITY_PRESSURE_MAX))
    return "cavity_pressure: must be in [0, EHL_CAVITY_PRESSURE_MAX]";
  if (pb->cavitation == EHL_CAVITATION_NONE && pb->cavity_pressure != 0)
    return "cavity_pressure: needs cavitation = EHL_CAVITATION_REYNOLDS";
  if (pb->cavitation == EHL_CAVITATION_REYNOLDS &&
      o->tuning.grid != EHL_GRID_GRADED)
    return "cavitation: EHL_CAVITATION_REYNOLDS needs EHL_GRID_GRADED";
  return NULL;
}

int ehl_family_compute(ehl_family *F, double Lambda, double T,
                       ehl_result *res)
{
  int rc;
  const char *why;
  if (!F || !res)
    return EHL_EINVAL;
  if ((why = cavitation_refusal(&F->o)) != NULL) {
    memset(res, 0, sizeof *res);
    snprintf(res->message, sizeof res->message, "%s", why);
    return EHL_EINVAL;
  }
  if (F->kept && Lambda == F->f.Lambda && ehl_inputs_valid(Lambda, T)) {
    /* the same Lambda: the kept solves at the new torque */
    double t0 = now_s();
    family_retorque(&F->f, T);
    family_estimate(&F->f, res);
    res->converged = F->kept_res.converged;
    res->continuation_steps = F->kept_res.continuation_steps;
    res->n = F->kept_res.n;
    res->total_convolutions = F->kept_res.total_convolutions;
    memcpy(res->message, F->kept_res.message, sizeof res->message);
    res->wall_s = now_s() - t0;
    F->kept_res = *res;
    return F->kept_rc;
  }
  family_free(&F->f);
  F->kept = 0;
  memset(&F->f, 0, sizeof F->f);
  F->f.o = F->o;
  ehl_nodes_scope_begin(); /* the levels share their nodes */
  rc = family_run(&F->f, Lambda, T, res);
  ehl_nodes_scope_end();
  if (rc == EHL_SUCCESS || rc == EHL_EACCURACY) {
    F->kept = 1;
    F->kept_rc = rc;
    F->kept_res = *res;
  } else {
    family_free(&F->f);
  }
  return rc;
}

const ehl_solver *ehl_family_finest(const ehl_family *F)
{
  return F && F->kept ? F->f.s[0] : NULL;
}

void ehl_family_free(ehl_family *F)
{
  if (!F)
    return;
  family_free(&F->f);
  free(F);
}

int ehl_compute(const ehl_options *opts, double Lambda, double T,
                ehl_result *res)
{
  ehl_family *F = NULL;
  int rc;
  if (!res)
    return EHL_EINVAL;
  if ((rc = ehl_family_create(opts, &F)) != EHL_SUCCESS) {
    memset(res, 0, sizeof *res);
    snprintf(res->message, sizeof res->message, "%s", ehl_strerror(rc));
    return rc;
  }
  rc = ehl_family_compute(F, Lambda, T, res);
  ehl_family_free(F);
  return rc;
}
