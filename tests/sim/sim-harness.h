/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Running rig-sim from a test: start it with arguments, talk to its pty
 * like a serial program would, stop it by its pid.
 */
#ifndef SIM_HARNESS_H
#define SIM_HARNESS_H

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <stdint.h>
#include <unistd.h>

extern char **environ;

typedef struct {
  pid_t pid;
  int fd;
  char link[320];
  char dir[128];
  char rx[4096];
  size_t nrx;
} sim_proc;

static inline double harness_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* A private directory for the run's files. */
static inline int harness_tmpdir(sim_proc *p, const char *tag) {
  snprintf(p->dir, sizeof p->dir, "/tmp/rigsim-%s-XXXXXX", tag);
  if (!mkdtemp(p->dir)) {
    perror("mkdtemp");
    return -1;
  }
  snprintf(p->link, sizeof p->link, "%s/rig0", p->dir);
  return 0;
}

/* argv: NULL-terminated, argv[0] the rig-sim path. */
static inline int harness_spawn(sim_proc *p, char *const argv[]) {
  p->fd = -1;
  p->nrx = 0;
  int r = posix_spawn(&p->pid, argv[0], NULL, NULL, argv, environ);
  if (r) {
    fprintf(stderr, "cannot start %s: %s\n", argv[0], strerror(r));
    return -1;
  }
  return 0;
}

static inline int harness_wait_path(const char *path, int present, double timeout) {
  double end = harness_now() + timeout;
  struct stat st;
  while (harness_now() < end) {
    if ((lstat(path, &st) == 0) == present)
      return 0;
    usleep(10000);
  }
  return -1;
}

/* Opens the link as a serial program does. */
static inline int harness_open(sim_proc *p, double timeout) {
  if (harness_wait_path(p->link, 1, timeout))
    return -1;
  p->fd = open(p->link, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (p->fd < 0)
    return -1;
  struct termios tio;
  tcgetattr(p->fd, &tio);
  cfmakeraw(&tio);
  tcsetattr(p->fd, TCSANOW, &tio);
  p->nrx = 0;
  return 0;
}

/* Reads what is available, waiting up to ms for something. */
static inline long harness_read(sim_proc *p, uint8_t *buf, size_t cap, int ms) {
  struct pollfd pf = {.fd = p->fd, .events = POLLIN};
  if (poll(&pf, 1, ms) <= 0)
    return 0;
  ssize_t n = read(p->fd, buf, cap);
  return n < 0 ? 0 : (long)n;
}

/* The next text line (without its newline) within timeout s; NULL if none. */
static inline const char *harness_line(sim_proc *p, double timeout) {
  static char line[1024];
  double end = harness_now() + timeout;
  for (;;) {
    char *nl = memchr(p->rx, '\n', p->nrx);
    if (nl) {
      size_t n = (size_t)(nl - p->rx);
      if (n >= sizeof line)
        n = sizeof line - 1;
      memcpy(line, p->rx, n);
      line[n] = 0;
      size_t used = (size_t)(nl - p->rx) + 1;
      memmove(p->rx, p->rx + used, p->nrx - used);
      p->nrx -= used;
      return line;
    }
    double left = end - harness_now();
    if (left <= 0 || p->nrx >= sizeof p->rx)
      return NULL;
    long n =
        harness_read(p, (uint8_t *)p->rx + p->nrx, sizeof p->rx - p->nrx, (int)(left * 1000) + 1);
    if (n > 0)
      p->nrx += (size_t)n;
  }
}

static inline int harness_write(sim_proc *p, const void *b, size_t n) {
  const uint8_t *c = b;
  while (n) {
    ssize_t w = write(p->fd, c, n);
    if (w < 0) {
      if (errno == EAGAIN) {
        usleep(1000);
        continue;
      }
      return -1;
    }
    c += w;
    n -= (size_t)w;
  }
  return 0;
}

/* Sends a command line, returns the answer line (NULL on timeout). */
static inline const char *harness_cmd(sim_proc *p, const char *cmd, double timeout) {
  char b[256];
  snprintf(b, sizeof b, "%s\n", cmd);
  if (harness_write(p, b, strlen(b)))
    return NULL;
  return harness_line(p, timeout);
}

/* Stops rig-sim (SIGTERM to its pid) and returns its exit status. */
static inline int harness_stop(sim_proc *p) {
  if (p->fd >= 0)
    close(p->fd);
  p->fd = -1;
  if (p->pid <= 0)
    return -1;
  kill(p->pid, SIGTERM);
  int st = 0;
  waitpid(p->pid, &st, 0);
  p->pid = 0;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* Waits for rig-sim to finish by itself (a --duration run). */
static inline int harness_join(sim_proc *p, double timeout) {
  double end = harness_now() + timeout;
  int st = 0;
  while (harness_now() < end) {
    pid_t r = waitpid(p->pid, &st, WNOHANG);
    if (r == p->pid) {
      p->pid = 0;
      return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    usleep(10000);
  }
  harness_stop(p);
  return -1;
}

static inline void harness_cleanup(sim_proc *p) {
  if (p->pid > 0)
    harness_stop(p);
  char cmd[300];
  /* only our own mkdtemp directory */
  if (strncmp(p->dir, "/tmp/rigsim-", 12) == 0) {
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", p->dir);
    if (system(cmd) != 0)
      fprintf(stderr, "could not remove %s\n", p->dir);
  }
}

static inline int harness_have(const char *path) { return access(path, R_OK) == 0; }

/* meson defines the emulated board's tests only when it builds rig-sim and
 * the firmware they run, and passes their paths: one that is not there is
 * a failure (named), not a reason to skip. 0 when every path is there. */
static inline int harness_need_built(const char *const *paths, int n) {
  int missing = 0;
  for (int i = 0; i < n; i++)
    if (!harness_have(paths[i])) {
      fprintf(stderr, "FAIL: %s is not there, though meson built it for this test\n", paths[i]);
      missing++;
    }
  return missing;
}

#endif
