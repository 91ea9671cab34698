/* parallel.c -- the library's one parallel map (ehl_parallel_map).
 *
 * Worker threads take the next index from a shared counter (the indices
 * differ in cost, a sweep's by 100x: a static split would leave cores
 * idle) and mark it done; the calling thread either works too, or, given a
 * commit, hands the indices over in order as they complete (a sweep writes
 * its rows so: whole, in order, whatever the number of threads).  The
 * workers block every signal, so that a signal reaches the calling thread
 * and never interrupts a body.  Used by sweep.c (segments), graded.c (rows
 * of the kernel matrix) and the command line's sweep (one ehl_compute per
 * point). */
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include "ehl.h"

/* threads beyond this are not started (a map over the machine's cores) */
#define MAP_THREADS_MAX 64

typedef struct {
  size_t count, next;
  int stop;
  unsigned char *done; /* with a commit: index i has run */
  void (*body)(size_t i, void *data);
  void *data;
  pthread_mutex_t lock;
  pthread_cond_t finished;
} map_state;

static int take(map_state *m, size_t *i)
{
  int more;
  pthread_mutex_lock(&m->lock);
  more = !m->stop && m->next < m->count;
  if (more)
    *i = m->next++;
  pthread_mutex_unlock(&m->lock);
  return more;
}

static void *worker(void *arg)
{
  map_state *m = arg;
  size_t i;
  while (take(m, &i)) {
    m->body(i, m->data);
    if (m->done) {
      pthread_mutex_lock(&m->lock);
      m->done[i] = 1;
      pthread_cond_broadcast(&m->finished);
      pthread_mutex_unlock(&m->lock);
    }
  }
  return NULL;
}

/* commit the indices in order, each once its body has run; stops at the
 * first nonzero commit, which it returns */
static int commit_in_order(map_state *m, int (*commit)(size_t, void *))
{
  for (size_t i = 0; i < m->count; i++) {
    int rc;
    pthread_mutex_lock(&m->lock);
    while (!m->done[i])
      pthread_cond_wait(&m->finished, &m->lock);
    pthread_mutex_unlock(&m->lock);
    if ((rc = commit(i, m->data)) != 0) {
      pthread_mutex_lock(&m->lock);
      m->stop = 1; /* the workers finish what they hold, take no more */
      pthread_mutex_unlock(&m->lock);
      return rc;
    }
  }
  return 0;
}

/* no thread could be started: everything on the calling thread, in order */
static int serial(size_t count, void (*body)(size_t, void *),
                  int (*commit)(size_t, void *), void *data)
{
  for (size_t i = 0; i < count; i++) {
    int rc;
    body(i, data);
    if (commit && (rc = commit(i, data)) != 0)
      return rc;
  }
  return 0;
}

int ehl_parallel_map(size_t count, int threads,
                     void (*body)(size_t i, void *data),
                     int (*commit)(size_t i, void *data), void *data)
{
  map_state m = {count, 0, 0, NULL, body, data, PTHREAD_MUTEX_INITIALIZER,
                 PTHREAD_COND_INITIALIZER};
  pthread_t tid[MAP_THREADS_MAX];
  sigset_t all, old;
  size_t workers, started = 0;
  int rc = 0;
  if (!body)
    return EHL_EINVAL;
  if (count == 0)
    return 0;
  if (threads <= 0) {
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    threads = cores > 0 ? (int)(cores < MAP_THREADS_MAX ? cores
                                                        : MAP_THREADS_MAX)
                        : 1;
  }
  /* with a commit the calling thread commits; else it is a worker too */
  workers = (size_t)(threads < MAP_THREADS_MAX ? threads : MAP_THREADS_MAX);
  if (!commit)
    workers--;
  if (workers > count)
    workers = commit ? count : count - 1;
  if (workers == 0)
    return serial(count, body, commit, data);
  if (commit && !(m.done = calloc(count, 1)))
    return serial(count, body, commit, data);
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &old); /* the workers inherit it */
  while (started < workers &&
         pthread_create(&tid[started], NULL, worker, &m) == 0)
    started++;
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  if (commit && started == 0) {
    free(m.done);
    return serial(count, body, commit, data);
  }
  if (commit)
    rc = commit_in_order(&m, commit);
  else
    worker(&m);
  for (size_t k = 0; k < started; k++)
    pthread_join(tid[k], NULL);
  free(m.done);
  pthread_mutex_destroy(&m.lock);
  pthread_cond_destroy(&m.finished);
  return rc;
}
