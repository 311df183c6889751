/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope: the GTK 4 ground station. */
#include "rs-application.h"

int
main (int argc, char **argv)
{
  g_autoptr (RsApplication) app = rs_application_new ();
  return g_application_run (G_APPLICATION (app), argc, argv);
}
