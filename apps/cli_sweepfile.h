/* cli_sweepfile.h -- the sweep file of ehl-spectral --sweep, read by
 * --resume, --table and the fuzzer (tests/fuzz/fuzz-sweep.c). */
#ifndef EHL_CLI_SWEEPFILE_H
#define EHL_CLI_SWEEPFILE_H

#include <stddef.h>
#include <stdio.h>

#include "ehl.h"

#define SWEEP_VERSION 1
#define SWEEP_COLUMNS 21
/** a cavitating sweep's: x_rupture, cavitated_length and their bars after
 * wall_s */
#define SWEEP_COLUMNS_CAVITATING 25
/** The column line of format SWEEP_VERSION */
extern const char *const sweep_columns;
/** The column line of a cavitating sweep (--cavitation reynolds) */
extern const char *const sweep_columns_cavitating;

typedef struct {
  char substrate[128], method[16];
  double lo, hi, tol;
  ehl_cavitation cavitation; /* line 2's outlet: NONE unless it says so */
  double cavity_pressure;    /* its P (0 without cavitation) */
  size_t points, n;
  size_t rows;           /* complete rows read */
  ehl_result *row;       /* points entries */
} sweep_file;

/** Lambda of row i of points log-spaced from lo to hi (hi exactly last) */
double sweep_Lambda(double lo, double hi, size_t points, size_t i);
/** The substrate's word in a sweep file (a layer with its D, nu, base) */
void sweep_substrate_tag(char *buf, size_t len, const ehl_problem *p);
/** The column line of a sweep with this outlet */
const char *sweep_columns_of(ehl_cavitation cavitation);
/** The "# substrate=... method=..." line of a sweep's parameters, with
 * " cavitation=reynolds cavity_pressure=P" after it for a cavitating one */
void sweep_params_line(char *buf, size_t len, const char *substrate,
                       double lo, double hi, size_t points, size_t n,
                       double tol, const char *method,
                       ehl_cavitation cavitation, double cavity_pressure);
/** Row i of the table, with its newline (and the cavity's columns with
 * cavitation) */
void sweep_write_row(FILE *f, size_t i, const ehl_result *r,
                     ehl_cavitation cavitation);
/** Read and check a sweep file; 0, or -1 after one line on stderr naming
 * option and path.  The file is never changed; on 0, sf->row is malloc'd
 * (sf->points entries, sf->rows of them read), else NULL. */
int read_sweep(const char *path, const char *option, sweep_file *sf);

#endif /* EHL_CLI_SWEEPFILE_H */
