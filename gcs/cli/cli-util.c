/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: what the subcommands share (cli.h): option parsing, reading
 * and writing whole files, printing JSON. */
#include <errno.h>
#include <fcntl.h>
#include <glib/gstdio.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

gboolean rs_cli_parse_options(int *argc, char ***argv, const char *params,
                              const GOptionEntry *entries, const char *description) {
  GOptionContext *ctx = g_option_context_new(params);
  if (entries)
    g_option_context_add_main_entries(ctx, entries, NULL);
  if (description)
    g_option_context_set_description(ctx, description);
  gboolean ok = rs_cli_parse(ctx, argc, argv);
  g_option_context_free(ctx);
  return ok;
}

gboolean rs_cli_no_arguments(int argc, char **argv) {
  if (argc <= 1)
    return TRUE;
  rs_cli_error("unexpected argument '%s' (see 'rigscope-cli %s --help')", argv[1], argv[0]);
  return FALSE;
}

/* The message for errno e about path, in the words of what to do. */
static void file_error(GError **error, const char *doing, const char *path, int e) {
  const char *hint = "";
  if (e == ENOENT)
    hint = " (check the name and the folder)";
  else if (e == EISDIR)
    hint = ": give a file";
  else if (e == EACCES || e == EPERM)
    hint = " (check the permissions of the file and its folder)";
  else if (e == ENOSPC)
    hint = ": free some space";
  g_set_error(error, G_FILE_ERROR, g_file_error_from_errno(e), "cannot %s %s: %s%s", doing, path,
              g_strerror(e), hint);
}

/* The most a text input read whole may hold: well beyond any rig's CSV or
 * JSON (2 M readings are some 50 MB), well short of what /dev/zero gives. */
#define TEXT_MAX ((gsize)128 << 20)

static void too_big(GError **error, const char *path) {
  g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_FAILED,
              "%s holds more than %" G_GSIZE_FORMAT " MiB, the most rigscope reads as a text "
              "input: is it the right file? (split a larger one)",
              strcmp(path, "-") ? path : "the standard input", TEXT_MAX >> 20);
}

/* Read fd to its end, at most TEXT_MAX bytes. */
static gboolean read_capped(int fd, const char *path, char **text, gsize *len, GError **error) {
  GString *s = g_string_new(NULL);
  char buf[65536];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0)
      g_string_append_len(s, buf, n);
    if (s->len > TEXT_MAX) {
      g_string_free(s, TRUE);
      too_big(error, path);
      return FALSE;
    }
  }
  if (n < 0) {
    int e = errno;
    g_string_free(s, TRUE);
    if (!strcmp(path, "-"))
      g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_IO, "could not read the standard input: %s",
                  g_strerror(e));
    else
      file_error(error, "read", path, e);
    return FALSE;
  }
  *len = s->len;
  *text = g_string_free(s, FALSE);
  return TRUE;
}

gboolean rs_cli_load(const char *path, char **text, gsize *len, GError **error) {
  *text = NULL;
  *len = 0;
  if (!strcmp(path, "-"))
    return read_capped(STDIN_FILENO, path, text, len, error);
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || fstat(fd, &st) != 0) {
    file_error(error, "read", path, errno);
    if (fd >= 0)
      close(fd);
    return FALSE;
  }
  gboolean ok = FALSE;
  if (S_ISDIR(st.st_mode))
    file_error(error, "read", path, EISDIR);
  else if (S_ISREG(st.st_mode) && (guint64)st.st_size > TEXT_MAX)
    too_big(error, path);
  else
    ok = read_capped(fd, path, text, len, error);
  close(fd);
  return ok;
}

gboolean rs_cli_read_file(const char *path, char **text, gsize *len) {
  g_autoptr(GError) error = NULL;
  if (rs_cli_load(path, text, len, &error))
    return TRUE;
  rs_cli_error("%s", error->message);
  return FALSE;
}
