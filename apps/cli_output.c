/* cli_output.c -- text, JSON and the profile CSV. */
#define _XOPEN_SOURCE 700

#include "cli_output.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_options.h"

#define PLUS_MINUS "\xc2\xb1"   /* U+00B1 in UTF-8 */

/* The estimates of ehl_result, in output order. */
static const struct {
  const char *key;
  size_t offset;
  int may_be_undefined; /* a layer measure without a layer: null, no fault */
} estimates[] = {
  {"c", offsetof(ehl_result, c), 0},
  {"A", offsetof(ehl_result, A), 0},
  {"B", offsetof(ehl_result, B), 0},
  {"E", offsetof(ehl_result, E), 0},
  {"h_min", offsetof(ehl_result, h_min), 0},
  {"x_h_min", offsetof(ehl_result, x_h_min), 0},
  {"h0", offsetof(ehl_result, h0), 0},
  {"p_max", offsetof(ehl_result, p_max), 0},
  {"x_p_max", offsetof(ehl_result, x_p_max), 0},
  {"outlet_offset", offsetof(ehl_result, outlet_offset), 1},
  {"inlet_width", offsetof(ehl_result, inlet_width), 1},
  {"x_rupture", offsetof(ehl_result, x_rupture), 1},
  {"cavitated_length", offsetof(ehl_result, cavitated_length), 1},
  {"Omega", offsetof(ehl_result, Omega), 0},
  {"lambda", offsetof(ehl_result, lambda), 0},
  {"D", offsetof(ehl_result, D), 0},
};
#define N_ESTIMATES (sizeof estimates / sizeof estimates[0])

static const ehl_estimate *estimate(const ehl_result *r, size_t i)
{
  return (const ehl_estimate *)((const char *)r + estimates[i].offset);
}

/* Plain numbers of ehl_result that must be finite when it is printed. */
static const struct {
  const char *key;
  size_t offset;
} scalars[] = {
  {"Lambda", offsetof(ehl_result, Lambda)},
  {"T", offsetof(ehl_result, T)},
  {"x_min", offsetof(ehl_result, x_min)},
  {"x_max", offsetof(ehl_result, x_max)},
  {"residual", offsetof(ehl_result, residual)},
  {"observed_order", offsetof(ehl_result, observed_order)},
  {"load_error", offsetof(ehl_result, load_error)},
  {"flux_error", offsetof(ehl_result, flux_error)},
  {"wall_s", offsetof(ehl_result, wall_s)},
};
#define N_SCALARS (sizeof scalars / sizeof scalars[0])

static double scalar(const ehl_result *r, size_t i)
{
  return *(const double *)((const char *)r + scalars[i].offset);
}

const char *cli_result_nonfinite(const ehl_result *r)
{
  for (size_t i = 0; i < N_ESTIMATES; i++) {
    if (estimates[i].may_be_undefined)
      continue;
    if (!isfinite(estimate(r, i)->value))
      return estimates[i].key;
    if (!isfinite(estimate(r, i)->error))
      return "an error estimate";
  }
  for (size_t i = 0; i < N_SCALARS; i++)
    if (!isfinite(scalar(r, i)))
      return scalars[i].key;
  return NULL;
}

/* Shortest "%.Ng" that reads back as the same double (round-trip). */
static void format_exact(char *buf, size_t len, double v)
{
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v)
      return;
  }
}

/* ---------------------------------------------------------------- text */

/* The value to the digit its error bar reaches, plus one guard digit. */
static void format_measured(char *buf, size_t len, double v, double err)
{
  int digits = 10;
  if (!isfinite(v)) {
    snprintf(buf, len, "undefined");
    return;
  }
  if (isfinite(err) && err > 0 && v != 0) {
    digits = (int)floor(log10(fabs(v))) - (int)floor(log10(err)) + 2;
    digits = digits < 2 ? 2 : digits > 17 ? 17 : digits;
  }
  snprintf(buf, len, "%#.*g", digits, v);   /* '#': keep trailing zeros */
}

static void format_error(char *buf, size_t len, double err)
{
  if (isfinite(err))
    snprintf(buf, len, "%.2g", err);
  else
    snprintf(buf, len, "?");
}

/* the grids behind the error bars (ehl_result.error_levels) */
static const char *coarser_grids(const ehl_result *r)
{
  switch (r->error_levels) {
  case 2: return "n/2";
  case 3: return "n/2, n/4";
  case 4: return "n/2, n/4, n/8";
  default: return "no coarser grid";
  }
}

static void text_line(FILE *out, const char *label, const ehl_estimate *e,
                      const char *meaning)
{
  char v[40], err[16];
  format_measured(v, sizeof v, e->value, e->error);
  format_error(err, sizeof err, e->error);
  fprintf(out, "  %-7s = %-19s " PLUS_MINUS " %-8s  %s\n", label, v, err,
          meaning);
}

/* "h_min = v ± e  at x = v ± e" for a value and its location. */
static void text_located(FILE *out, const char *label, const ehl_estimate *e,
                         const ehl_estimate *x)
{
  char v[40], err[16], xv[40], xerr[16];
  format_measured(v, sizeof v, e->value, e->error);
  format_error(err, sizeof err, e->error);
  format_measured(xv, sizeof xv, x->value, x->error);
  format_error(xerr, sizeof xerr, x->error);
  fprintf(out, "  %-7s = %-19s " PLUS_MINUS " %-8s  at x = %s " PLUS_MINUS
          " %s\n", label, v, err, xv, xerr);
}

static void text_number(FILE *out, const char *label, double v)
{
  char buf[32];
  if (isfinite(v))
    snprintf(buf, sizeof buf, "%.3g", v);
  else
    snprintf(buf, sizeof buf, "undefined");
  fprintf(out, "  %-14s %s\n", label, buf);
}

/* A failed solve computed none of the quantities: they print as null in
 * JSON and "undefined ± ?" in text, never as the zeros the library leaves
 * in them (a script would read 0 +- 0 as exact). */
static ehl_result shown_result(const ehl_result *r)
{
  ehl_result s = *r;
  if (!r->converged)
    for (size_t i = 0; i < N_ESTIMATES; i++) {
      ehl_estimate *e = (ehl_estimate *)((char *)&s + estimates[i].offset);
      e->value = e->error = NAN;
      e->discretization = e->domain = e->solver = NAN;
    }
  if (s.x_min == 0 && s.x_max == 0) /* no grid was made: no domain */
    s.x_min = s.x_max = NAN;
  if (!r->converged) { /* a 0 here is "not computed", not a zero error */
    if (s.load_error == 0)
      s.load_error = NAN;
    if (s.flux_error == 0)
      s.flux_error = NAN;
    if (s.residual == 0)
      s.residual = NAN;
  }
  for (size_t i = 0; i < N_ESTIMATES; i++) {
    /* a value that was not computed has no budget either: null, not 0 */
    ehl_estimate *e = (ehl_estimate *)((char *)&s + estimates[i].offset);
    if (!isfinite(e->value) || !isfinite(e->error))
      e->discretization = e->domain = e->solver = NAN;
  }
  return s;
}

void cli_print_text(FILE *out, const ehl_result *res, int status,
                    int fixed_grid)
{
  ehl_result shown = shown_result(res);
  const ehl_result *r = &shown;
  char L[32], T[32];
  format_exact(L, sizeof L, r->Lambda);
  format_exact(T, sizeof T, r->T);
  fprintf(out, CLI_PROGRAM " %s: %s substrate, Lambda = %s, T = %s\n",
          ehl_version(), ehl_substrate_name(r->substrate), L, T);
  if (r->substrate == EHL_LAYER)
    fprintf(out, "  layer   D = %.10g, nu = %.10g, %s base; dry contact "
                 "half-width b = %.8g (the edges are at -+b)\n",
            r->thickness, r->poisson,
            r->base == EHL_BASE_SLIP ? "slipping" : "bonded",
            r->contact_halfwidth);
  text_line(out, "c", &r->c, "indentation");
  text_line(out, "A", &r->A, "Poiseuille part of the torque");
  text_line(out, "B", &r->B, "shear part of the torque");
  text_line(out, "E", &r->E, "moment of the pressure");
  text_located(out, "h_min", &r->h_min, &r->x_h_min);
  text_line(out, "h(0)", &r->h0, "film thickness at x = 0");
  text_located(out, "p_max", &r->p_max, &r->x_p_max);
  text_line(out, "outlet", &r->outlet_offset, "offset x_hmin - 1 of the constriction");
  text_line(out, "inlet", &r->inlet_width, "inlet width -1 - x where p(x) = p(-1)/2");
  if (!isnan(res->cavitated_length.value)) { /* --cavitation reynolds */
    text_line(out, "rupture", &r->x_rupture, "x where p first reaches -P (film rupture)");
    if (isinf(res->cavitated_length.value))
      fprintf(out, "  %-7s = %-19s   %-8s  the cavity does not close: it "
              "reaches the far field (null in JSON)\n", "cavity",
              "unbounded", "");
    else
      text_line(out, "cavity", &r->cavitated_length, "cavitated length (rupture to reformation)");
  }
  text_line(out, "Omega", &r->Omega, "rotation rate at torque T");
  text_line(out, "lambda", &r->lambda, "sliding speed Lambda - Omega");
  text_line(out, "D", &r->D, "horizontal force D R / (L a)");
  if (!isfinite(r->x_min) || !isfinite(r->x_max))
    fprintf(out, "  %-14s %zu nodes; no domain or spacing to report (no "
            "solution)\n", "grid", r->nodes ? r->nodes : r->n);
  else if (r->grid == EHL_GRID_GRADED)
    fprintf(out, "  %-14s %zu graded nodes (%zu intervals) on [%.6g, %.6g], "
            "finest spacing %.3g; errors from %s\n", "grid", r->nodes,
            r->n, r->x_min, r->x_max, r->dx_min, coarser_grids(r));
  else if (r->nodes && r->nodes != r->n)
    fprintf(out, "  %-14s %zu clustered nodes of %zu intervals on [%.6g, %.6g], "
            "finest spacing %.3g; errors from %s\n", "grid", r->nodes,
            r->n, r->x_min, r->x_max, r->dx_min, coarser_grids(r));
  else
    fprintf(out, "  %-14s %zu points on [%.6g, %.6g]; errors from %s\n",
            "grid", r->n, r->x_min, r->x_max, coarser_grids(r));
  fprintf(out, "  %-14s %d Newton, %d Krylov, %d continuation steps\n",
          "iterations", r->newton_iterations, r->krylov_iterations,
          r->continuation_steps);
  text_number(out, "residual", r->residual);
  /* 0 is the library's "unknown" (fewer than 3 levels, or no steady
   * sign): printed as ?, never as an order of 0 */
  text_number(out, "observed order",
              r->observed_order > 0 ? r->observed_order : NAN);
  text_number(out, "load error", r->load_error);
  text_number(out, "flux error", r->flux_error);
  text_number(out, "wall time [s]", r->wall_s);
  /* Newton's convergence and the error target are two facts: a converged
   * solve may still miss --tol ("converged yes (requested accuracy not
   * reached)" read as a success) */
  fprintf(out, "  %-14s %s\n", "converged",
          r->converged ? "yes (Newton converged on every grid)"
                       : "no (Newton did not converge)");
  fprintf(out, "  %-14s %s\n", "tolerance",
          status == EHL_SUCCESS && fixed_grid
              ? "none asked (a fixed grid, --n): the bars are what it gives"
          : status == EHL_SUCCESS   ? "met"
          : status == EHL_EACCURACY ? "NOT met (requested accuracy not "
                                      "reached)"
                                    : "not known (no solution)");
  if (status != EHL_SUCCESS && status != EHL_EACCURACY)
    fprintf(out, "  %-14s %s\n", "status", ehl_strerror(status));
  if (r->message[0])
    fprintf(out, "  %-14s %s\n", "message", r->message);
  if (r->other_branch) /* ehl_result's other_branch: the layer's folds */
    fprintf(out, "  %-14s a second solution exists at this Lambda, from "
            "the dry limit (on n = %zu: c = %.10g, A = %.6g, B = %.6g, "
            "h_min = %.6g); this one is the branch continued down from "
            "Lambda = 0.1\n", "warning", r->other_n, r->other_c, r->other_A,
            r->other_B, r->other_h_min);
}

/* ---------------------------------------------------------------- JSON */

/* Length of the valid UTF-8 sequence at s, or 0 if it is not one. */
static size_t utf8_length(const unsigned char *s)
{
  size_t n;
  unsigned long cp;
  if (s[0] < 0x80)
    return 1;
  if (s[0] >= 0xc2 && s[0] <= 0xdf)
    n = 2, cp = s[0] & 0x1f;
  else if ((s[0] & 0xf0) == 0xe0)
    n = 3, cp = s[0] & 0x0f;
  else if (s[0] >= 0xf0 && s[0] <= 0xf4)
    n = 4, cp = s[0] & 0x07;
  else
    return 0;
  for (size_t i = 1; i < n; i++) {   /* stops at the terminating NUL */
    if ((s[i] & 0xc0) != 0x80)
      return 0;
    cp = cp << 6 | (s[i] & 0x3f);
  }
  if (n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff)))
    return 0;                        /* overlong, or a surrogate */
  if (n == 4 && (cp < 0x10000 || cp > 0x10ffff))
    return 0;
  return n;
}

static void json_char(FILE *out, unsigned char c)
{
  switch (c) {
  case '"': fputs("\\\"", out); break;
  case '\\': fputs("\\\\", out); break;
  case '\n': fputs("\\n", out); break;
  case '\r': fputs("\\r", out); break;
  case '\t': fputs("\\t", out); break;
  default:
    if (c < 0x20 || c == 0x7f)
      fprintf(out, "\\u%04x", c);
    else
      fputc(c, out);
  }
}

void cli_json_string(FILE *out, const char *s)
{
  const unsigned char *u = (const unsigned char *)s;
  fputc('"', out);
  while (*u) {
    size_t n = utf8_length(u);
    if (n == 0)
      fputs("\\ufffd", out), n = 1;
    else if (n == 1)
      json_char(out, *u);
    else
      fwrite(u, 1, n, out);
    u += n;
  }
  fputc('"', out);
}

void cli_json_double(FILE *out, double v)
{
  if (isfinite(v))
    fprintf(out, "%.17g", v);
  else
    fputs("null", out);
}

void cli_json_num(FILE *out, const char *key, double v, int comma)
{
  cli_json_string(out, key);
  fputs(": ", out);
  cli_json_double(out, v);
  fputs(comma ? ", " : "", out);
}

void cli_json_est(FILE *out, const char *key, ehl_estimate e, int comma)
{
  cli_json_string(out, key);
  fputs(": {", out);
  cli_json_num(out, "value", e.value, 1);
  cli_json_num(out, "error", e.error, 0);
  fprintf(out, "}%s", comma ? ", " : "");
}

void cli_json_text(FILE *out, const char *key, const char *text, int comma)
{
  cli_json_string(out, key);
  fputs(": ", out);
  cli_json_string(out, text);
  fputs(comma ? ", " : "", out);
}

/* An object being written: one key per line at one indentation. */
typedef struct {
  FILE *out;
  const char *indent;
  int count;
} json_object;

static void json_key(json_object *o, const char *key)
{
  fprintf(o->out, "%s\n%s", o->count++ ? "," : "", o->indent);
  cli_json_string(o->out, key);
  fputs(": ", o->out);
}

static void json_number(json_object *o, const char *key, double v)
{
  char buf[32];
  json_key(o, key);
  if (!isfinite(v)) {         /* JSON has no NaN or inf */
    fputs("null", o->out);
    return;
  }
  format_exact(buf, sizeof buf, v);
  fputs(buf, o->out);
}

static void json_text(json_object *o, const char *key, const char *value)
{
  json_key(o, key);
  cli_json_string(o->out, value);
}

static void json_errors(FILE *out, const ehl_result *r)
{
  json_object e = {out, "    ", 0};
  fputs("{", out);
  for (size_t i = 0; i < N_ESTIMATES; i++)
    json_number(&e, estimates[i].key, estimate(r, i)->error);
  fputs("\n  }", out);
}

/* "error_budget": {"c": {"discretization": .., "domain": .., "solver": ..},
 * ...}: the three parts whose sum is each error_estimate entry */
static void json_budget(FILE *out, const ehl_result *r)
{
  json_object b = {out, "    ", 0};
  fputs("{", out);
  for (size_t i = 0; i < N_ESTIMATES; i++) {
    const ehl_estimate *q = estimate(r, i);
    json_object parts = {out, "      ", 0};
    json_key(&b, estimates[i].key);
    fputs("{", out);
    json_number(&parts, "discretization", q->discretization);
    json_number(&parts, "domain", q->domain);
    json_number(&parts, "solver", q->solver);
    fputs("\n    }", out);
  }
  fputs("\n  }", out);
}

void cli_print_json(FILE *out, const ehl_result *res, int status)
{
  ehl_result shown = shown_result(res);
  const ehl_result *r = &shown;
  json_object o = {out, "  ", 0};
  fputs("{", out);
  json_text(&o, "version", ehl_version());
  json_text(&o, "substrate", ehl_substrate_name(r->substrate));
  if (r->substrate == EHL_LAYER) { /* the layer's own parameters */
    json_number(&o, "thickness", r->thickness);
    json_number(&o, "poisson", r->poisson);
    json_text(&o, "base", r->base == EHL_BASE_SLIP ? "slip" : "bonded");
    json_number(&o, "contact_halfwidth", r->contact_halfwidth);
  }
  json_number(&o, "Lambda", r->Lambda);
  json_number(&o, "T", r->T);
  for (size_t i = 0; i < N_ESTIMATES; i++)
    json_number(&o, estimates[i].key, estimate(r, i)->value);
  json_key(&o, "error_estimate");
  json_errors(out, r);
  json_key(&o, "error_budget");
  json_budget(out, r);
  json_key(&o, "n");
  fprintf(out, "%zu", r->n);
  json_key(&o, "nodes");
  fprintf(out, "%zu", r->nodes ? r->nodes : r->n);
  json_text(&o, "grid", r->grid == EHL_GRID_GRADED      ? "graded"
                        : r->grid == EHL_GRID_CLUSTERED ? "clustered"
                                                        : "uniform");
  json_number(&o, "x_min", r->x_min);
  json_number(&o, "x_max", r->x_max);
  json_key(&o, "newton_iterations");
  fprintf(out, "%d", r->newton_iterations);
  json_key(&o, "krylov_iterations");
  fprintf(out, "%d", r->krylov_iterations);
  json_key(&o, "continuation_steps");
  fprintf(out, "%d", r->continuation_steps);
  json_key(&o, "convolutions");
  fprintf(out, "%ld", r->convolutions);
  json_key(&o, "total_convolutions");
  fprintf(out, "%ld", r->total_convolutions);
  json_number(&o, "residual", r->residual);
  json_number(&o, "observed_order",
              r->observed_order > 0 ? r->observed_order : NAN);
  json_key(&o, "error_levels");
  fprintf(out, "%d", r->error_levels);
  json_number(&o, "load_error", r->load_error);
  json_number(&o, "flux_error", r->flux_error);
  json_key(&o, "converged");
  fputs(r->converged ? "true" : "false", out);
  json_text(&o, "status", ehl_strerror(status));
  json_text(&o, "message", r->message);
  if (r->substrate == EHL_LAYER) { /* a second solution (other_branch) */
    json_key(&o, "other_branch");
    if (!r->other_branch) {
      fputs("null", out);
    } else {
      json_object b = {out, "    ", 0};
      fputs("{", out);
      json_key(&b, "n");
      fprintf(out, "%zu", r->other_n);
      json_number(&b, "c", r->other_c);
      json_number(&b, "A", r->other_A);
      json_number(&b, "B", r->other_B);
      json_number(&b, "h_min", r->other_h_min);
      fputs("\n  }", out);
    }
  }
  json_number(&o, "wall_s", r->wall_s);
  fputs("\n}\n", out);
}

/* ------------------------------------------------------------- profile */

/* The temporary file to remove if a signal ends the program mid-solve. */
static char *volatile pending_tmp;

static void remove_pending(int sig)
{
  char *tmp = pending_tmp;
  if (tmp)
    unlink(tmp);              /* async-signal-safe */
  signal(sig, SIG_DFL);
  raise(sig);
}

static void catch_signals(void)
{
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction old, sa;
    /* Leave alone what the caller chose to ignore (nohup). */
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_pending;
    sigemptyset(&sa.sa_mask);
    sigaction(sigs[i], &sa, NULL);
  }
}

/* Mode of the finished file: the old file's, or what creat() would give. */
static mode_t target_mode(const char *path)
{
  struct stat st;
  mode_t mask;
  if (stat(path, &st) == 0)
    return st.st_mode & 07777;
  mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

/* Refuse targets that rename() would wrongly replace (as root, /dev/null). */
static int check_target(const char *path, const char *option)
{
  struct stat st;
  if (stat(path, &st) != 0)
    return 0;                 /* does not exist yet: fine */
  if (S_ISDIR(st.st_mode)) {
    cli_error("%s: '%s' is a directory", option, path);
    return -1;
  }
  if (!S_ISREG(st.st_mode)) {
    cli_error("%s: '%s' exists and is not a regular file", option, path);
    return -1;
  }
  return 0;
}

/* rename() onto a symbolic link would replace the link: write beside the
 * file it points to instead.  Returns a malloc'd path, or NULL. */
static char *resolve_target(const char *path)
{
  struct stat st;
  char *real;
  if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode) &&
      (real = realpath(path, NULL)) != NULL)
    return real;
  real = malloc(strlen(path) + 1);
  return real ? strcpy(real, path) : NULL;
}

int cli_profile_open(cli_profile *pf, const char *path)
{
  return cli_file_open(pf, path, "--profile");
}

int cli_file_open(cli_profile *pf, const char *path, const char *option)
{
  size_t len;
  int fd;
  pf->path = path;
  pf->option = option;
  pf->file = NULL;
  pf->tmp = NULL;
  pf->target = NULL;
  if (check_target(path, option) != 0)
    return -1;
  pf->target = resolve_target(path);
  len = pf->target ? strlen(pf->target) : 0;
  pf->tmp = pf->target ? malloc(len + sizeof ".XXXXXX") : NULL;
  if (!pf->tmp) {
    cli_error("%s: out of memory", option);
    cli_profile_discard(pf);
    return -1;
  }
  memcpy(pf->tmp, pf->target, len);
  memcpy(pf->tmp + len, ".XXXXXX", sizeof ".XXXXXX");
  catch_signals();
  fd = mkstemp(pf->tmp);
  if (fd < 0) {
    cli_error("%s: cannot create '%s': %s", option, path, strerror(errno));
    free(pf->tmp);
    pf->tmp = NULL;
    cli_profile_discard(pf);
    return -1;
  }
  pending_tmp = pf->tmp;
  if (fchmod(fd, target_mode(pf->target)) != 0 ||
      !(pf->file = fdopen(fd, "w"))) {
    cli_error("%s: cannot prepare '%s': %s", option, path, strerror(errno));
    close(fd);
    cli_profile_discard(pf);
    return -1;
  }
  return 0;
}

void cli_profile_discard(cli_profile *pf)
{
  if (pf->file)
    fclose(pf->file);
  pf->file = NULL;
  if (pf->tmp) {
    unlink(pf->tmp);
    pending_tmp = NULL;
    free(pf->tmp);
  }
  pf->tmp = NULL;
  free(pf->target);
  pf->target = NULL;
}

static int profile_fail(cli_profile *pf, const char *what, int err)
{
  if (err)
    cli_error("%s: %s '%s': %s", pf->option, what, pf->path, strerror(err));
  else
    cli_error("%s: %s '%s'", pf->option, what, pf->path);
  cli_profile_discard(pf);
  return -1;
}

/* Header and one row per grid point; -1 with errno on a write error. */
static int write_rows(FILE *f, size_t n, const double *x, const double *p,
                      const double *h, const double *d)
{
  if (fputs("x,p,h,delta\n", f) < 0)
    return -1;
  for (size_t i = 0; i < n; i++)
    if (fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", x[i], p[i], h[i], d[i]) < 0)
      return -1;
  return fflush(f) != 0 || fsync(fileno(f)) != 0 ? -1 : 0;
}

static int all_finite(const double *v, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return 0;
  return 1;
}

int cli_profile_commit(cli_profile *pf, const ehl_solver *s)
{
  size_t n = ehl_solver_size(s);
  double *x;
  int status, err;
  if (n == 0 || n > SIZE_MAX / (4 * sizeof *x))
    return profile_fail(pf, "the solver has no profile for", 0);
  x = malloc(4 * n * sizeof *x);
  if (!x)
    return profile_fail(pf, "out of memory writing", 0);
  status = ehl_solver_profile(s, x, x + n, x + 2 * n, x + 3 * n);
  if (status != EHL_SUCCESS || !all_finite(x, 4 * n)) {
    free(x);
    return profile_fail(pf, status ? ehl_strerror(status)
                                   : "non-finite values, not writing", 0);
  }
  errno = 0;
  status = write_rows(pf->file, n, x, x + n, x + 2 * n, x + 3 * n);
  err = errno;
  free(x);
  if (status != 0)
    return profile_fail(pf, "cannot write", err ? err : EIO);
  return cli_file_commit(pf);
}

int cli_file_commit(cli_profile *pf)
{
  int status;
  if (fflush(pf->file) != 0 || fsync(fileno(pf->file)) != 0 ||
      ferror(pf->file))
    return profile_fail(pf, "cannot write", errno ? errno : EIO);
  status = fclose(pf->file);
  pf->file = NULL;
  if (status != 0)
    return profile_fail(pf, "cannot write", errno);
  if (rename(pf->tmp, pf->target) != 0)
    return profile_fail(pf, "cannot rename the temporary file onto", errno);
  pending_tmp = NULL;
  free(pf->tmp);
  pf->tmp = NULL;
  cli_profile_discard(pf);    /* frees target; nothing left to remove */
  return 0;
}
