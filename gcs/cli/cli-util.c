/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: what the subcommands share (cli.h): option parsing, reading
 * and writing whole files, printing JSON. */
#include <errno.h>
#include <glib/gstdio.h>
#include <stdio.h>
#include <string.h>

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

/* errno of a GFileError */
static int file_errno(const GError *e) {
  if (e->domain != G_FILE_ERROR)
    return EIO;
  switch (e->code) {
  case G_FILE_ERROR_NOENT: return ENOENT;
  case G_FILE_ERROR_ISDIR: return EISDIR;
  case G_FILE_ERROR_ACCES: return EACCES;
  case G_FILE_ERROR_PERM: return EPERM;
  case G_FILE_ERROR_ROFS: return EACCES;
  case G_FILE_ERROR_NOSPC: return ENOSPC;
  default: return EIO;
  }
}

gboolean rs_cli_load(const char *path, char **text, gsize *len, GError **error) {
  *text = NULL;
  *len = 0;
  if (!strcmp(path, "-")) {
    GString *s = g_string_new(NULL);
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, stdin)) > 0)
      g_string_append_len(s, buf, (gssize)n);
    if (ferror(stdin)) {
      g_string_free(s, TRUE);
      g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_IO, "could not read the standard input");
      return FALSE;
    }
    *len = s->len;
    *text = g_string_free(s, FALSE);
    return TRUE;
  }
  if (g_file_test(path, G_FILE_TEST_IS_DIR)) {
    file_error(error, "read", path, EISDIR);
    return FALSE;
  }
  g_autoptr(GError) e = NULL;
  if (!g_file_get_contents(path, text, len, &e)) {
    if (file_errno(e) == EIO)
      g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_IO, "cannot read %s: %s", path, e->message);
    else
      file_error(error, "read", path, file_errno(e));
    return FALSE;
  }
  return TRUE;
}

gboolean rs_cli_read_file(const char *path, char **text, gsize *len) {
  g_autoptr(GError) error = NULL;
  if (rs_cli_load(path, text, len, &error))
    return TRUE;
  rs_cli_error("%s", error->message);
  return FALSE;
}
