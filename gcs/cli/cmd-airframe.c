/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli airframe: mass and inertia from a parts file, propulsion
 * from motor-test fits, written as the airframe file the model flies
 * (the work is gcs/airframe's; this reads and writes the files). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs_af_airframe.h"

static void summary(FILE *to, const rs_af_airframe *af) {
  g_autofree char *name = rs_cli_printable(af->name);
  fprintf(to, "airframe \"%s\": %u rotors, %s frame, arm %.4g m\n", name, af->rotors,
          rs_af_frame_name(af->frame), af->arm);
  fprintf(to, "  mass %.4g kg; J = %.4g, %.4g, %.4g kg m^2 (xx, yy, zz)\n", af->mass, af->J[0],
          af->J[1], af->J[2]);
  const struct {
    const char *what;
    const rs_af_share *s;
  } shares[] = {{"motors", &af->inertia.motors},
                {"ESCs", &af->inertia.escs},
                {"hub", &af->inertia.hub},
                {"arms", &af->inertia.arms}};
  for (size_t i = 0; i < G_N_ELEMENTS(shares); i++)
    if (shares[i].s->mass > 0.0)
      fprintf(to, "    %-7s %.4g kg; J %.4g, %.4g, %.4g\n", shares[i].what, shares[i].s->mass,
              shares[i].s->J[0], shares[i].s->J[1], shares[i].s->J[2]);
  for (int k = 0; k < RS_AF_PARAMS; k++) {
    fprintf(to, "  %-8s %.6g %s", rs_af_param_name((rs_af_param)k), af->prop.value[k],
            rs_af_param_unit((rs_af_param)k));
    if (isfinite(af->prop.se[k]))
      fprintf(to, " ± %.2g", af->prop.se[k]);
    fprintf(to, " (%s)\n", rs_af_origin_name(af->origin[k]));
  }
  fprintf(to, "  hover throttle %.4f\n", af->hover_throttle);
}

int rs_cli_airframe(int argc, char **argv) {
  g_autofree char *parts = NULL, *out = NULL, *name = NULL;
  g_auto(GStrv) fits = NULL;
  GOptionEntry entries[] = {
      {"parts", 'p', 0, G_OPTION_ARG_FILENAME, &parts,
       "the measured parts (JSON, SI, g/cm or oz/in; docs/airframe.md)", "F.json"},
      {"fit", 'f', 0, G_OPTION_ARG_FILENAME_ARRAY, &fits,
       "motor fits from 'fit motor --json' (repeat for several logs)", "FITS.json"},
      {"out", 'o', 0, G_OPTION_ARG_FILENAME, &out,
       "the airframe file to write ('-': standard output)", "A.json"},
      {"name", 'n', 0, G_OPTION_ARG_STRING, &name,
       "the airframe's name (default: the parts file's)", "NAME"},
      {NULL},
  };
  gboolean ok = rs_cli_parse_options(
      &argc, &argv, "- an airframe file from measured parts and motor fits", entries,
      "Mass and inertia come from the parts, C_R, omega_b, c_T, c_M and T_m from the fits\n"
      "(or the parts file's \"propulsion\" section); anything not measured takes the seed\n"
      "lesson's value, with a warning. 'rigscope-cli model --airframe A.json' flies it.\n"
      "Exit status: 0 written, 1 bad input, 2 usage error.");
  if (!ok)
    return RS_EXIT_USAGE;
  if (!rs_cli_no_arguments(argc, argv))
    return RS_EXIT_USAGE;
  if (!parts || !out) {
    rs_cli_error("airframe needs --parts F.json and --out A.json");
    return RS_EXIT_USAGE;
  }

  g_autofree char *text = NULL;
  gsize len = 0;
  if (!rs_cli_read_file(parts, &text, &len))
    return RS_EXIT_RUNTIME;
  rs_af_parts_file pf;
  rs_error err;
  if (rs_af_parts_parse(text, len, &pf, &err) != RS_AF_OK) {
    rs_cli_error("%s: %s", parts, err.message);
    return RS_EXIT_RUNTIME;
  }
  if (name)
    g_strlcpy(pf.name, name, sizeof pf.name);
  rs_af_propulsion fitted;
  rs_af_propulsion_init(&fitted);
  for (size_t i = 0; fits && fits[i]; i++) {
    g_autofree char *ft = NULL;
    gsize fl = 0;
    if (!rs_cli_read_file(fits[i], &ft, &fl))
      return RS_EXIT_RUNTIME;
    if (rs_af_fits_read(ft, fl, &fitted, &err) != RS_AF_OK) {
      rs_cli_error("%s: %s", fits[i], err.message);
      return RS_EXIT_RUNTIME;
    }
  }
  rs_af_airframe af;
  if (rs_af_airframe_build(&pf, &fitted, &af, &err) != RS_AF_OK) {
    rs_cli_error("%s", err.message);
    return RS_EXIT_RUNTIME;
  }
  for (int k = 0; k < RS_AF_PARAMS; k++)
    if (af.origin[k] == RS_AF_FROM_DEFAULT)
      rs_cli_error("warning: %s not measured: using the default %.6g %s (%s, or set "
                   "propulsion.%s in the parts file)",
                   rs_af_param_name((rs_af_param)k), af.prop.value[k],
                   rs_af_param_unit((rs_af_param)k),
                   k == RS_AF_P_J_RP ? "the rotor and propeller's inertia"
                                     : "fit a motor-test log with 'rigscope-cli fit motor'",
                   rs_af_param_name((rs_af_param)k));
  rs_strbuf js = RS_STRBUF_INIT;
  int rc = RS_EXIT_OK;
  if (!rs_af_airframe_write(&js, &af)) {
    rs_cli_error("out of memory writing the airframe");
    rc = RS_EXIT_RUNTIME;
  } else if (!rs_cli_write_file(out, js.data, js.len)) {
    rc = RS_EXIT_RUNTIME;
  } else if (rs_cli_names_stdout(out)) {
    summary(stderr, &af);
  } else {
    summary(stdout, &af);
    printf("written to %s\n", out);
  }
  rs_strbuf_free(&js);
  return rc;
}
