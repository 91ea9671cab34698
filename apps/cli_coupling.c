/* cli_coupling.c -- --sliding, physical units, --sweep (the runner: its
 * solves on the library's parallel map, row by row into FILE.part, and
 * --resume; the file format is cli_sweepfile.c's). */
#define _POSIX_C_SOURCE 200809L

#include "cli_coupling.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_curves.h"
#include "cli_output.h"
#include "cli_sweepfile.h"

#define PLUS_MINUS "\xc2\xb1"

static const char *volatile interrupted_part;

static void on_interrupt(int sig)
{
  static const char msg1[] = CLI_PROGRAM ": interrupted; the rows done are "
                             "kept in ";
  static const char msg2[] = " (continue with --resume)\n";
  const char *p = interrupted_part;
  if (p) {
    ssize_t w = write(STDERR_FILENO, msg1, sizeof msg1 - 1);
    w = write(STDERR_FILENO, p, strlen(p));
    w = write(STDERR_FILENO, msg2, sizeof msg2 - 1);
    (void)w;
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

static void sweep_signals(sigset_t *set)
{
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  sigemptyset(set);
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction old, sa;
    sigaddset(set, sigs[i]);
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(sigs[i], &sa, NULL);
  }
}

static void progress(size_t i, size_t points, double Lambda, double wall,
                     int done)
{
  if (isatty(STDERR_FILENO)) {
    fprintf(stderr, "\r" CLI_PROGRAM ": sweep %zu/%zu, Lambda = %-10.4g "
            "(%.2f s)  ", i + 1, points, Lambda, wall);
    if (done)
      fputc('\n', stderr);
  } else {
    fprintf(stderr, CLI_PROGRAM ": sweep %zu/%zu, Lambda = %.6g (%.2f s)\n",
            i + 1, points, Lambda, wall);
  }
  fflush(stderr);
}


/* The points of a sweep are independent ehl_compute calls, each
 * deterministic, so they run on the library's parallel map and the table
 * is the same bit for bit for any number of threads.  The map's commit,
 * on the calling thread, writes the rows in order as they finish (a row is
 * whole or absent); its threads block every signal, so only the calling
 * thread takes them, and never while it writes a row. */
typedef struct {
  const cli_args *a;
  const ehl_options *o;
  ehl_result *rows;
  int *status;
  size_t start;  /* the first row to solve (rows before: resumed) */
  FILE *f;
  const char *part;
  sigset_t block;
  int failed;
} sweep_job;

static void sweep_point(size_t k, void *data)
{
  sweep_job *j = data;
  size_t i = j->start + k;
  double L = sweep_Lambda(j->a->sweep_lo, j->a->sweep_hi,
                          j->a->sweep_points, i);
  j->status[i] = ehl_compute(j->o, L, 0.0, &j->rows[i]);
}

/* row i's line in the file; nonzero (the exit status) if it cannot be
 * written */
static int sweep_commit(size_t k, void *data)
{
  sweep_job *j = data;
  size_t i = j->start + k;
  double L = sweep_Lambda(j->a->sweep_lo, j->a->sweep_hi,
                          j->a->sweep_points, i);
  ehl_result *r = &j->rows[i];
  int rc = j->status[i];
  sigset_t old;
  r->Lambda = L;
  r->substrate = j->o->problem.substrate;
  if (rc != EHL_SUCCESS) {
    r->converged = 0;
    j->failed++;
    if (rc != EHL_EACCURACY) { /* nothing computed: nan, never 0 */
      ehl_estimate *q[] = {&r->c, &r->A, &r->B, &r->E, &r->h_min,
                           &r->x_h_min, &r->h0, &r->p_max, &r->x_rupture,
                           &r->cavitated_length};
      for (size_t m = 0; m < sizeof q / sizeof q[0]; m++)
        q[m]->value = q[m]->error = NAN;
    }
    if (isatty(STDERR_FILENO))
      fputc('\n', stderr);
    cli_error("sweep: Lambda = %g: %s: %s", L, ehl_strerror(rc), r->message);
  }
  /* a row is whole or absent: no signal between its first byte and its
   * sync */
  sigprocmask(SIG_BLOCK, &j->block, &old);
  sweep_write_row(j->f, i, r, j->o->problem.cavitation);
  if (fflush(j->f) != 0 || fsync(fileno(j->f)) != 0 || ferror(j->f)) {
    sigprocmask(SIG_SETMASK, &old, NULL);
    cli_error("--output: cannot write '%s': %s", j->part, strerror(errno));
    return CLI_EXIT_RUNTIME;
  }
  sigprocmask(SIG_SETMASK, &old, NULL);
  progress(i, j->a->sweep_points, L, r->wall_s, i + 1 == j->a->sweep_points);
  return 0;
}

static size_t sweep_threads(const cli_args *a, size_t todo)
{
  long online = sysconf(_SC_NPROCESSORS_ONLN);
  size_t k = a->threads ? a->threads : online > 0 ? (size_t)online : 1;
  if (k > CLI_THREADS_MAX)
    k = CLI_THREADS_MAX;
  return k < todo ? k : todo > 0 ? todo : 1;
}

int cli_run_sweep(const cli_args *a, const ehl_options *o)
{
  const char *target = a->output;
  char *part = malloc(strlen(target) + sizeof ".part");
  char params[512];
  const char *method = o->tuning.method == EHL_DENSE ? "dense" : "nk";
  sweep_file sf;
  FILE *f = NULL;
  size_t start = 0;
  sigset_t block, old;
  int failed = 0, code = CLI_EXIT_OK;
  sweep_job job;
  struct stat st;
  char tag[128];

  memset(&sf, 0, sizeof sf);
  if (!part) {
    cli_error("out of memory");
    return CLI_EXIT_RUNTIME;
  }
  strcpy(part, target);
  strcat(part, ".part");
  sweep_substrate_tag(tag, sizeof tag, &o->problem);
  sweep_params_line(params, sizeof params, tag, a->sweep_lo, a->sweep_hi,
                    a->sweep_points, o->tuning.n, o->driver.tol, method,
                    o->problem.cavitation, o->problem.cavity_pressure);
  if (stat(target, &st) == 0 && !S_ISREG(st.st_mode)) {
    cli_error("--output: '%s' exists and is not a regular file", target);
    free(part);
    return CLI_EXIT_USAGE;
  }
  if (a->resume) {
    char check[512];
    if (access(part, F_OK) != 0) {
      cli_error("--resume: no interrupted sweep '%s' to resume", part);
      free(part);
      return CLI_EXIT_USAGE;
    }
    if (read_sweep(part, "--resume", &sf) != 0) {
      free(part);
      return CLI_EXIT_USAGE;
    }
    sweep_params_line(check, sizeof check, sf.substrate, sf.lo, sf.hi,
                      sf.points, sf.n, sf.tol, sf.method, sf.cavitation,
                      sf.cavity_pressure);
    if (strcmp(check, params) != 0) {
      cli_error("--resume: '%s' holds a different sweep (%s); refusing to "
                "mix them", part, check + 2);
      free(sf.row);
      free(part);
      return CLI_EXIT_USAGE;
    }
    start = sf.rows;
    f = fopen(part, "a");
  } else {
    int fd;
    sf.row = calloc(a->sweep_points, sizeof *sf.row);
    if (!sf.row) {
      cli_error("out of memory");
      free(part);
      return CLI_EXIT_RUNTIME;
    }
    fd = open(part, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
      if (errno == EEXIST)
        cli_error("--output: '%s' exists: an interrupted sweep; continue it "
                  "with --resume, or remove it", part);
      else
        cli_error("--output: cannot create '%s': %s", part, strerror(errno));
      free(sf.row);
      free(part);
      return CLI_EXIT_USAGE;
    }
    f = fdopen(fd, "w");
    if (f)
      fprintf(f, "# ehl-spectral sweep v%d\n%s\n%s\n", SWEEP_VERSION, params,
              sweep_columns_of(o->problem.cavitation));
  }
  if (!f || fflush(f) != 0 || fsync(fileno(f)) != 0) {
    cli_error("--output: cannot write '%s': %s", part, strerror(errno));
    if (f)
      fclose(f);
    free(sf.row);
    free(part);
    return CLI_EXIT_RUNTIME;
  }
  interrupted_part = part;
  sweep_signals(&block);
  for (size_t i = 0; i < start; i++)
    failed += !sf.row[i].converged;
  job.a = a;
  job.o = o;
  job.rows = sf.row;
  job.start = start;
  job.f = f;
  job.part = part;
  job.block = block;
  job.failed = failed;
  job.status = calloc(a->sweep_points, sizeof *job.status);
  if (!job.status) {
    cli_error("out of memory");
    code = CLI_EXIT_RUNTIME;
  } else {
    code = ehl_parallel_map(a->sweep_points - start,
                            (int)sweep_threads(a, a->sweep_points - start),
                            sweep_point, sweep_commit, &job);
  }
  failed = job.failed;
  free(job.status);
  if (code != CLI_EXIT_OK) {
    fclose(f);
    interrupted_part = NULL;
    free(sf.row);
    free(part);
    return code;
  }
  sigprocmask(SIG_BLOCK, &block, &old);
  if (fclose(f) != 0 || rename(part, target) != 0) {
    sigprocmask(SIG_SETMASK, &old, NULL);
    cli_error("--output: cannot rename '%s' onto '%s': %s", part, target,
              strerror(errno));
    interrupted_part = NULL;
    free(sf.row);
    free(part);
    return CLI_EXIT_RUNTIME;
  }
  interrupted_part = NULL;
  sigprocmask(SIG_SETMASK, &old, NULL);
  if (a->curves)
    code = cli_write_curves(a, sf.row, a->sweep_points);
  else if (a->format == CLI_FORMAT_JSON) {
    /* target is the user's path: escaped like every JSON string */
    printf("{");
    cli_json_text(stdout, "sweep", target, 1);
    printf("\"points\": %zu, \"failed\": %d, \"resumed_at\": %zu}\n",
           a->sweep_points, failed, start);
  } else
    printf("# sweep of %zu Lambda from %g to %g (%s substrate) written to "
           "%s%s; %d failed\n",
           a->sweep_points, a->sweep_lo, a->sweep_hi,
           ehl_substrate_name(o->problem.substrate), target,
           start ? " (resumed)" : "", failed);
  free(sf.row);
  free(part);
  if (code != CLI_EXIT_OK)
    return code;
  return failed ? CLI_EXIT_NOCONV : CLI_EXIT_OK;
}


/* ----------------------------------------------------------- sliding */

static void print_state_text(const ehl_state *s, const ehl_scales *sc,
                             int cavitating)
{
  const ehl_result *r = &s->result;
  printf("  Lambda  = %-19.10g " PLUS_MINUS " %-8.2g  entrainment speed\n",
         s->Lambda.value, s->Lambda.error);
  printf("  Omega   = %-19.10g " PLUS_MINUS " %-8.2g  rotation rate%s\n",
         r->Omega.value, r->Omega.error,
         r->Omega.value < 0 ? " (back-spin)" : "");
  printf("  lambda  = %-19.10g   %-8s  sliding speed (given)\n",
         r->lambda.value, "");
  printf("  D       = %-19.10g " PLUS_MINUS " %-8.2g  horizontal force D R / "
         "(L a)\n", r->D.value, r->D.error);
  printf("  c       = %-19.10g " PLUS_MINUS " %-8.2g  indentation\n",
         r->c.value, r->c.error);
  printf("  h_min   = %-19.10g " PLUS_MINUS " %-8.2g  at x = %.6g\n",
         r->h_min.value, r->h_min.error, r->x_h_min.value);
  printf("  h(0)    = %-19.10g " PLUS_MINUS " %-8.2g  film thickness at x = "
         "0\n", r->h0.value, r->h0.error);
  printf("  p_max   = %-19.10g " PLUS_MINUS " %-8.2g  peak pressure\n",
         r->p_max.value, r->p_max.error);
  if (cavitating) {
    if (isfinite(r->x_rupture.value))
      printf("  x_rupt  = %-19.10g " PLUS_MINUS " %-8.2g  rupture (p' = 0, "
             "p = -P)\n", r->x_rupture.value, r->x_rupture.error);
    else
      printf("  x_rupt  = %-19s   %-8s  no cavity\n", "none", "");
    if (isinf(r->cavitated_length.value))
      printf("  cavity  = %-19s   %-8s  unbounded: the cavity reaches the "
             "far field\n", "unbounded", "");
    else
      printf("  cavity  = %-19.10g " PLUS_MINUS " %-8.2g  cavitated length "
             "(rupture to reformation)\n", r->cavitated_length.value,
             r->cavitated_length.error);
  }
  printf("  branch  %s (d lambda / d Lambda = %.4g), %d Brent iterations, "
         "n = %zu\n", s->slope > 0 ? "rising" : "falling", s->slope,
         s->iterations, r->n);
  if (sc) {
    printf("  SI: omega = %.6g " PLUS_MINUS " %.2g rad/s, entrainment "
           "v_w + R omega = %.6g m/s\n",
           ehl_units_to_si(sc, EHL_UNIT_ROTATION, r->Omega.value),
           ehl_units_to_si(sc, EHL_UNIT_ROTATION, r->Omega.error),
           ehl_units_to_si(sc, EHL_UNIT_SPEED, s->Lambda.value));
    printf("      h_min = %.6g " PLUS_MINUS " %.2g m, h(0) = %.6g " PLUS_MINUS
           " %.2g m, p_max = %.6g " PLUS_MINUS " %.2g Pa\n",
           ehl_units_to_si(sc, EHL_UNIT_FILM, r->h_min.value),
           ehl_units_to_si(sc, EHL_UNIT_FILM, r->h_min.error),
           ehl_units_to_si(sc, EHL_UNIT_FILM, r->h0.value),
           ehl_units_to_si(sc, EHL_UNIT_FILM, r->h0.error),
           ehl_units_to_si(sc, EHL_UNIT_PRESSURE, r->p_max.value),
           ehl_units_to_si(sc, EHL_UNIT_PRESSURE, r->p_max.error));
    printf("      drag D = %.6g " PLUS_MINUS " %.2g N/m, indentation c = "
           "%.6g m\n", ehl_units_to_si(sc, EHL_UNIT_FORCE, r->D.value),
           ehl_units_to_si(sc, EHL_UNIT_FORCE, r->D.error),
           ehl_units_to_si(sc, EHL_UNIT_FILM, r->c.value));
    if (cavitating && isfinite(r->x_rupture.value))
      printf("      rupture x = %.6g " PLUS_MINUS " %.2g m, cavitated length "
             "%.6g " PLUS_MINUS " %.2g m\n",
             ehl_units_to_si(sc, EHL_UNIT_LENGTH, r->x_rupture.value),
             ehl_units_to_si(sc, EHL_UNIT_LENGTH, r->x_rupture.error),
             ehl_units_to_si(sc, EHL_UNIT_LENGTH, r->cavitated_length.value),
             ehl_units_to_si(sc, EHL_UNIT_LENGTH, r->cavitated_length.error));
  }
}

static void print_state_json(const ehl_state *s, const ehl_scales *sc,
                             int cavitating)
{
  const ehl_result *r = &s->result;
  printf("\n    {");
  cli_json_num(stdout, "Lambda", s->Lambda.value, 1);
  cli_json_num(stdout, "Omega", r->Omega.value, 1);
  cli_json_num(stdout, "lambda", r->lambda.value, 1);
  cli_json_num(stdout, "D", r->D.value, 1);
  cli_json_num(stdout, "c", r->c.value, 1);
  cli_json_num(stdout, "A", r->A.value, 1);
  cli_json_num(stdout, "B", r->B.value, 1);
  cli_json_num(stdout, "E", r->E.value, 1);
  cli_json_num(stdout, "h_min", r->h_min.value, 1);
  cli_json_num(stdout, "x_h_min", r->x_h_min.value, 1);
  cli_json_num(stdout, "h0", r->h0.value, 1);
  cli_json_num(stdout, "p_max", r->p_max.value, 1);
  if (cavitating) { /* else: as ever */
    cli_json_num(stdout, "x_rupture", r->x_rupture.value, 1);
    cli_json_num(stdout, "cavitated_length", r->cavitated_length.value, 1);
  }
  printf("\"error_estimate\": {");
  cli_json_num(stdout, "Lambda", s->Lambda.error, 1);
  cli_json_num(stdout, "Omega", r->Omega.error, 1);
  cli_json_num(stdout, "D", r->D.error, 1);
  cli_json_num(stdout, "c", r->c.error, 1);
  cli_json_num(stdout, "A", r->A.error, 1);
  cli_json_num(stdout, "B", r->B.error, 1);
  cli_json_num(stdout, "E", r->E.error, 1);
  cli_json_num(stdout, "h_min", r->h_min.error, 1);
  cli_json_num(stdout, "x_h_min", r->x_h_min.error, 1);
  cli_json_num(stdout, "h0", r->h0.error, 1);
  cli_json_num(stdout, "p_max", r->p_max.error, !!cavitating);
  if (cavitating) {
    cli_json_num(stdout, "x_rupture", r->x_rupture.error, 1);
    cli_json_num(stdout, "cavitated_length", r->cavitated_length.error, 0);
  }
  printf("}, ");
  cli_json_num(stdout, "slope", s->slope, 1);
  cli_json_text(stdout, "branch", s->slope > 0 ? "rising" : "falling", 1);
  printf("\"back_spin\": %s, \"brent_iterations\": %d, \"n\": %zu",
         r->Omega.value < 0 ? "true" : "false", s->iterations, r->n);
  if (sc) {
    printf(", \"si\": {");
    cli_json_est(stdout, "omega_rad_s",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_ROTATION,
                                            r->Omega.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_ROTATION,
                                            r->Omega.error)}, 1);
    cli_json_num(stdout, "entrainment_speed_m_s",
             ehl_units_to_si(sc, EHL_UNIT_SPEED, s->Lambda.value), 1);
    cli_json_est(stdout, "h_min_m",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_FILM, r->h_min.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_FILM, r->h_min.error)},
             1);
    cli_json_est(stdout, "h0_m",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_FILM, r->h0.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_FILM, r->h0.error)},
             1);
    cli_json_est(stdout, "indentation_m",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_FILM, r->c.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_FILM, r->c.error)},
             1);
    cli_json_est(stdout, "p_max_Pa",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_PRESSURE,
                                            r->p_max.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_PRESSURE,
                                            r->p_max.error)}, 1);
    cli_json_est(stdout, "drag_N_per_m",
             (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_FORCE, r->D.value),
                            .error = ehl_units_to_si(sc, EHL_UNIT_FORCE, r->D.error)},
             !!cavitating);
    if (cavitating) {
      cli_json_est(stdout, "x_rupture_m",
                   (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_LENGTH,
                                                           r->x_rupture.value),
                                  .error = ehl_units_to_si(sc, EHL_UNIT_LENGTH,
                                                           r->x_rupture.error)},
                   1);
      cli_json_est(stdout, "cavitated_length_m",
                   (ehl_estimate){.value = ehl_units_to_si(sc, EHL_UNIT_LENGTH,
                                                           r->cavitated_length.value),
                                  .error = ehl_units_to_si(sc, EHL_UNIT_LENGTH,
                                                           r->cavitated_length.error)},
                   0);
    }
    printf("}");
  }
  printf("}");
}

/* One --sliding run (or the physical units'): the scan's options, the
 * states found, and the SI scales if any. */
typedef struct {
  ehl_sliding_options so;
  ehl_states st;
  ehl_scales sc, *scp;
  double lambda_s, T;
  double P;            /* the cavity pressure in units of p_max */
  int cavitating;      /* --cavitation reynolds */
  int rc;
} sliding_run;

/* The physical units' scales, the sliding speed and torque from SI (exit
 * status, or CLI_EXIT_OK) */
static int sliding_from_si(const cli_args *a, sliding_run *r)
{
  ehl_scales sc;
  double lambda_s, T;
  ehl_si_params p = {a->substrate, a->radius, a->load, a->shear_modulus,
                     a->poisson, a->viscosity, a->thickness};
  const char *why;
  if (ehl_units_scales(&p, &sc, &why) != EHL_SUCCESS) {
    cli_error("physical units: %s", why);
    return CLI_EXIT_USAGE;
  }
  lambda_s = ehl_units_from_si(&sc, EHL_UNIT_SPEED, a->speed);
  T = ehl_units_from_si(&sc, EHL_UNIT_TORQUE, a->torque_si);
  if (!isfinite(lambda_s) || !isfinite(T)) {
    cli_error("--speed: the dimensionless sliding speed overflows");
    return CLI_EXIT_USAGE;
  }
  if (a->substrate == EHL_THIN && sc.thickness_ratio > 0.1)
    cli_error("warning: --thickness: d/a = %.3g > 0.1; the thin-coating "
              "(Winkler) model assumes d << a", sc.thickness_ratio);
  if (a->substrate == EHL_LAYER &&
      !(sc.thickness_ratio > 0 && sc.thickness_ratio <= 1e4)) {
    cli_error("--thickness: d/a = %.3g is outside (0, 1e4] (a thicker "
              "layer is the half-space)", sc.thickness_ratio);
    return CLI_EXIT_USAGE;
  }
  if (a->cavitation != EHL_CAVITATION_NONE) {
    double P = ehl_units_from_si(&sc, EHL_UNIT_PRESSURE, a->cavity_pressure_si);
    if (!(P >= 0 && P <= EHL_CAVITY_PRESSURE_MAX)) {
      cli_error("--cavity-pressure-si: %g Pa is %g p_Hertz, more than 1e12",
                a->cavity_pressure_si, P);
      return CLI_EXIT_USAGE;
    }
    r->P = P + 0.0;
  }
  r->sc = sc;
  r->scp = &r->sc;
  r->lambda_s = lambda_s;
  r->T = T;
  return CLI_EXIT_OK;
}

/* The scan's range, from --lambda-range or the --table (exit status, or
 * CLI_EXIT_OK; *sf holds the table's rows) */
static int sliding_range(const cli_args *a, const ehl_options *o,
                         ehl_sliding_options *so, sweep_file *sf)
{
  char tag[128];
  sweep_substrate_tag(tag, sizeof tag, &o->problem);
  if (a->lambda_lo > 0) {
    so->Lambda_min = a->lambda_lo;
    so->Lambda_max = a->lambda_hi;
    so->points = a->lambda_points_given
                     ? a->lambda_points
                     : (size_t)ceil(5 * log10(a->lambda_hi / a->lambda_lo)) + 1;
    if (so->points < 3)
      so->points = 3;
  }
  if (a->table) {
    if (read_sweep(a->table, "--table", sf) != 0)
      return CLI_EXIT_USAGE;
    /* the table's outlet must be the solves': its rows bracket the roots
     * that the solves refine (P from Pa: equal to 1e-9 relative) */
    if (sf->cavitation != o->problem.cavitation ||
        fabs(sf->cavity_pressure - o->problem.cavity_pressure) >
            1e-9 * fmax(sf->cavity_pressure, o->problem.cavity_pressure)) {
      if (sf->cavitation != EHL_CAVITATION_NONE && !o->problem.cavitation)
        cli_error("--table: '%s' is a cavitating sweep (cavitation=reynolds "
                  "cavity_pressure=%.17g): solve it with --cavitation "
                  "reynolds and that P", a->table, sf->cavity_pressure);
      else if (sf->cavitation != EHL_CAVITATION_NONE)
        cli_error("--table: '%s' is a cavitating sweep at cavity_pressure="
                  "%.17g, not this command's %.17g", a->table,
                  sf->cavity_pressure, o->problem.cavity_pressure);
      else
        cli_error("--table: '%s' is a Sommerfeld sweep, not a cavitating "
                  "one (drop --cavitation, or sweep with it)", a->table);
      free(sf->row);
      return CLI_EXIT_USAGE;
    }
    if (strcmp(sf->substrate, tag) != 0) {
      cli_error("--table: '%s' is a %s-substrate sweep, not %s", a->table,
                sf->substrate, tag);
      free(sf->row);
      return CLI_EXIT_USAGE;
    }
    if (a->lambda_lo <= 0) {
      so->Lambda_min = sf->lo;
      so->Lambda_max = sf->rows ? sf->row[sf->rows - 1].Lambda : sf->hi;
    }
    if (sf->rows < 2) {
      cli_error("--table: '%s' holds fewer than 2 rows", a->table);
      free(sf->row);
      return CLI_EXIT_USAGE;
    }
  }
  return CLI_EXIT_OK;
}

static void sliding_print_json(const cli_args *a, const sliding_run *r)
{
  const ehl_sliding_options *so = &r->so;
  const ehl_states *st = &r->st;
  const ehl_scales *sc = &r->sc, *scp = r->scp;
  double lambda_s = r->lambda_s, T = r->T;
  int rc = r->rc;
  printf("{");
  cli_json_num(stdout, "lambda_s", lambda_s, 1);
  cli_json_num(stdout, "T", T, 1);
  cli_json_text(stdout, "version", ehl_version(), 1);
  cli_json_text(stdout, "substrate", ehl_substrate_name(a->substrate), 1);
  if (a->substrate == EHL_LAYER) { /* its D (in SI: from d / a) and nu */
    cli_json_num(stdout, "thickness",
                 scp ? sc->thickness_ratio : a->thickness, 1);
    cli_json_num(stdout, "poisson", a->poisson, 1);
    cli_json_text(stdout, "base", a->base == EHL_BASE_SLIP ? "slip" : "bonded",
                  1);
  }
  if (r->cavitating) { /* else: as ever */
    cli_json_text(stdout, "cavitation", "reynolds", 1);
    cli_json_num(stdout, "cavity_pressure", r->P, 1);
  }
  printf("\"Lambda_range\": [");
  cli_json_double(stdout, so->Lambda_min);
  printf(", ");
  cli_json_double(stdout, so->Lambda_max);
  printf("], \"scan_points\": %zu, ", st->scan_points);
  printf("\"count\": %zu, \"states\": [", st->count);
  for (size_t k = 0; k < st->count; k++) {
    print_state_json(&st->state[k], scp, r->cavitating);
    if (k + 1 < st->count)
      printf(",");
  }
  printf("%s], ", st->count ? "\n  " : "");
  printf("\"state_below_range\": %s, \"state_above_range\": %s, ",
         st->below ? "true" : "false", st->above ? "true" : "false");
  cli_json_num(stdout, "lambda_at_Lambda_min", st->lambda_at_min, 1);
  cli_json_num(stdout, "lambda_at_Lambda_max", st->lambda_at_max, 1);
  cli_json_num(stdout, "lambda_min_in_range", st->lambda_extremum, 1);
  cli_json_num(stdout, "lambda_min_in_range_error", st->lambda_extremum_error, 1);
  if (scp) {
    printf("\"si\": {");
    cli_json_num(stdout, "radius_m", a->radius, 1);
    cli_json_num(stdout, "load_N_per_m", a->load, 1);
    cli_json_num(stdout, "shear_modulus_Pa", a->shear_modulus, 1);
    cli_json_num(stdout, "poisson", a->poisson, 1);
    cli_json_num(stdout, "viscosity_Pa_s", a->viscosity, 1);
    cli_json_num(stdout, "speed_m_s", a->speed, 1);
    cli_json_num(stdout, "torque_N", a->torque_si, 1);
    if (r->cavitating)
      cli_json_num(stdout, "cavity_pressure_Pa", a->cavity_pressure_si, 1);
    if (a->substrate == EHL_THIN || a->substrate == EHL_LAYER)
      cli_json_num(stdout, "thickness_m", a->thickness, 1);
    if (a->substrate == EHL_LAYER)
      cli_json_num(stdout, "thickness_ratio", sc->thickness_ratio, 1);
    cli_json_num(stdout, "half_width_m", sc->a, 1);
    cli_json_num(stdout, "p_hertz_Pa", sc->p_max, 1);
    cli_json_num(stdout, "film_scale_m", sc->film, 1);
    cli_json_num(stdout, "speed_scale_m_s", sc->speed, 1);
    cli_json_num(stdout, "torque_scale_N", sc->torque, 1);
    cli_json_num(stdout, "force_scale_N_per_m", sc->force, 0);
    printf("}, ");
  }
  printf("\"converged\": %s, \"message\": ", rc ? "false" : "true");
  cli_json_string(stdout, st->message);
  printf(", ");
  cli_json_num(stdout, "wall_s", st->wall_s, 0);
  printf("}\n");
}

static void sliding_print_text(const cli_args *a, const sliding_run *r)
{
  const ehl_sliding_options *so = &r->so;
  const ehl_states *st = &r->st;
  const ehl_scales *sc = &r->sc, *scp = r->scp;
  double lambda_s = r->lambda_s, T = r->T;
  printf(CLI_PROGRAM " %s: %s substrate, sliding speed lambda = %.10g, "
         "T = %.10g\n", ehl_version(), ehl_substrate_name(a->substrate),
         lambda_s, T);
  if (a->substrate == EHL_LAYER)
    printf("  layer   D = %.10g, nu = %.10g, %s base\n",
           scp ? sc->thickness_ratio : a->thickness, a->poisson,
           a->base == EHL_BASE_SLIP ? "slipping" : "bonded");
  if (r->cavitating)
    printf("  outlet  Reynolds (Swift-Stieber), p >= -P, P = %.10g%s\n", r->P,
           scp ? " (from --cavity-pressure-si)" : "");
  if (scp)
    printf("  from SI: a = %.6g m, p_Hertz = %.6g Pa, film scale "
           "a^2/(2R) = %.6g m, speed scale %.6g m/s, torque scale L a = "
           "%.6g N\n", sc->a, sc->p_max, sc->film, sc->speed, sc->torque);
  if (st->count == 0 && r->rc) /* a failed solve is not "no state" */
    printf("  no state found: the search stopped at a failed solve "
           "(message below)\n");
  else if (st->count == 0)
    printf("  no state: no Lambda in [%g, %g] has Lambda - Omega(Lambda; "
           "T) = %.6g\n", so->Lambda_min, so->Lambda_max, lambda_s);
  else
    printf("  %zu state%s with Lambda in [%g, %g]:\n", st->count,
           st->count == 1 ? "" : "s", so->Lambda_min, so->Lambda_max);
  for (size_t k = 0; k < st->count; k++) {
    printf(" state %zu\n", k + 1);
    print_state_text(&st->state[k], scp, r->cavitating);
  }
  if (st->below)
    printf("  and at least one more state with Lambda < %g (lambda -> 0 "
           "as Lambda -> 0; lambda at the lowest scan point = %.6g)\n",
           so->Lambda_min, st->lambda_at_min);
  if (st->above)
    printf("  and at least one more state with Lambda > %g (lambda at "
           "the highest scan point = %.6g < %.6g)\n", so->Lambda_max,
           st->lambda_at_max, lambda_s);
  if (T > 0) {
    if (isfinite(st->lambda_extremum_error))
      printf("  most reversed sliding in the range at this torque: lambda "
             "= %.8g ± %.2g (at Lambda = %.6g)\n", st->lambda_extremum,
             st->lambda_extremum_error, st->Lambda_extremum);
    else
      printf("  most reversed sliding in the range at this torque: lambda "
             "= %.6g (scan value)\n", st->lambda_extremum);
  }
  printf("  wall time [s]  %.3g\n", st->wall_s);
  if (st->message[0])
    printf("  message        %s\n", st->message);
}

int cli_run_sliding(const cli_args *a, const ehl_options *o)
{
  sliding_run r;
  sweep_file sf = {0};
  int code;
  memset(&r, 0, sizeof r);
  ehl_sliding_options_default(&r.so);
  r.lambda_s = a->lambda_s;
  r.T = a->T;
  ehl_options lo = *o;
  if (a->mode == CLI_MODE_SI && (code = sliding_from_si(a, &r)) != CLI_EXIT_OK)
    return code;
  if (a->mode == CLI_MODE_SI && a->substrate == EHL_LAYER)
    lo.problem.thickness = r.sc.thickness_ratio; /* D = d / a */
  r.cavitating = lo.problem.cavitation == EHL_CAVITATION_REYNOLDS;
  if (a->mode == CLI_MODE_SI && r.cavitating) /* P from Pa */
    lo.problem.cavity_pressure = r.P;
  else
    r.P = lo.problem.cavity_pressure;
  if ((code = sliding_range(a, &lo, &r.so, &sf)) != CLI_EXIT_OK)
    return code;
  r.rc = ehl_sliding_states(&lo, &r.so, r.lambda_s, r.T,
                            a->table ? sf.row : NULL, sf.rows, &r.st);
  free(sf.row);
  if (r.rc > 0) {
    cli_error("%s: %s", ehl_strerror(r.rc), r.st.message);
    return r.rc == EHL_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_RUNTIME;
  }
  if (a->format == CLI_FORMAT_JSON)
    sliding_print_json(a, &r);
  else
    sliding_print_text(a, &r);
  if (r.rc) {
    cli_error("%s: %s", ehl_strerror(r.rc), r.st.message);
    return CLI_EXIT_NOCONV;
  }
  return CLI_EXIT_OK;
}
