/* replay.c -- run a libFuzzer target (fuzz-NAME.c) without libFuzzer
 * (make check): every file of tests/fuzz/corpus-NAME (the seeds and what
 * fuzzing added) and of tests/fuzz/crashes-NAME (inputs that once crashed:
 * regression tests) is fed to LLVMFuzzerTestOneInput.  A crash or an
 * invariant violation aborts, which the TAP driver reports as an error.
 * Built once per target with REPLAY_NAME ("cli", "sweep") and REPLAY_ENTRY
 * (the function under test) defined.  Directories: arguments, or
 * $top_srcdir/tests/fuzz/corpus-NAME and .../crashes-NAME.  TAP output,
 * one line per directory. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_file(const char *path)
{
  FILE *f = fopen(path, "rb");
  uint8_t *data;
  long len;
  if (!f)
    return -1;
  if (fseek(f, 0, SEEK_END) != 0 || (len = ftell(f)) < 0 ||
      fseek(f, 0, SEEK_SET) != 0) {
    fclose(f);
    return -1;
  }
  data = malloc((size_t)len + 1);
  if (!data || fread(data, 1, (size_t)len, f) != (size_t)len) {
    free(data);
    fclose(f);
    return -1;
  }
  fclose(f);
  LLVMFuzzerTestOneInput(data, (size_t)len);
  free(data);
  return 0;
}

static int count = 0, failed = 0;

static void replay_dir(const char *dir, int must_exist)
{
  DIR *d = opendir(dir);
  struct dirent *e;
  int files = 0, unreadable = 0;
  if (!d) {
    count++;
    if (must_exist)
      failed++;
    printf("%s %d - %s: %s\n", must_exist ? "not ok" : "ok", count, dir,
           must_exist ? "cannot open" : "# SKIP absent");
    return;
  }
  while ((e = readdir(d)) != NULL) {
    char path[4096];
    if (e->d_name[0] == '.')
      continue; /* ., .., and hidden files */
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (replay_file(path) != 0)
      unreadable++;
    else
      files++;
  }
  closedir(d);
  count++;
  if (unreadable || (must_exist && files == 0))
    failed++;
  printf("%s %d - %s: %d inputs replayed through " REPLAY_ENTRY ", no "
         "crash, no "
         "invariant broken (%d unreadable)\n",
         unreadable || (must_exist && files == 0) ? "not ok" : "ok", count,
         dir, files, unreadable);
}

int main(int argc, char **argv)
{
  if (argc > 1) {
    for (int i = 1; i < argc; i++)
      replay_dir(argv[i], 1);
  } else {
    const char *top = getenv("top_srcdir");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/tests/fuzz/corpus-" REPLAY_NAME,
             top ? top : ".");
    replay_dir(dir, 1);
    snprintf(dir, sizeof dir, "%s/tests/fuzz/crashes-" REPLAY_NAME,
             top ? top : ".");
    replay_dir(dir, 0);
  }
  printf("1..%d\n", count);
  return failed ? 1 : 0;
}
