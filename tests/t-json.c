/* t-json.c -- every JSON mode of ehl-spectral prints valid JSON (RFC 8259),
 * also when the strings it echoes hold quotes, backslashes and control
 * characters: an --output path is written back into the --sweep summary,
 * and a failed solve's message into "message".
 *
 * The parser below is strict (no trailing commas, no NaN, no raw control
 * characters in strings, exactly one value) and decodes strings, so that
 * the echoed path can be compared with the one given. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "tap.h"

typedef struct {
  const char *p, *end;
  const char *error;
  /* the string value of the first member named want_key, decoded */
  const char *want_key;
  char found[512];
  int have_found;
  int depth;
} parser;

static void skip_ws(parser *ps)
{
  while (ps->p < ps->end &&
         (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\n' || *ps->p == '\r'))
    ps->p++;
}

static int fail(parser *ps, const char *why)
{
  if (!ps->error)
    ps->error = why;
  return 0;
}

static int hex4(const char *s, unsigned *v)
{
  *v = 0;
  for (int i = 0; i < 4; i++) {
    char c = s[i];
    *v <<= 4;
    if (c >= '0' && c <= '9')
      *v |= (unsigned)(c - '0');
    else if (c >= 'a' && c <= 'f')
      *v |= (unsigned)(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F')
      *v |= (unsigned)(c - 'A' + 10);
    else
      return 0;
  }
  return 1;
}

/* A string into out (UTF-8, NUL-terminated, truncated to size). */
static int parse_string(parser *ps, char *out, size_t size)
{
  size_t k = 0;
  if (ps->p >= ps->end || *ps->p != '"')
    return fail(ps, "expected a string");
  ps->p++;
  while (ps->p < ps->end && *ps->p != '"') {
    unsigned char c = (unsigned char)*ps->p++;
    unsigned cp;
    if (c < 0x20)
      return fail(ps, "raw control character in a string");
    if (c != '\\') {
      if (k + 1 < size)
        out[k++] = (char)c;
      continue;
    }
    if (ps->p >= ps->end)
      return fail(ps, "unterminated escape");
    c = (unsigned char)*ps->p++;
    switch (c) {
    case '"': cp = '"'; break;
    case '\\': cp = '\\'; break;
    case '/': cp = '/'; break;
    case 'b': cp = '\b'; break;
    case 'f': cp = '\f'; break;
    case 'n': cp = '\n'; break;
    case 'r': cp = '\r'; break;
    case 't': cp = '\t'; break;
    case 'u':
      if (ps->end - ps->p < 4 || !hex4(ps->p, &cp))
        return fail(ps, "bad \\u escape");
      ps->p += 4;
      break;
    default:
      return fail(ps, "unknown escape");
    }
    if (cp < 0x80) {
      if (k + 1 < size)
        out[k++] = (char)cp;
    } else if (k + 4 < size) { /* U+FFFD or another BMP point: 2 or 3 bytes */
      if (cp < 0x800) {
        out[k++] = (char)(0xc0 | cp >> 6);
      } else {
        out[k++] = (char)(0xe0 | cp >> 12);
        out[k++] = (char)(0x80 | (cp >> 6 & 0x3f));
      }
      out[k++] = (char)(0x80 | (cp & 0x3f));
    }
  }
  if (ps->p >= ps->end)
    return fail(ps, "unterminated string");
  ps->p++;
  out[k] = '\0';
  return 1;
}

static int parse_number(parser *ps)
{
  const char *s = ps->p;
  if (s < ps->end && *s == '-')
    s++;
  if (s >= ps->end || !(*s >= '0' && *s <= '9'))
    return fail(ps, "bad number");
  if (*s == '0')
    s++;
  else
    while (s < ps->end && *s >= '0' && *s <= '9')
      s++;
  if (s < ps->end && *s == '.') {
    s++;
    if (s >= ps->end || !(*s >= '0' && *s <= '9'))
      return fail(ps, "bad fraction");
    while (s < ps->end && *s >= '0' && *s <= '9')
      s++;
  }
  if (s < ps->end && (*s == 'e' || *s == 'E')) {
    s++;
    if (s < ps->end && (*s == '+' || *s == '-'))
      s++;
    if (s >= ps->end || !(*s >= '0' && *s <= '9'))
      return fail(ps, "bad exponent");
    while (s < ps->end && *s >= '0' && *s <= '9')
      s++;
  }
  ps->p = s;
  return 1;
}

static int literal(parser *ps, const char *word)
{
  size_t n = strlen(word);
  if ((size_t)(ps->end - ps->p) < n || memcmp(ps->p, word, n) != 0)
    return fail(ps, "unexpected character");
  ps->p += n;
  return 1;
}

static int parse_value(parser *ps);

static int parse_object(parser *ps)
{
  char key[512], val[512];
  ps->p++;
  skip_ws(ps);
  if (ps->p < ps->end && *ps->p == '}') {
    ps->p++;
    return 1;
  }
  for (;;) {
    skip_ws(ps);
    if (!parse_string(ps, key, sizeof key))
      return 0;
    skip_ws(ps);
    if (ps->p >= ps->end || *ps->p != ':')
      return fail(ps, "expected ':'");
    ps->p++;
    skip_ws(ps);
    if (ps->want_key && !ps->have_found && strcmp(key, ps->want_key) == 0 &&
        ps->p < ps->end && *ps->p == '"') {
      if (!parse_string(ps, val, sizeof val))
        return 0;
      snprintf(ps->found, sizeof ps->found, "%s", val);
      ps->have_found = 1;
    } else if (!parse_value(ps)) {
      return 0;
    }
    skip_ws(ps);
    if (ps->p < ps->end && *ps->p == ',') {
      ps->p++;
      continue;
    }
    if (ps->p < ps->end && *ps->p == '}') {
      ps->p++;
      return 1;
    }
    return fail(ps, "expected ',' or '}'");
  }
}

static int parse_array(parser *ps)
{
  ps->p++;
  skip_ws(ps);
  if (ps->p < ps->end && *ps->p == ']') {
    ps->p++;
    return 1;
  }
  for (;;) {
    skip_ws(ps);
    if (!parse_value(ps))
      return 0;
    skip_ws(ps);
    if (ps->p < ps->end && *ps->p == ',') {
      ps->p++;
      continue;
    }
    if (ps->p < ps->end && *ps->p == ']') {
      ps->p++;
      return 1;
    }
    return fail(ps, "expected ',' or ']'");
  }
}

static int parse_value(parser *ps)
{
  char scratch[512];
  int rc;
  skip_ws(ps);
  if (ps->p >= ps->end)
    return fail(ps, "unexpected end");
  if (++ps->depth > 64)
    return fail(ps, "nested too deeply");
  switch (*ps->p) {
  case '{': rc = parse_object(ps); break;
  case '[': rc = parse_array(ps); break;
  case '"': rc = parse_string(ps, scratch, sizeof scratch); break;
  case 't': rc = literal(ps, "true"); break;
  case 'f': rc = literal(ps, "false"); break;
  case 'n': rc = literal(ps, "null"); break;
  default: rc = parse_number(ps);
  }
  ps->depth--;
  return rc;
}

/* Parse the whole of file path as one JSON value; key's string value (if
 * key is not NULL and present) into found. */
static const char *check_file(const char *path, const char *key, char *found,
                              size_t size)
{
  static char buf[1 << 20];
  FILE *f = fopen(path, "rb");
  size_t n;
  parser ps = {0};
  if (!f)
    return "cannot open the output";
  n = fread(buf, 1, sizeof buf, f);
  fclose(f);
  if (n == 0)
    return "empty output";
  ps.p = buf;
  ps.end = buf + n;
  ps.want_key = key;
  if (!parse_value(&ps))
    return ps.error;
  skip_ws(&ps);
  if (ps.p != ps.end)
    return "text after the JSON value";
  if (key && !ps.have_found)
    return "key not found";
  if (found)
    snprintf(found, size, "%s", ps.found);
  return NULL;
}

/* Run the program with args (a shell fragment) into dir/out; returns the
 * exit status. */
static int run(const char *prog, const char *dir, const char *args)
{
  char cmd[4096];
  int st;
  snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s > out 2> err", dir, prog,
           args);
  st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void check_mode(const char *prog, const char *dir, const char *what,
                       const char *args, int want_status, const char *key,
                       const char *want_value)
{
  char out[512], found[512] = "";
  const char *err;
  int rc = run(prog, dir, args);
  snprintf(out, sizeof out, "%s/out", dir);
  err = check_file(out, key, found, sizeof found);
  ok(rc == want_status && !err &&
         (!want_value || strcmp(found, want_value) == 0),
     "%s: exit %d (want %d), %s%s%s%s", what, rc, want_status,
     err ? err : "valid JSON", want_value ? ", its \"" : "",
     want_value ? key : "",
     want_value ? (strcmp(found, want_value) == 0 ? "\" decodes to what was given"
                                                  : "\" differs from what was given")
                : "");
}

/* The parser itself: it must refuse what is not JSON, or the checks above
 * could not fail. */
static void parser_self_test(const char *dir)
{
  static const struct {
    const char *text;
    int valid;
  } cases[] = {
      {"{\"a\": [1, -2.5e-3, true, null], \"b\": \"x\\\"y\\\\z\\u0009\"}", 1},
      {"{\"a\": nan}", 0},
      {"{\"a\": 1,}", 0},
      {"{\"a\": \"tab\there\"}", 0},
      {"{\"a\": \"back\\slash\"}", 0},
      {"{\"a\": 1} {}", 0},
      {"[01]", 0},
  };
  char path[512];
  int right = 0, total = (int)(sizeof cases / sizeof cases[0]);
  snprintf(path, sizeof path, "%s/self", dir);
  for (int i = 0; i < total; i++) {
    FILE *f = fopen(path, "wb");
    if (!f)
      break;
    fputs(cases[i].text, f);
    fclose(f);
    right += (check_file(path, NULL, NULL, 0) == NULL) == cases[i].valid;
  }
  ok(right == total, "the strict parser: %d of %d valid and invalid texts "
     "judged right", right, total);
}

int main(void)
{
  const char *prog = getenv("EHL_SPECTRAL");
  const char *dir = "tests/json.tmp";
  /* a path with a quote, a backslash, a tab, a newline and a byte 0x01 */
  const char *weird = "a\"b\\c\td\ne\001f.csv";
  char args[2048], shell_weird[256];
  if (!prog) {
    printf("1..0 # SKIP EHL_SPECTRAL not set (run through make check)\n");
    return 0;
  }
  mkdir("tests", 0777);
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    printf("Bail out! cannot create %s\n", dir);
    return 1;
  }
  /* the weird name as a $'...' word of bash, or as printf's output in sh */
  snprintf(shell_weird, sizeof shell_weird,
           "\"$(printf 'a\"b\\\\c\\td\\ne\\001f.csv')\"");
  parser_self_test(dir);

  check_mode(prog, dir, "--lambda 1 --n 512 --format json",
             "--lambda 1 --n 512 --format json", 0, "message", NULL);
  check_mode(prog, dir, "a failed solve and its message (--lambda 1e-8 --n 64)",
             "--lambda 1e-8 --n 64 --format json", 3, "message", NULL);
  snprintf(args, sizeof args,
           "--sweep 0.5:8:6 --n 1024 --substrate thin --output %s --format "
           "json --threads 1",
           shell_weird);
  check_mode(prog, dir, "--sweep with a path of quote, backslash, tab, "
             "newline and 0x01", args, 0, "sweep", weird);
  snprintf(args, sizeof args, "--torque-curves 0,+-0.05 --table %s --format "
           "json", shell_weird);
  check_mode(prog, dir, "--torque-curves on that table", args, 0, NULL,
             NULL);
  check_mode(prog, dir, "--constants, thin",
             "--constants --substrate thin --format json", 0, "method", NULL);
  snprintf(args, sizeof args,
           "--convergence --lambda 1 --levels 3 --n 128 --output %s "
           "--format json",
           shell_weird);
  check_mode(prog, dir, "--convergence", args, 0, "study", "convergence");
  snprintf(args, sizeof args,
           "--layer-family 0.1 --lambda-range 0.1:1:3 --poisson 0.3 --tol "
           "1e-3 --output %s --format json",
           shell_weird);
  check_mode(prog, dir, "--layer-family (a thin layer, its Winkler limit)",
             args, 0, NULL, NULL);
  check_mode(prog, dir, "--lambda 0.1, layer",
             "--lambda 0.1 --substrate layer --thickness 0.5 --poisson 0.3 "
             "--n 512 --format json", 0, "base", "bonded");
  check_mode(prog, dir, "--boundary-layer, thin",
             "--boundary-layer --substrate thin --lambda-range 1e-2:1e-1:3 "
             "--format json", 0, "study", "boundary-layer");
  check_mode(prog, dir, "--sliding, thin",
             "--sliding 2 --torque 0.05 --substrate thin --n 1024 "
             "--format json", 0, "substrate", "thin");
  check_mode(prog, dir, "--sliding, SI units, thin",
             "--radius 0.01 --load 100 --shear-modulus 1e5 --poisson 0.3 "
             "--viscosity 1 --speed 0.01 --substrate thin --thickness 1e-4 "
             "--n 1024 --format json", 0, "substrate", "thin");
  check_mode(prog, dir, "--sliding, thin, Reynolds outlet",
             "--sliding 2 --torque 0.05 --substrate thin --n 1024 "
             "--cavitation reynolds --lambda-range 0.3:30:6 --format json", 0,
             "cavitation", "reynolds");
  check_mode(prog, dir, "--sliding, SI units, thin, Reynolds outlet",
             "--radius 0.01 --load 100 --shear-modulus 1e5 --poisson 0.3 "
             "--viscosity 1 --speed 0.01 --substrate thin --thickness 1e-4 "
             "--n 1024 --cavitation reynolds --cavity-pressure-si 1000 "
             "--format json", 0, "cavitation", "reynolds");
  return tap_done();
}
