/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: what the subcommands write (cli.h). A regular file is
 * replaced whole through a temporary file beside it; anything else the
 * name leads to (a FIFO, a terminal, a character device, a process
 * substitution, /dev/stdout) is written into as it is, never replaced. */
#include <errno.h>
#include <fcntl.h>
#include <glib/gstdio.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

static gboolean stdout_failure_said;

static const char *hint_for(int e) {
  switch (e) {
  case ENOSPC:
  case EDQUOT: return ": free some space or write elsewhere";
  case EACCES:
  case EPERM:
  case EROFS: return " (check the permissions of the file and its folder)";
  case ENOENT:
  case ENOTDIR: return " (check the name and the folder)";
  case EISDIR: return ": give a file";
  default: return "";
  }
}

static gboolean write_all(int fd, const char *data, gsize len, int *err) {
  while (len > 0) {
    ssize_t n = write(fd, data, len);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0) {
      *err = n < 0 ? errno : EIO;
      return FALSE;
    }
    data += n;
    len -= (gsize)n;
  }
  return TRUE;
}

/* Into what the name already is (a device, a FIFO, a pipe), as it is. */
static int write_in_place(const char *path, const char *data, gsize len) {
  int fd = g_open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC, 0);
  if (fd < 0)
    return errno;
  int err = 0;
  if (!write_all(fd, data, len, &err)) {
    close(fd);
    return err;
  }
  return close(fd) != 0 && errno != EINTR ? errno : 0;
}

/* A new file beside target, renamed over it once whole: a reader sees the
 * old file or the new one, never a part (synced first when there was an
 * old one to lose). A replaced file keeps its mode. */
static int write_replacing(const char *target, const char *data, gsize len, mode_t mode,
                           gboolean replacing) {
  g_autofree char *dir = g_path_get_dirname(target);
  g_autofree char *base = g_path_get_basename(target);
  g_autofree char *name = g_strdup_printf(".%s.XXXXXX", base);
  g_autofree char *tmp = g_build_filename(dir, name, NULL);
  int fd = g_mkstemp_full(tmp, O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0)
    return errno;
  if (fchmod(fd, mode) != 0) {
    /* not fatal: the data are what matters */
  }
  int err = 0;
  if (!write_all(fd, data, len, &err) || (replacing && fsync(fd) != 0 && (err = errno))) {
    close(fd);
    g_unlink(tmp);
    return err;
  }
  if (close(fd) != 0 || g_rename(tmp, target) != 0) {
    err = errno;
    g_unlink(tmp);
    return err;
  }
  return 0;
}

gboolean rs_cli_names_stdout(const char *path) {
  if (!strcmp(path, "-"))
    return TRUE;
  GStatBuf a, b;
  return g_stat(path, &a) == 0 && fstat(STDOUT_FILENO, &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

gboolean rs_cli_write_file(const char *path, const char *data, gsize len) {
  if (!data)
    data = "";
  if (rs_cli_names_stdout(path)) {
    /* through our own stream, so what else is printed stays in order */
    if (fwrite(data, 1, len, stdout) != len || fflush(stdout) != 0) {
      rs_cli_stdout_failed(errno);
      return FALSE;
    }
    return TRUE;
  }
  /* a symbolic link stays one: its target is what is written (so a temporary
   * file goes beside the file /dev/stderr or /dev/fd/N leads to, never in /dev) */
  char *resolved = realpath(path, NULL);
  g_autofree char *target = g_strdup(resolved ? resolved : path);
  free(resolved);
  GStatBuf st;
  gboolean exists = g_stat(target, &st) == 0;
  int err;
  gboolean in_place = FALSE;
  if (exists && S_ISDIR(st.st_mode)) {
    err = EISDIR;
  } else if (exists && !S_ISREG(st.st_mode)) {
    /* a device, a FIFO, a pipe behind /dev/fd/N */
    in_place = TRUE;
    err = write_in_place(path, data, len);
  } else {
    g_autofree char *dir = g_path_get_dirname(target);
    if (!g_file_test(dir, G_FILE_TEST_IS_DIR)) {
      rs_cli_error("cannot write %s: there is no folder %s (create it first)", path, dir);
      return FALSE;
    }
    mode_t umask_now = umask(0);
    umask(umask_now);
    err =
        write_replacing(target, data, len, exists ? st.st_mode & 07777 : 0666 & ~umask_now, exists);
  }
  if (!err)
    return TRUE;
  rs_cli_error("cannot write %s: %s%s%s", path, g_strerror(err),
               in_place || err == EISDIR ? "" : " (nothing was changed there)", hint_for(err));
  return FALSE;
}

void rs_cli_stdout_failed(int err) {
  if (stdout_failure_said)
    return;
  stdout_failure_said = TRUE;
  if (err && err != EIO)
    rs_cli_error("could not write the standard output: %s%s", g_strerror(err), hint_for(err));
  else
    rs_cli_error("could not write all of the standard output (is its disk full?)");
}

void rs_cli_stdout_said(void) { stdout_failure_said = TRUE; }

gboolean rs_cli_stdout_finish(void) {
  errno = 0;
  gboolean ok = fflush(stdout) == 0 && !ferror(stdout);
  int err = errno;
  if (fclose(stdout) != 0 && ok) {
    ok = FALSE;
    err = errno;
  }
  if (!ok)
    rs_cli_stdout_failed(err);
  return ok;
}

void rs_cli_print_json(rs_strbuf *b) {
  fputs(rs_strbuf_str(b), stdout);
  if (b->len == 0 || b->data[b->len - 1] != '\n')
    fputc('\n', stdout);
  rs_strbuf_free(b);
}
