/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: dispatch to a subcommand. */
#include <stdio.h>
#include <stdarg.h>
#include <string.h>

#include "cli.h"
#include "rs_proto.h"

/* in the order of a day's work: find the port, (flash the rig, set the
 * radios up,) record, look, export;
 * then calibration, the model, the airframe */
static const rs_cli_command commands[] = {
#ifdef RS_HAVE_CORE
    {"ports", "list the serial ports (USB description, VID:PID, serial number)", rs_cli_ports},
    {"flash", "put the rig firmware on the Uno (avrdude through its bootloader), check it",
     rs_cli_flash},
    {"radio", "read or write an APC-220 radio's settings (frequency, rates, power)", rs_cli_radio},
    {"record", "record the rig's link into the session library", rs_cli_record},
    {"sessions", "list the recorded sessions", rs_cli_sessions},
    {"info", "describe a session: frames, losses, gaps", rs_cli_info},
    {"replay", "print a session's decoded samples in replayed time", rs_cli_replay},
    {"export", "export a session (or a time range) to CSV in SI units", rs_cli_export},
    {"import", "turn a raw byte capture of the link into a session", rs_cli_import},
    {"delete", "remove a session from the library (asks first)", rs_cli_delete},
#endif
    {"calibrate", "fit a magnetometer, accelerometer or gyro calibration, with quality gates",
     rs_cli_calibrate},
    {"heading", "tilt-compensated compass heading of each row of a CSV file", rs_cli_heading},
    {"field", "the Earth's magnetic field at a place and date (World Magnetic Model)",
     rs_cli_field},
    {"model", "attitude estimators over a CSV or session, residuals; synthetic data", rs_cli_model},
    {"fit", "fit motor-test logs: C_R, omega_b, c_T, c_M, T_m with their errors", rs_cli_fit},
    {"airframe", "an airframe file from measured parts and motor fits", rs_cli_airframe},
    {"version", "print the version of rigscope and of its protocol", rs_cli_version},
};

static void usage(FILE *to) {
  fprintf(to, "usage: rigscope-cli COMMAND [OPTIONS]\n\ncommands:\n");
  for (size_t i = 0; i < G_N_ELEMENTS(commands); i++)
    fprintf(to, "  %-12s %s\n", commands[i].name, commands[i].summary);
  fprintf(to, "\n'rigscope-cli COMMAND --help' describes a command's options.\n"
              "Exit status: 0 done, 1 runtime error, 2 usage error.\n");
}

/* GLib's words for an option value that is not UTF-8 are "Invalid byte
 * sequence in conversion input": say which one, and what to do. */
static gboolean said_not_utf8(int argc, char **argv) {
  for (int i = 1; i < argc; i++) {
    if (g_utf8_validate(argv[i], -1, NULL))
      continue;
    const char *eq = strchr(argv[i], '=');
    g_autofree char *shown = rs_cli_printable(argv[i][0] == '-' && eq ? eq + 1 : argv[i]);
    if (argv[i][0] == '-' && eq)
      rs_cli_error("the value of %.*s is not UTF-8 text ('%s'): write it in UTF-8 (see "
                   "'rigscope-cli %s --help')",
                   (int)(eq - argv[i]), argv[i], shown, argv[0]);
    else if (i > 1 && argv[i - 1][0] == '-')
      rs_cli_error("the value of %s is not UTF-8 text ('%s'): write it in UTF-8 (see "
                   "'rigscope-cli %s --help')",
                   argv[i - 1], shown, argv[0]);
    else
      rs_cli_error("'%s' is not UTF-8 text: write it in UTF-8", shown);
    return TRUE;
  }
  return FALSE;
}

gboolean rs_cli_parse(GOptionContext *ctx, int *argc, char ***argv) {
  g_autoptr(GError) err = NULL;
  if (!g_option_context_parse(ctx, argc, argv, &err)) {
    if (err->domain == G_CONVERT_ERROR && said_not_utf8(*argc, *argv))
      return FALSE;
    rs_cli_error("%s (see 'rigscope-cli %s --help')", err->message, (*argv)[0]);
    return FALSE;
  }
  return TRUE;
}

int rs_cli_version(int argc, char **argv) {
  gboolean ok = rs_cli_parse_options(&argc, &argv, "- print versions", NULL, NULL);
  if (!ok)
    return RS_EXIT_USAGE;
  printf("rigscope %s, link protocol v%u (reads v%u to v%u)\n", RIGSCOPE_VERSION, RS_PROTO_VERSION,
         RS_PROTO_V1, RS_PROTO_VERSION);
  return RS_EXIT_OK;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    usage(stderr);
    return RS_EXIT_USAGE;
  }
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    usage(stdout);
    return rs_cli_stdout_finish() ? RS_EXIT_OK : RS_EXIT_RUNTIME;
  }
  if (!strcmp(argv[1], "--version")) {
    int rc = rs_cli_version(1, argv + 1);
    return rs_cli_stdout_finish() || rc != RS_EXIT_OK ? rc : RS_EXIT_RUNTIME;
  }
  for (size_t i = 0; i < G_N_ELEMENTS(commands); i++) {
    if (!strcmp(argv[1], commands[i].name)) {
      /* "Usage: rigscope-cli record [OPTION…]" in --help */
      g_autofree char *prg = g_strdup_printf("rigscope-cli %s", commands[i].name);
      g_set_prgname(prg);
      int rc = commands[i].run(argc - 1, argv + 1);
      /* output that never arrived is a failure, whatever the command did */
      if (!rs_cli_stdout_finish() && rc == RS_EXIT_OK)
        rc = RS_EXIT_RUNTIME;
      return rc;
    }
  }
  rs_cli_error("unknown command '%s'", argv[1]);
  usage(stderr);
  return RS_EXIT_USAGE;
}
