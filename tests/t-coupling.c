/* t-coupling.c -- physical units (lib/units.c), the sliding-speed form
 * (lib/coupling.c: every state with Lambda - Omega(Lambda; T) = lambda_s)
 * and the interpolation of a table in ln Lambda.
 *
 * References: the unit scales computed here by hand from the formulas of
 * doc/model.md (arithmetic written out); SI -> dimensionless -> SI round
 * trips; for the sliding form, forward solves at known Lambda whose
 * sliding speed must lead back to that Lambda; for the interpolation,
 * direct solves at points between the table's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "ehl.h"
#include "tap.h"

static void test_units_hand(void)
{
  ehl_si_params p = {EHL_THICK, 0.01, 100.0, 1e5, 0.5, 1.0, 0.0};
  ehl_scales s;
  const char *why;
  int rc = ehl_units_scales(&p, &s, &why);
  ok(rc == EHL_SUCCESS, "thick scales: status %d (%s)", rc, why);
  /* a^2 = 2 (1 - 0.5) 0.01 100 / (pi 1e5) = 1 / (pi 1e5)
   *     = 1 / 314159.2654 = 3.183098862e-6,  a = 1.784124116e-3 m */
  is_rel(s.a, 1.784124116e-3, 1e-9, "thick a = sqrt(1/(pi 1e5)) m");
  /* p_max = 2 L / (pi a) = 200 / (pi 1.784124116e-3)
   *       = 200 / 5.604991914e-3 = 35682.48232 Pa */
  is_rel(s.p_max, 35682.48232, 1e-9, "thick p_max = 200/(pi a) Pa");
  /* film = a^2 / (2R) = 3.183098862e-6 / 0.02 = 1.591549431e-4 m */
  is_rel(s.film, 1.591549431e-4, 1e-9, "thick film scale a^2/(2R) m");
  /* Lambda at v = 1e-3 m/s: 6 pi^2 mu G R v / ((1-nu) L^2)
   *   = 6 * 9.869604401 * 1 * 1e5 * 0.01 * 1e-3 / (0.5 * 1e4)
   *   = 59.21762641 / 5000 = 0.01184352528 */
  is_rel(ehl_units_from_si(&s, EHL_UNIT_SPEED, 1e-3), 0.01184352528, 1e-9,
         "thick Lambda at v = 1 mm/s");
  /* T = tau / (L a): tau = 1e-3 N -> 1e-3 / (100 * 1.784124116e-3)
   *   = 1e-3 / 0.1784124116 = 5.604991216e-3 */
  is_rel(ehl_units_from_si(&s, EHL_UNIT_TORQUE, 1e-3), 5.604991216e-3, 1e-9,
         "thick T at tau = 1e-3 N m/m");
  /* D scale L a / R = 100 * 1.784124116e-3 / 0.01 = 17.84124116 N/m */
  is_rel(s.force, 17.84124116, 1e-9, "thick force scale L a / R N/m");
  /* omega scale = speed scale / R = (1/0.01184352528e3) / 0.01: at Omega
   * = 1, omega = 0.0844343... / 0.01 = 8.443432 rad/s */
  is_rel(ehl_units_to_si(&s, EHL_UNIT_ROTATION, 1.0),
         1e-3 / 0.01184352528 / 0.01, 1e-9, "thick omega at Omega = 1 rad/s");

  /* thin coating: R = 0.01, L = 100, G = 1e5, nu = 0.25, d = 1e-4
   * a^3 = 3 L d R (1 - 2nu) / (4 G (1-nu)) = 3*100*1e-4*0.01*0.5 /
   *       (4*1e5*0.75) = 1.5e-4 / 3e5 = 5e-10,  a = 7.937005260e-4 m */
  p = (ehl_si_params){EHL_THIN, 0.01, 100.0, 1e5, 0.25, 1.0, 1e-4};
  rc = ehl_units_scales(&p, &s, &why);
  ok(rc == EHL_SUCCESS, "thin scales: status %d (%s)", rc, why);
  is_rel(s.a, 7.937005260e-4, 1e-9, "thin a = (5e-10)^(1/3) m");
  /* p_max = 3 L / (4 a) = 75 / 7.937005260e-4 = 94494.07 Pa */
  is_rel(s.p_max, 75 / 7.937005260e-4, 1e-9, "thin p_max = 3L/(4a) Pa");
  /* Lambda = 32 mu R^2 v / (L a^2): v = 1e-3 -> 32 * 1e-4 * 1e-3 /
   *   (100 * 6.299605249e-7) = 3.2e-6 / 6.299605249e-5 = 0.05079683 */
  is_rel(ehl_units_from_si(&s, EHL_UNIT_SPEED, 1e-3), 0.05079683366, 1e-8,
         "thin Lambda at v = 1 mm/s");
  is_rel(s.thickness_ratio, 1e-4 / 7.937005260e-4, 1e-9, "thin d/a");

  /* the layer: the half-space's scales (the thick case above), and D =
   * d/a = 1e-3 / 1.784124116e-3 = 0.5604991216 */
  p = (ehl_si_params){EHL_LAYER, 0.01, 100.0, 1e5, 0.5, 1.0, 1e-3};
  rc = ehl_units_scales(&p, &s, &why);
  ok(rc == EHL_SUCCESS, "layer scales: status %d (%s)", rc, why);
  is_rel(s.a, 1.784124116e-3, 1e-9, "layer a: the half-space's");
  is_rel(ehl_units_from_si(&s, EHL_UNIT_SPEED, 1e-3), 0.01184352528, 1e-9,
         "layer Lambda at v = 1 mm/s: the half-space's");
  is_rel(s.thickness_ratio, 0.5604991216, 1e-9, "layer D = d/a");
  p.thickness = 0;
  rc = ehl_units_scales(&p, &s, &why);
  ok(rc == EHL_EINVAL && strstr(why, "layer"),
     "layer without a thickness: EHL_EINVAL ('%s')", why);
}

static void test_units_invalid(void)
{
  static const struct {
    const char *what;
    ehl_si_params p;
  } bad[] = {
    {"nu = 1/2 with the thin coating", {EHL_THIN, 1, 1, 1, 0.5, 1, 0.1}},
    {"G = 0", {EHL_THICK, 1, 1, 0, 0.3, 1, 0}},
    {"G < 0", {EHL_THICK, 1, 1, -1, 0.3, 1, 0}},
    {"nu = -1", {EHL_THICK, 1, 1, 1, -1, 1, 0}},
    {"nu = 0.6", {EHL_THICK, 1, 1, 1, 0.6, 1, 0}},
    {"R = NaN", {EHL_THICK, NAN, 1, 1, 0.3, 1, 0}},
    {"L = inf", {EHL_THICK, 1, INFINITY, 1, 0.3, 1, 0}},
    {"mu = 0", {EHL_THICK, 1, 1, 1, 0.3, 0, 0}},
    {"thin d = 0", {EHL_THIN, 1, 1, 1, 0.3, 1, 0}},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    ehl_scales s;
    const char *why = NULL;
    int rc = ehl_units_scales(&bad[i].p, &s, &why);
    ok(rc == EHL_EINVAL && why && why[0], "refused: %s (%s)", bad[i].what,
       why ? why : "no reason");
  }
}

/* SI -> dimensionless -> SI for every unit, random problems (fixed seed,
 * values spread over decades) */
static void test_units_round_trip(void)
{
  double worst = 0;
  srand(2385);
  for (int k = 0; k < 200; k++) {
    double u[7];
    ehl_si_params p;
    ehl_scales s;
    for (int j = 0; j < 7; j++)
      u[j] = (double)rand() / RAND_MAX;
    p.substrate = k % 2 ? EHL_THIN : EHL_THICK;
    p.radius = pow(10, -4 + 4 * u[0]);
    p.load = pow(10, -2 + 6 * u[1]);
    p.shear_modulus = pow(10, 3 + 8 * u[2]);
    p.poisson = -0.9 + 1.39 * u[3];
    p.viscosity = pow(10, -4 + 6 * u[4]);
    p.thickness = pow(10, -7 + 4 * u[5]);
    if (ehl_units_scales(&p, &s, NULL) != EHL_SUCCESS) {
      ok(0, "round trip problem %d refused", k);
      continue;
    }
    for (int unit = EHL_UNIT_LENGTH; unit <= EHL_UNIT_FORCE; unit++) {
      double v = (u[6] - 0.5) * pow(10, unit - 3);
      double back = ehl_units_to_si(&s, (ehl_unit)unit,
                                    ehl_units_from_si(&s, (ehl_unit)unit, v));
      worst = fmax(worst, fabs(back - v) / fabs(v));
    }
    /* and Lambda against its formula written out here */
    if (p.substrate == EHL_THICK) {
      double want = 6 * M_PI * M_PI * p.viscosity * p.shear_modulus *
                    p.radius * 0.37 / ((1 - p.poisson) * p.load * p.load);
      worst = fmax(worst, fabs(ehl_units_from_si(&s, EHL_UNIT_SPEED, 0.37) /
                               want - 1));
    } else {
      double a = cbrt(3 * p.load * p.thickness * p.radius *
                      (1 - 2 * p.poisson) /
                      (4 * p.shear_modulus * (1 - p.poisson)));
      double want = 32 * p.viscosity * p.radius * p.radius * 0.37 /
                    (p.load * a * a);
      worst = fmax(worst, fabs(ehl_units_from_si(&s, EHL_UNIT_SPEED, 0.37) /
                               want - 1));
    }
  }
  ok(worst <= 1e-14, "SI -> dimensionless -> SI, 200 problems x 7 units, "
     "and Lambda vs its formula: worst rel %.2e <= 1e-14 (a few eps)", worst);
}

/* For Lambda in a set, T = +-0.05: the states at lambda = Lambda -
 * Omega(Lambda; T) include Lambda.  Fixed grids keep this fast; forward
 * and inverse use the same ehl_compute(), so the true root is Lambda. */
static void test_sliding_round_trip(ehl_substrate sub)
{
  static const double Ls[] = {0.02, 0.2, 2, 20};
  static const double Ts[] = {0.05, -0.05};
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  ehl_options o;
  ehl_sliding_options so;
  size_t N;
  double grid[40];
  ehl_result table[40];
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.n = 2048;
  ehl_sliding_options_default(&so);
  so.Lambda_min = 0.005;
  so.Lambda_max = 100;
  N = (size_t)ceil(5 * log10(so.Lambda_max / so.Lambda_min)) + 1;
  for (size_t i = 0; i < N; i++)
    grid[i] = so.Lambda_min *
              pow(so.Lambda_max / so.Lambda_min, (double)i / (double)(N - 1));
  ok(ehl_scan_table(&o, grid, N, table) == EHL_SUCCESS,
     "%s: scan table of %zu points", name, N);
  for (size_t i = 0; i < sizeof Ls / sizeof Ls[0]; i++)
    for (size_t j = 0; j < sizeof Ts / sizeof Ts[0]; j++) {
      ehl_result fwd;
      ehl_states st;
      double best = INFINITY, err = 0;
      int rc = ehl_compute(&o, Ls[i], Ts[j], &fwd), src;
      if (rc != EHL_SUCCESS) {
        ok(0, "%s: forward solve at Lambda = %g: %s", name, Ls[i],
           fwd.message);
        continue;
      }
      src = ehl_sliding_states(&o, &so, fwd.lambda.value, Ts[j], table, N,
                               &st);
      for (size_t k = 0; k < st.count; k++)
        if (fabs(st.state[k].Lambda.value - Ls[i]) < fabs(best)) {
          best = st.state[k].Lambda.value - Ls[i];
          err = st.state[k].Lambda.error;
        }
      ok(src == EHL_SUCCESS && fabs(best) <= err + 1e-9 * Ls[i],
         "%s T = %+.2f Lambda = %g: lambda_s = %.9g -> %zu state(s), "
         "nearest off by %.2e <= its error bar %.2e + 1e-9 Lambda", name,
         Ts[j], Ls[i], fwd.lambda.value, st.count, fabs(best), err);
      /* its Omega is Lambda - lambda_s, and matches the forward Omega */
      for (size_t k = 0; k < st.count; k++)
        if (st.state[k].Lambda.value - Ls[i] == best)
          is_abs(st.state[k].result.Omega.value, fwd.Omega.value,
                 st.state[k].result.Omega.error + fwd.Omega.error +
                     1e-9 * Ls[i],
                 "%s T = %+.2f Lambda = %g: Omega of the state", name, Ts[j],
                 Ls[i]);
    }
}

/* Two states on a fold: T = 0.15 (thick) has lambda(Lambda) falling from 0
 * to a minimum near Lambda = 0.02, then rising: a lambda_s between the
 * minimum and 0 has two states, one on each branch; each must reproduce
 * lambda_s in a forward solve at its Lambda. */
static void test_fold(void)
{
  ehl_options o;
  ehl_sliding_options so;
  ehl_states st;
  double lambda_s = -0.0105, T = 0.15;
  int rc;
  ehl_options_default(&o);
  o.tuning.n = 2048;
  ehl_sliding_options_default(&so);
  so.Lambda_min = 0.002;
  so.Lambda_max = 2;
  so.points = 16;
  rc = ehl_sliding_states(&o, &so, lambda_s, T, NULL, 0, &st);
  ok(rc == EHL_SUCCESS && st.count == 2 && st.state[0].slope < 0 &&
     st.state[1].slope > 0,
     "thick T = 0.15, lambda_s = -0.0105: %zu states (want 2: falling, "
     "rising), most reversed lambda in range %.6g", st.count,
     st.lambda_extremum);
  for (size_t k = 0; k < st.count; k++) {
    ehl_result fwd;
    double L = st.state[k].Lambda.value;
    ehl_compute(&o, L, T, &fwd);
    is_abs(fwd.lambda.value, lambda_s,
           fabs(st.state[k].slope) * st.state[k].Lambda.error +
               fwd.lambda.error + 1e-12,
           "fold state %zu at Lambda = %.9g: forward lambda", k + 1, L);
  }
  /* below the minimum there is none */
  rc = ehl_sliding_states(&o, &so, 2 * st.lambda_extremum, T, NULL, 0, &st);
  ok(rc == EHL_SUCCESS && st.count == 0 && !st.below && !st.above,
     "thick T = 0.15, lambda_s = %.4g below the minimum: no state (%zu)",
     2 * st.lambda_extremum, st.count);
}

/* Interpolation in ln Lambda against direct solves between the table's
 * points: one fixed grid and domain, so both sample one smooth function. */
static void test_interpolation(void)
{
  ehl_options o;
  double L[16], M[16];
  ehl_result rows[16], mid[16];
  ehl_table_interp *t = NULL;
  size_t N = 11;
  double wA = 0, wB = 0, wO = 0, wc = 0;
  ehl_options_default(&o);
  o.problem.substrate = EHL_THIN;
  o.tuning.n = 4096;
  o.problem.x_min = -30;
  o.problem.x_max = 30;
  for (size_t i = 0; i < N; i++)
    L[i] = 0.1 * pow(10, (double)i / 5);   /* 0.1 .. 10, 5 per decade */
  for (size_t i = 0; i + 1 < N; i++)
    M[i] = sqrt(L[i] * L[i + 1]);
  ok(ehl_scan_table(&o, L, N, rows) == EHL_SUCCESS &&
     ehl_scan_table(&o, M, N - 1, mid) == EHL_SUCCESS,
     "thin: table of 11 and 10 midpoints on n = 4096, [-30, 30]");
  ok(ehl_table_interp_create(rows, N, &t) == EHL_SUCCESS, "interpolant");
  for (size_t i = 0; t && i + 1 < N; i++) {
    ehl_result r;
    ehl_table_interp_eval(t, M[i], 0.1, &r);
    ehl_apply_torque(&mid[i], 0.1);
    wA = fmax(wA, fabs(r.A.value / mid[i].A.value - 1));
    wB = fmax(wB, fabs(r.B.value / mid[i].B.value - 1));
    wO = fmax(wO, fabs(r.Omega.value - mid[i].Omega.value) / M[i]);
    wc = fmax(wc, fabs(r.c.value - mid[i].c.value));
  }
  /* the accuracy stated in ehl-spectral(1) for 5 points per decade */
  ok(wA <= 1e-4, "interpolated A vs direct: worst rel %.2e <= 1e-4", wA);
  ok(wB <= 1e-4, "interpolated B vs direct: worst rel %.2e <= 1e-4", wB);
  ok(wO <= 1e-4, "interpolated Omega(T = 0.1) vs direct: worst %.2e "
     "Lambda <= 1e-4 Lambda", wO);
  ok(wc <= 1e-2, "interpolated c vs direct: worst abs %.2e <= 1e-2", wc);
  ok(ehl_table_interp_eval(t, 11, 0, &mid[0]) == EHL_EINVAL,
     "outside the table: EHL_EINVAL");
  ehl_table_interp_free(t);
}

/* The Reynolds outlet (doc/model.md sec. 8) in the sliding form: A and B
 * integrate over the whole film, the cavity's full gap in B, and the
 * torque balance is unchanged.  Round trips as above on fixed graded
 * grids (a cavitating scan and root), and the rigid limit's torque-free
 * rolling: the state at lambda_s ~ 7600 (Lambda ~ 1e4) rolls at the closed
 * form's Omega/lambda (ehl_rigid_cavity_constants), within its bars and
 * the deformation's correction (bounded by the change from Lambda / 10,
 * the correction falling like Lambda^(-3/2) thin, 1/Lambda thick). */
static void test_cavitating_sliding(ehl_substrate sub, size_t n,
                                    const double *Ls, size_t nL)
{
  const char *name = sub == EHL_THICK ? "thick" : "thin";
  ehl_options o;
  ehl_sliding_options so;
  ehl_rigid_cavity rc;
  ehl_states st;
  ehl_result fwd, tenth;
  double grid[8], L = 1e4, lam_s, v, tol;
  size_t N = 6;
  int src;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.problem.cavitation = EHL_CAVITATION_REYNOLDS;
  o.tuning.grid = EHL_GRID_GRADED;
  o.tuning.n = n;
  ehl_sliding_options_default(&so);
  so.Lambda_min = 0.1;
  so.Lambda_max = 50;
  for (size_t i = 0; i < N; i++)
    grid[i] = so.Lambda_min *
              pow(so.Lambda_max / so.Lambda_min, (double)i / (double)(N - 1));
  {
    ehl_result table[8];
    ok(ehl_scan_table(&o, grid, N, table) == EHL_SUCCESS,
       "%s cavitating: scan table of %zu points", name, N);
    for (size_t i = 0; i < nL; i++) {
      double best = INFINITY, err = 0;
      int rc0 = ehl_compute(&o, Ls[i], 0.05, &fwd);
      if (rc0 != EHL_SUCCESS || !isfinite(fwd.x_rupture.value)) {
        ok(0, "%s cavitating: forward solve at Lambda = %g ruptures: %s",
           name, Ls[i], fwd.message);
        continue;
      }
      src = ehl_sliding_states(&o, &so, fwd.lambda.value, 0.05, table, N,
                               &st);
      for (size_t k = 0; k < st.count; k++)
        if (fabs(st.state[k].Lambda.value - Ls[i]) < fabs(best)) {
          best = st.state[k].Lambda.value - Ls[i];
          err = st.state[k].Lambda.error;
          v = st.state[k].result.x_rupture.value;
        }
      ok(src == EHL_SUCCESS && fabs(best) <= err + 1e-9 * Ls[i],
         "%s cavitating T = 0.05 Lambda = %g: lambda_s = %.9g -> %zu "
         "state(s), nearest off by %.2e <= its error bar %.2e + 1e-9 "
         "Lambda", name, Ls[i], fwd.lambda.value, st.count, fabs(best), err);
      ok(st.count > 0 && isfinite(v) && fabs(v - fwd.x_rupture.value) <=
             fwd.x_rupture.error + 1e-9,
         "%s cavitating Lambda = %g: the state's rupture %.8g is the forward "
         "solve's %.8g +- %.2g", name, Ls[i], v, fwd.x_rupture.value,
         fwd.x_rupture.error);
    }
  }
  if (ehl_rigid_cavity_constants(&rc) != EHL_SUCCESS) {
    ok(0, "ehl_rigid_cavity_constants");
    return;
  }
  /* lambda_s of the rigid film at Lambda = 1e4 */
  lam_s = L / (1 + rc.rolling_ratio);
  so.Lambda_min = 2e3;
  so.Lambda_max = 5e4;
  so.points = 4;
  src = ehl_sliding_states(&o, &so, lam_s, 0.0, NULL, 0, &st);
  if (src != EHL_SUCCESS || st.count != 1 ||
      ehl_compute(&o, L / 10, 0.0, &tenth) != EHL_SUCCESS) {
    ok(0, "%s cavitating: one state at lambda_s = %.6g (status %d, %zu "
       "states: %s)", name, lam_s, src, st.count, st.message);
    return;
  }
  v = st.state[0].result.Omega.value / lam_s;
  tol = st.state[0].result.Omega.error / lam_s +
        fabs(v - tenth.Omega.value / tenth.lambda.value);
  is_abs(v, rc.rolling_ratio, tol, "%s cavitating: torque-free Omega/lambda "
         "at Lambda = %.6g (lambda_s = %.6g) against the rigid film's "
         "(1 - r)/(1 + r)", name, st.state[0].Lambda.value, lam_s);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_units_hand();
  test_units_invalid();
  test_units_round_trip();
  test_sliding_round_trip(EHL_THICK);
  test_sliding_round_trip(EHL_THIN);
  test_fold();
  test_interpolation();
  {
    static const double thin_L[] = {0.5, 5}, thick_L[] = {2};
    test_cavitating_sliding(EHL_THIN, 6400, thin_L, 2);
    test_cavitating_sliding(EHL_THICK, 800, thick_L, 1);
  }
  return tap_done();
}
