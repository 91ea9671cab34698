/* cli_sweepfile.c -- the sweep file: its format, its rows, its reader.
 *
 * Format version 1, written row by row to FILE.part, each row
 * flushed and synced with SIGINT/SIGTERM/SIGHUP blocked (a row is whole or
 * absent), renamed onto FILE when the last row is in:
 *   # ehl-spectral sweep v1
 *   # substrate=thick lo=... hi=... points=N n=0 tol=1e-06 method=nk
 *   index,Lambda,converged,n,c,c_error,...,wall_s
 *   0,1.0000000000000001e-05,1,16384,...
 * A cavitating sweep (--cavitation reynolds) ends line 2 with
 * " cavitation=reynolds cavity_pressure=P" and its rows with four more
 * columns, x_rupture,x_rupture_error,cavitated_length,
 * cavitated_length_error (after wall_s: the first 21 keep their places);
 * a Sommerfeld sweep's file is what it always was.
 * --resume checks the header against the command line and every row (its
 * index, its Lambda, its field count, a final newline) before appending;
 * anything else is refused with exit 2 and the file left as it is. */
#define _POSIX_C_SOURCE 200809L

#include "cli_sweepfile.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_options.h"
#include "cli_output.h"

const char *const sweep_columns =
    "index,Lambda,converged,n,c,c_error,A,A_error,B,B_error,E,E_error,"
    "h_min,h_min_error,x_h_min,x_h_min_error,h0,h0_error,p_max,p_max_error,"
    "wall_s";
const char *const sweep_columns_cavitating =
    "index,Lambda,converged,n,c,c_error,A,A_error,B,B_error,E,E_error,"
    "h_min,h_min_error,x_h_min,x_h_min_error,h0,h0_error,p_max,p_max_error,"
    "wall_s,x_rupture,x_rupture_error,cavitated_length,"
    "cavitated_length_error";

double sweep_Lambda(double lo, double hi, size_t points, size_t i)
{
  if (i + 1 == points)
    return hi;
  return lo * pow(hi / lo, (double)i / (double)(points - 1));
}

/* The substrate as a sweep file names it: thick, thin, or the layer with
 * its parameters (one word: a resumed sweep must be of the same layer). */
void sweep_substrate_tag(char *buf, size_t len, const ehl_problem *p)
{
  if (p->substrate == EHL_LAYER)
    snprintf(buf, len, "layer:D=%.17g:nu=%.17g:base=%s", p->thickness,
             p->poisson, p->base == EHL_BASE_SLIP ? "slip" : "bonded");
  else
    snprintf(buf, len, "%s", ehl_substrate_name(p->substrate));
}

const char *sweep_columns_of(ehl_cavitation cavitation)
{
  return cavitation == EHL_CAVITATION_REYNOLDS ? sweep_columns_cavitating
                                               : sweep_columns;
}

void sweep_params_line(char *buf, size_t len, const char *substrate,
                       double lo, double hi, size_t points, size_t n,
                       double tol, const char *method,
                       ehl_cavitation cavitation, double cavity_pressure)
{
  int k = snprintf(buf, len, "# substrate=%s lo=%.17g hi=%.17g points=%zu "
                   "n=%zu tol=%.17g method=%s", substrate, lo, hi, points, n,
                   tol, method);
  if (cavitation == EHL_CAVITATION_REYNOLDS && k >= 0 && (size_t)k < len)
    snprintf(buf + k, len - (size_t)k,
             " cavitation=reynolds cavity_pressure=%.17g", cavity_pressure);
}

void sweep_write_row(FILE *f, size_t i, const ehl_result *r,
                     ehl_cavitation cavitation)
{
  const ehl_estimate *q[] = {&r->c, &r->A, &r->B, &r->E, &r->h_min,
                             &r->x_h_min, &r->h0, &r->p_max};
  fprintf(f, "%zu,%.17g,%d,%zu", i, r->Lambda, r->converged, r->n);
  for (size_t k = 0; k < sizeof q / sizeof q[0]; k++)
    fprintf(f, ",%.17g,%.17g", q[k]->value, q[k]->error);
  fprintf(f, ",%.6g", r->wall_s);
  if (cavitation == EHL_CAVITATION_REYNOLDS)
    fprintf(f, ",%.17g,%.17g,%.17g,%.17g", r->x_rupture.value,
            r->x_rupture.error, r->cavitated_length.value,
            r->cavitated_length.error);
  fputc('\n', f);
}

/* Parse one row of ncol fields; 0 or -1 with *why. */
static int parse_row(char *line, size_t want_index, double want_Lambda,
                     size_t ncol, ehl_result *r, const char **why)
{
  double v[SWEEP_COLUMNS_CAVITATING];
  size_t k = 0;
  char *save = NULL;
  ehl_estimate *q[] = {&r->c, &r->A, &r->B, &r->E, &r->h_min,
                       &r->x_h_min, &r->h0, &r->p_max};
  for (char *tok = strtok_r(line, ",", &save); tok;
       tok = strtok_r(NULL, ",", &save)) {
    char *end;
    if (k == ncol) {
      *why = "has too many fields";
      return -1;
    }
    errno = 0;
    v[k] = strtod(tok, &end);
    if (end == tok || *end != '\0') {
      *why = "holds a field that is not a number";
      return -1;
    }
    k++;
  }
  if (k != ncol) {
    *why = "has too few fields";
    return -1;
  }
  if (v[0] != (double)want_index) {
    *why = "has the wrong index";
    return -1;
  }
  if (!(fabs(v[1] - want_Lambda) <= 1e-12 * want_Lambda)) {
    *why = "has a Lambda that is not this sweep's";
    return -1;
  }
  if (v[2] != 0 && v[2] != 1) {
    *why = "has a converged field that is not 0 or 1";
    return -1;
  }
  /* before the cast to size_t: out of range it is undefined behaviour */
  if (!(v[3] >= 0 && v[3] <= (double)CLI_N_MAX && v[3] == floor(v[3]))) {
    *why = "has an n that is not a grid size";
    return -1;
  }
  memset(r, 0, sizeof *r);
  r->Lambda = want_Lambda;
  r->converged = (int)v[2];
  r->n = (size_t)v[3];
  for (size_t j = 0; j < sizeof q / sizeof q[0]; j++) {
    q[j]->value = v[4 + 2 * j];
    q[j]->error = v[5 + 2 * j];
  }
  r->wall_s = v[20];
  r->x_rupture.value = r->cavitated_length.value = NAN; /* as ehl_compute */
  if (ncol == SWEEP_COLUMNS_CAVITATING) {
    r->x_rupture.value = v[21];
    r->x_rupture.error = v[22];
    r->cavitated_length.value = v[23];
    r->cavitated_length.error = v[24];
  }
  if (r->converged && !(r->A.value > 0 && r->B.value > 0 &&
                        isfinite(r->c.value) && isfinite(r->E.value))) {
    *why = "is marked converged but holds unusable values";
    return -1;
  }
  return 0;
}


/* Read and check a sweep file; 0, or -1 after one line on stderr naming
 * option and path.  The file is never changed. */
int read_sweep(const char *path, const char *option, sweep_file *sf)
{
  FILE *f = fopen(path, "r");
  char *line = NULL;
  size_t cap = 0, lineno = 0;
  ssize_t len;
  int rc = -1;
  memset(sf, 0, sizeof *sf);
  if (!f) {
    cli_error("%s: cannot open '%s': %s", option, path, strerror(errno));
    return -1;
  }
  while ((len = getline(&line, &cap, f)) >= 0) {
    const char *why = NULL;
    lineno++;
    if (len == 0 || line[len - 1] != '\n') {
      cli_error("%s: '%s' line %zu is truncated (no end of line): an "
                "interrupted write; refusing it (the file is left as it "
                "is)", option, path, lineno);
      goto done;
    }
    line[len - 1] = '\0';
    if (lineno == 1) {
      int version;
      char extra;
      if (sscanf(line, "# ehl-spectral sweep v%d%c", &version, &extra) != 1) {
        cli_error("%s: '%s' is not an ehl-spectral sweep file (line 1)",
                  option, path);
        goto done;
      }
      if (version != SWEEP_VERSION) {
        cli_error("%s: '%s' is a sweep file of format version %d; this "
                  "program reads version %d", option, path, version,
                  SWEEP_VERSION);
        goto done;
      }
    } else if (lineno == 2) {
      char check[512];
      int used = -1, tail = -1;
      if (sscanf(line, "# substrate=%127s lo=%lf hi=%lf points=%zu n=%zu "
                 "tol=%lf method=%15s%n", sf->substrate, &sf->lo, &sf->hi,
                 &sf->points, &sf->n, &sf->tol, sf->method, &used) != 7 ||
          used < 0 || !(sf->lo > 0) || !(sf->hi > sf->lo) ||
          sf->points < 2 || sf->points > 100000) {
        cli_error("%s: '%s' line 2 does not hold the sweep parameters",
                  option, path);
        goto done;
      }
      if (line[used] != '\0') { /* a cavitating sweep's outlet */
        if (sscanf(line + used, " cavitation=reynolds cavity_pressure=%lf%n",
                   &sf->cavity_pressure, &tail) != 1 || tail < 0 ||
            !(sf->cavity_pressure >= 0 &&
              sf->cavity_pressure <= EHL_CAVITY_PRESSURE_MAX)) {
          cli_error("%s: '%s' line 2 does not hold the sweep parameters "
                    "(after method=: not a cavitation)", option, path);
          goto done;
        }
        sf->cavitation = EHL_CAVITATION_REYNOLDS;
      }
      sweep_params_line(check, sizeof check, sf->substrate, sf->lo, sf->hi,
                        sf->points, sf->n, sf->tol, sf->method,
                        sf->cavitation, sf->cavity_pressure);
      if (strcmp(check, line) != 0) {
        cli_error("%s: '%s' line 2 is corrupted", option, path);
        goto done;
      }
      sf->row = calloc(sf->points, sizeof *sf->row);
      if (!sf->row) {
        cli_error("%s: out of memory", option);
        goto done;
      }
    } else if (lineno == 3) {
      if (strcmp(line, sweep_columns_of(sf->cavitation)) != 0) {
        cli_error("%s: '%s' line 3 is not the column header of format "
                  "version %d%s", option, path, SWEEP_VERSION,
                  sf->cavitation ? " with cavitation" : "");
        goto done;
      }
    } else {
      if (sf->rows >= sf->points) {
        cli_error("%s: '%s' has more rows than its %zu points", option, path,
                  sf->points);
        goto done;
      }
      if (parse_row(line, sf->rows,
                    sweep_Lambda(sf->lo, sf->hi, sf->points, sf->rows),
                    sf->cavitation ? SWEEP_COLUMNS_CAVITATING
                                   : SWEEP_COLUMNS,
                    &sf->row[sf->rows], &why) != 0) {
        cli_error("%s: '%s' line %zu %s; refusing it (the file is left as "
                  "it is)", option, path, lineno, why);
        goto done;
      }
      sf->row[sf->rows].substrate =
          strcmp(sf->substrate, "thin") == 0 ? EHL_THIN : EHL_THICK;
      sf->rows++;
    }
  }
  if (ferror(f)) {
    cli_error("%s: cannot read '%s': %s", option, path, strerror(errno));
    goto done;
  }
  if (lineno < 3) {
    cli_error("%s: '%s' is truncated before its column header", option,
              path);
    goto done;
  }
  rc = 0;
done:
  free(line);
  fclose(f);
  if (rc) {
    free(sf->row);
    sf->row = NULL;
  }
  return rc;
}

/* --------------------------------------------------------- sweep run */

