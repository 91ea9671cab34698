/* bench_table.c -- see bench_table.h. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "bench_table.h"

static void emit(bench_table *t, char cells[][TABLE_CELL])
{
  for (int i = 0; i < t->ncol; i++)
    printf("%s%*s", i ? " " : "", i ? 12 : 10, cells[i]);
  printf("\n");
  if (t->csv) {
    for (int i = 0; i < t->ncol; i++)
      fprintf(t->csv, "%s%s", i ? "," : "", cells[i]);
    fprintf(t->csv, "\n");
  }
  if (t->md) {
    for (int i = 0; i < t->ncol; i++)
      fprintf(t->md, "| %s ", cells[i]);
    fprintf(t->md, "|\n");
  }
}

void table_begin(bench_table *t, const char *dir, const char *name, FILE *md,
                 int ncol, const char *const *cols)
{
  char path[1024], head[TABLE_MAX_COLS][TABLE_CELL];
  memset(t, 0, sizeof *t);
  t->ncol = ncol < TABLE_MAX_COLS ? ncol : TABLE_MAX_COLS;
  t->md = md;
  if (dir) {
    snprintf(path, sizeof path, "%s/%s.csv", dir, name);
    t->csv = fopen(path, "w");
    if (!t->csv)
      fprintf(stderr, "ehl-bench: cannot write %s\n", path);
  }
  for (int i = 0; i < t->ncol; i++)
    snprintf(head[i], TABLE_CELL, "%s", cols[i]);
  emit(t, head);
  if (md) {
    for (int i = 0; i < t->ncol; i++)
      fprintf(md, "|---");
    fprintf(md, "|\n");
  }
}

void table_cell(bench_table *t, const char *fmt, ...)
{
  va_list ap;
  if (t->filled >= t->ncol)
    return;
  va_start(ap, fmt);
  vsnprintf(t->cell[t->filled++], TABLE_CELL, fmt, ap);
  va_end(ap);
}

void table_end_row(bench_table *t)
{
  while (t->filled < t->ncol)
    snprintf(t->cell[t->filled++], TABLE_CELL, "-");
  emit(t, t->cell);
  t->filled = 0;
}

void table_close(bench_table *t)
{
  if (t->csv)
    fclose(t->csv);
  t->csv = NULL;
  if (t->md)
    fprintf(t->md, "\n");
  printf("\n");
}
