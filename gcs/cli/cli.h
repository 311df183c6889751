/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope-cli: shared bits of the subcommands. Each subcommand lives in
 * its own cmd-<name>.c, parses its own options (GOptionContext) and
 * returns one of the exit codes below.
 */
#pragma once

#include <glib.h>

#include "rs_strbuf.h"

enum {
  RS_EXIT_OK = 0,      /* done */
  RS_EXIT_RUNTIME = 1, /* could not do it: port, file, data */
  RS_EXIT_USAGE = 2    /* the command line was wrong */
};

typedef struct {
  const char *name;
  const char *summary;
  int (*run)(int argc, char **argv); /* argv[0] is the subcommand's name */
} rs_cli_command;

/* Parse options; on failure print the message and the hint to use --help
 * and return FALSE (the caller returns RS_EXIT_USAGE). */
gboolean rs_cli_parse(GOptionContext *ctx, int *argc, char ***argv);

/* Print "rigscope-cli: <message>" to stderr, control characters escaped
 * (rs_cli_printable). */
void rs_cli_error(const char *fmt, ...) G_GNUC_PRINTF(1, 2);

/* text as it may be shown on a terminal: control characters (C0, DEL, C1)
 * and bytes that are not UTF-8 as \xHH; NULL for NULL. Free it. */
char *rs_cli_printable(const char *text);

/* rs_cli_parse on a context made of params ("SESSION - describe a
 * session"), entries and description (either may be NULL). */
gboolean rs_cli_parse_options(int *argc, char ***argv, const char *params,
                              const GOptionEntry *entries, const char *description);

/* FALSE, after saying so, when an argument is left after the options
 * (argv[0] is the subcommand). */
gboolean rs_cli_no_arguments(int argc, char **argv);

/* Read a whole file ("-": the standard input); FALSE with an error that
 * says what is wrong and what to do (no such file, a folder, permissions).
 * rs_cli_read_file prints it itself. */
gboolean rs_cli_load(const char *path, char **text, gsize *len, GError **error);
gboolean rs_cli_read_file(const char *path, char **text, gsize *len);

/* Write a whole file. "-", or a name for the standard output itself
 * (/dev/stdout), goes through stdout; a regular file is replaced through a
 * temporary file renamed over it, so it is never left half written (a
 * symbolic link is kept, its target replaced); a FIFO, a character device
 * or a descriptor (/dev/fd/N) is written into, never replaced. FALSE after
 * saying what is wrong. */
gboolean rs_cli_write_file(const char *path, const char *data, gsize len);

/* TRUE when path is "-" or names the file the standard output is. */
gboolean rs_cli_names_stdout(const char *path);

/* Print the JSON text in b on stdout, newline-terminated, and free b. */
void rs_cli_print_json(rs_strbuf *b);

/* Say once that writing the standard output failed (errno err, or 0). */
void rs_cli_stdout_failed(int err);

/* The command has said itself that its standard output failed. */
void rs_cli_stdout_said(void);

/* Flush and close the standard output at the end of a command; FALSE
 * after saying so when anything written to it was lost (a full disk, a
 * closed descriptor): the command then exits 1. */
gboolean rs_cli_stdout_finish(void);

/* Option values checked against what makes sense (cli-checks.c): FALSE
 * after saying what the option takes (the caller returns RS_EXIT_USAGE).
 * A range lo..hi, both included, in unit ("degrees"). */
gboolean rs_cli_check_range(const char *option, double v, double lo, double hi, const char *unit);
/* A magnetic declination in degrees: -180..180, or NaN (not given). */
gboolean rs_cli_check_declination(const char *option, double deg);
/* A count that must be 1 or more; given is FALSE when the option was not. */
gboolean rs_cli_check_count(const char *option, gint64 v, gboolean given);
/* A --db FILE: not empty (NULL, not given, is fine). */
gboolean rs_cli_check_db(const char *db);

/* the subcommands (the table in main.c lists them) */
int rs_cli_version(int argc, char **argv);
int rs_cli_fit(int argc, char **argv);
int rs_cli_airframe(int argc, char **argv);
int rs_cli_model(int argc, char **argv);
int rs_cli_ports(int argc, char **argv);
int rs_cli_record(int argc, char **argv);
int rs_cli_sessions(int argc, char **argv);
int rs_cli_info(int argc, char **argv);
int rs_cli_replay(int argc, char **argv);
int rs_cli_export(int argc, char **argv);
int rs_cli_import(int argc, char **argv);
int rs_cli_radio(int argc, char **argv);
int rs_cli_flash(int argc, char **argv);
int rs_cli_delete(int argc, char **argv);
int rs_cli_calibrate(int argc, char **argv);
int rs_cli_heading(int argc, char **argv);
int rs_cli_field(int argc, char **argv);
