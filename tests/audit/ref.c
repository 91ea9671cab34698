/* Reference solver for the error-bar audit (doc/audit.md): one Lambda,
 * options from key=value arguments, every estimate printed as
 * "name value error".  mode=compute: ehl_compute (the tool's own estimate
 * on these options); mode=solve: one continuation solve on the fixed grid
 * n (raw values, no bar), for an independent Richardson over n. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <ehl.h>

static void pr(const char *name, ehl_estimate e)
{
  printf("%-16s % .15e %.3e\n", name, e.value, e.error);
}

int main(int argc, char **argv)
{
  ehl_options o;
  ehl_result r;
  double Lambda = 1, T = 0;
  int solve = 0, rc;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_GRADED;
  for (int i = 1; i < argc; i++) {
    char *eq = strchr(argv[i], '=');
    const char *k = argv[i], *v;
    if (!eq) { fprintf(stderr, "ref: bad argument %s\n", argv[i]); return 2; }
    *eq = 0; v = eq + 1;
    if (!strcmp(k, "L")) Lambda = atof(v);
    else if (!strcmp(k, "T")) T = atof(v);
    else if (!strcmp(k, "sub")) o.problem.substrate = !strcmp(v, "thin") ? EHL_THIN : !strcmp(v, "layer") ? EHL_LAYER : EHL_THICK;
    else if (!strcmp(k, "grid")) o.tuning.grid = !strcmp(v, "uniform") ? EHL_GRID_UNIFORM : !strcmp(v, "clustered") ? EHL_GRID_CLUSTERED : EHL_GRID_GRADED;
    else if (!strcmp(k, "n")) o.tuning.n = (size_t) atof(v);
    else if (!strcmp(k, "df")) o.problem.domain_factor = atof(v);
    else if (!strcmp(k, "xmin")) o.problem.x_min = atof(v);
    else if (!strcmp(k, "xmax")) o.problem.x_max = atof(v);
    else if (!strcmp(k, "D")) o.problem.thickness = atof(v);
    else if (!strcmp(k, "nu")) o.problem.poisson = atof(v);
    else if (!strcmp(k, "base")) o.problem.base = !strcmp(v, "slip") ? EHL_BASE_SLIP : EHL_BASE_BONDED;
    else if (!strcmp(k, "cav")) o.problem.cavitation = atoi(v) ? EHL_CAVITATION_REYNOLDS : EHL_CAVITATION_NONE;
    else if (!strcmp(k, "P")) o.problem.cavity_pressure = atof(v);
    else if (!strcmp(k, "tol")) o.driver.tol = atof(v);
    else if (!strcmp(k, "rtol")) o.tuning.rtol = atof(v);
    else if (!strcmp(k, "maxn")) o.driver.max_n = (size_t) atof(v);
    else if (!strcmp(k, "farfield")) o.problem.farfield = atoi(v);
    else if (!strcmp(k, "mode")) solve = !strcmp(v, "solve");
    else { fprintf(stderr, "ref: unknown key %s\n", k); return 2; }
  }
  if (solve) {
    ehl_solver *s;
    rc = ehl_solver_create(&o, Lambda, &s);
    if (rc != EHL_SUCCESS) { fprintf(stderr, "create: %s\n", ehl_strerror(rc)); return 4; }
    rc = ehl_solve_continuation(s, Lambda, T, &r);
    if (rc != EHL_SUCCESS) fprintf(stderr, "solve: %s %s\n", ehl_strerror(rc), ehl_solver_last_error(s));
    ehl_solver_free(s);
  } else {
    rc = ehl_compute(&o, Lambda, T, &r);
    if (rc != EHL_SUCCESS) fprintf(stderr, "compute: %s %s\n", ehl_strerror(rc), r.message);
  }
  printf("status %d converged %d n %zu nodes %zu x %.6g %.6g levels %d order %.3g wall %.2f\n",
         rc, r.converged, r.n, r.nodes, r.x_min, r.x_max, r.error_levels,
         r.observed_order, r.wall_s);
  pr("c", r.c); pr("A", r.A); pr("B", r.B); pr("E", r.E);
  pr("h_min", r.h_min); pr("x_h_min", r.x_h_min); pr("h0", r.h0);
  pr("p_max", r.p_max); pr("x_p_max", r.x_p_max);
  pr("outlet_offset", r.outlet_offset); pr("inlet_width", r.inlet_width);
  pr("x_rupture", r.x_rupture); pr("cavitated_length", r.cavitated_length);
  pr("Omega", r.Omega); pr("lambda", r.lambda); pr("D", r.D);
  return rc == EHL_SUCCESS ? 0 : 3;
}
