/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rigscope-cli: option values checked against what makes sense (cli.h),
 * so an absurd one is refused instead of quietly giving nonsense (a
 * declination of 1e300 degrees made every heading 0). */
#include <math.h>

#include "cli.h"

gboolean rs_cli_check_range(const char *option, double v, double lo, double hi, const char *unit) {
  if (v >= lo && v <= hi) /* false for NaN */
    return TRUE;
  rs_cli_error("%s takes %g to %g %s, not %g", option, lo, hi, unit, v);
  return FALSE;
}

gboolean rs_cli_check_declination(const char *option, double deg) {
  if (isnan(deg) || (deg >= -180 && deg <= 180)) /* NaN: not given, the field model's */
    return TRUE;
  rs_cli_error("%s takes the magnetic declination in degrees, east positive, -180 to 180 "
               "(not %g)",
               option, deg);
  return FALSE;
}

gboolean rs_cli_check_count(const char *option, gint64 v, gboolean given) {
  if (!given || v >= 1)
    return TRUE;
  rs_cli_error("%s takes a count of 1 or more, not %" G_GINT64_FORMAT, option, v);
  return FALSE;
}

gboolean rs_cli_check_db(const char *db) {
  if (!db || *db)
    return TRUE;
  rs_cli_error("--db needs a file name (it was empty): give the library's file, or leave "
               "--db out for the default library");
  return FALSE;
}
