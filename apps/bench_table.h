/* bench_table.h -- one table, three sinks: aligned text on stdout, a CSV
 * file and a markdown table, from the same cells (so the CSV, the report
 * and the terminal never disagree). */
#ifndef EHL_BENCH_TABLE_H
#define EHL_BENCH_TABLE_H

#include <stdio.h>

#define TABLE_MAX_COLS 20
#define TABLE_CELL 40

typedef struct {
  int ncol;
  FILE *csv; /* NULL: no CSV */
  FILE *md;  /* NULL: no markdown */
  char cell[TABLE_MAX_COLS][TABLE_CELL];
  int filled;
} bench_table;

/* Open DIR/NAME.csv if dir is not NULL; print the header everywhere. */
void table_begin(bench_table *t, const char *dir, const char *name, FILE *md,
                 int ncol, const char *const *cols);
/* Append one cell to the current row (printf format). */
void table_cell(bench_table *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Emit the current row. */
void table_end_row(bench_table *t);
/* Close the CSV; a blank line after the markdown table. */
void table_close(bench_table *t);

#endif /* EHL_BENCH_TABLE_H */
