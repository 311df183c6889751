/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The World Magnetic Model's synthesis (rs_wmm.h has the contract). */
#include "rs_wmm.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "rs_angle.h"
#include "rs_num.h"

/* WGS84 ellipsoid and the model's reference radius, km */
#define WGS84_A 6378.137
#define WGS84_F (1.0 / 298.257223563)
#define WMM_RE 6371.2

static bool fail(rs_error *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static bool fail(rs_error *err, int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, code, fmt, ap);
  va_end(ap);
  return false;
}

/* about line `line` of a coefficient file: "line 7: ..." */
static bool fail_line(rs_error *err, int code, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static bool fail_line(rs_error *err, int code, int line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  rs_error_vset(err, code, fmt, ap);
  va_end(ap);
  if (err) {
    rs_error_prefix(err, "line %d", line);
    err->line = (unsigned long)line;
  }
  return false;
}

/* Split a line into blank-separated fields; returns how many (at most max). */
static int fields(const char *s, size_t n, const char *f[], size_t len[], int max) {
  int k = 0;
  size_t i = 0;
  while (i < n) {
    while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r'))
      i++;
    if (i >= n)
      break;
    size_t j = i;
    while (j < n && s[j] != ' ' && s[j] != '\t' && s[j] != '\r')
      j++;
    if (k < max) {
      f[k] = s + i;
      len[k] = j - i;
    }
    k++;
    i = j;
  }
  return k;
}

static bool all_nines(const char *s, size_t n) {
  size_t nines = 0;
  for (size_t i = 0; i < n; i++) {
    if (s[i] == '9')
      nines++;
    else if (s[i] != ' ' && s[i] != '\t' && s[i] != '\r')
      return false;
  }
  return nines >= 8;
}

bool rs_wmm_parse(const char *text, size_t len, rs_wmm_model *m, rs_error *err) {
  memset(m, 0, sizeof *m);
  bool seen[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1] = {{false}};
  size_t pos = 0;
  int line = 0;
  bool header = false;
  while (pos < len) {
    size_t end = pos;
    while (end < len && text[end] != '\n')
      end++;
    const char *s = text + pos;
    size_t n = end - pos;
    pos = end + 1;
    line++;
    const char *f[8];
    size_t fl[8];
    int k = fields(s, n, f, fl, 8);
    if (k == 0)
      continue;
    if (all_nines(s, n))
      break;
    if (!header) {
      /* "    2025.0            WMM-2025     11/13/2024" */
      if (k < 2 || rs_num_parse(f[0], fl[0], &m->epoch) != RS_NUM_OK || m->epoch < 1900 ||
          m->epoch > 2200)
        return fail_line(err, RS_ERR_SYNTAX, line,
                         "expected the header \"epoch name date\" (e.g. "
                         "\"2025.0 WMM-2025 11/13/2024\"): is this a WMM coefficient file?");
      snprintf(m->name, sizeof m->name, "%.*s", (int)(fl[1] < 31 ? fl[1] : 31), f[1]);
      m->valid_from = m->epoch;
      m->valid_to = m->epoch + 5;
      header = true;
      continue;
    }
    if (k != 6)
      return fail_line(err, RS_ERR_SYNTAX, line,
                       "expected six numbers \"n m g h gdot hdot\", found %d field%s", k,
                       k == 1 ? "" : "s");
    double v[6];
    for (int i = 0; i < 6; i++)
      if (rs_num_parse(f[i], fl[i], &v[i]) != RS_NUM_OK)
        return fail_line(err, RS_ERR_SYNTAX, line, "field %d (\"%.*s\") is not a number", i + 1,
                         (int)(fl[i] < 40 ? fl[i] : 40), f[i]);
    int dn = (int)v[0], dm = (int)v[1];
    if (v[0] != dn || v[1] != dm || dn < 1 || dn > RS_WMM_MAX_DEGREE || dm < 0 || dm > dn)
      return fail_line(err, RS_ERR_INVALID, line,
                       "degree %g and order %g are not 1 <= m <= n <= %d", v[0], v[1],
                       RS_WMM_MAX_DEGREE);
    if (seen[dn][dm])
      return fail_line(err, RS_ERR_INVALID, line,
                       "the coefficients of degree %d order %d come twice", dn, dm);
    seen[dn][dm] = true;
    m->g[dn][dm] = v[2];
    m->h[dn][dm] = v[3];
    m->gdot[dn][dm] = v[4];
    m->hdot[dn][dm] = v[5];
    if (dn > m->degree)
      m->degree = dn;
  }
  if (!header)
    return fail(err, RS_ERR_MISSING, "the coefficient file is empty");
  if (m->degree == 0)
    return fail(err, RS_ERR_MISSING, "the coefficient file has no coefficients");
  for (int dn = 1; dn <= m->degree; dn++)
    for (int dm = 0; dm <= dn; dm++)
      if (!seen[dn][dm])
        return fail(err, RS_ERR_MISSING, "the coefficients of degree %d order %d are missing", dn,
                    dm);
  return true;
}

/*
 * Schmidt semi-normalised P_n^m(cos θ) and dP/dθ for colatitude θ, from
 * the Gauss-normalised recursions (which need no square roots per term)
 * and the factors that turn one normalisation into the other.
 */
static void legendre(int nmax, double ct, double st,
                     double p[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1],
                     double dp[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1]) {
  p[0][0] = 1;
  dp[0][0] = 0;
  for (int n = 1; n <= nmax; n++) {
    for (int m = 0; m <= n; m++) {
      if (m == n) {
        p[n][m] = st * p[n - 1][m - 1];
        dp[n][m] = st * dp[n - 1][m - 1] + ct * p[n - 1][m - 1];
      } else {
        double k =
            n > 1 ? ((double)((n - 1) * (n - 1) - m * m)) / ((double)((2 * n - 1) * (2 * n - 3)))
                  : 0;
        double p2 = n > 1 && m <= n - 2 ? p[n - 2][m] : 0;
        double dp2 = n > 1 && m <= n - 2 ? dp[n - 2][m] : 0;
        p[n][m] = ct * p[n - 1][m] - k * p2;
        dp[n][m] = ct * dp[n - 1][m] - st * p[n - 1][m] - k * dp2;
      }
    }
  }
  /* Gauss -> Schmidt: S(n,0) = S(n−1,0)(2n−1)/n,
   * S(n,m) = S(n,m−1) sqrt((n−m+1)(1 + δ_m1)/(n+m)) */
  double s0 = 1;
  for (int n = 1; n <= nmax; n++) {
    s0 *= (double)(2 * n - 1) / (double)n;
    double s = s0;
    p[n][0] *= s;
    dp[n][0] *= s;
    for (int m = 1; m <= n; m++) {
      s *= sqrt((double)((n - m + 1) * (m == 1 ? 2 : 1)) / (double)(n + m));
      p[n][m] *= s;
      dp[n][m] *= s;
    }
  }
}

bool rs_wmm_evaluate(const rs_wmm_model *mod, const rs_geo_location *where, double t,
                     rs_wmm_field *out) {
  if (!isfinite(where->lat_deg) || !isfinite(where->lon_deg) || !isfinite(where->height_m) ||
      !isfinite(t) || mod->degree < 1)
    return false;
  unsigned flags = 0;
  if (t < mod->valid_from || t > mod->valid_to)
    flags |= RS_WMM_DATE_OUTSIDE;
  if (where->height_m < RS_WMM_MIN_HEIGHT_M || where->height_m > RS_WMM_MAX_HEIGHT_M)
    flags |= RS_WMM_HEIGHT_OUTSIDE;

  /* the geocentric coordinates of the geodetic place; at the pole itself
   * the east component's 1/sin θ has no value, so stop just short of it
   * (1e-7°: about a centimetre) */
  double lat = fmax(-90 + 1e-7, fmin(90 - 1e-7, where->lat_deg)) * RS_DEG;
  double lon = where->lon_deg * RS_DEG;
  double h = where->height_m / 1000;
  double e2 = WGS84_F * (2 - WGS84_F);
  double sl = sin(lat), cl = cos(lat);
  double rc = WGS84_A / sqrt(1 - e2 * sl * sl); /* prime vertical radius */
  double px = (rc + h) * cl, pz = (rc * (1 - e2) + h) * sl;
  double r = sqrt(px * px + pz * pz);
  double latc = asin(pz / r);
  double ct = sin(latc), st = cos(latc); /* of the colatitude */

  double p[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
  double dp[RS_WMM_MAX_DEGREE + 1][RS_WMM_MAX_DEGREE + 1];
  int nmax = mod->degree;
  legendre(nmax, ct, st, p, dp);

  /* cos mλ, sin mλ by the angle-sum recurrence */
  double cm[RS_WMM_MAX_DEGREE + 1], sm[RS_WMM_MAX_DEGREE + 1];
  cm[0] = 1;
  sm[0] = 0;
  double c1 = cos(lon), s1 = sin(lon);
  for (int m = 1; m <= nmax; m++) {
    cm[m] = cm[m - 1] * c1 - sm[m - 1] * s1;
    sm[m] = sm[m - 1] * c1 + cm[m - 1] * s1;
  }

  double dt = t - mod->epoch;
  double ratio = WMM_RE / r, rn = ratio * ratio; /* (a/r)^(n+2) from n = 0 */
  double xs = 0, ys = 0, zs = 0;                 /* north, east, down in the geocentric frame */
  for (int n = 1; n <= nmax; n++) {
    rn *= ratio;
    double sx = 0, sy = 0, sz = 0;
    for (int m = 0; m <= n; m++) {
      double g = mod->g[n][m] + dt * mod->gdot[n][m];
      double hh = mod->h[n][m] + dt * mod->hdot[n][m];
      double a = g * cm[m] + hh * sm[m];
      sx += a * dp[n][m];
      sy += m * (g * sm[m] - hh * cm[m]) * p[n][m];
      sz += a * p[n][m];
    }
    xs += rn * sx;
    ys += rn * sy;
    zs -= rn * (n + 1) * sz;
  }
  ys /= st;

  /* back to geodetic north and down */
  double psi = latc - lat;
  double x = xs * cos(psi) - zs * sin(psi);
  double z = xs * sin(psi) + zs * cos(psi);
  double hz = sqrt(x * x + ys * ys);
  out->north_uT = x / 1000;
  out->east_uT = ys / 1000;
  out->down_uT = z / 1000;
  out->horizontal_uT = hz / 1000;
  out->total_uT = sqrt(hz * hz + z * z) / 1000;
  out->declination_deg = atan2(ys, x) / RS_DEG;
  out->inclination_deg = atan2(z, hz) / RS_DEG;
  out->decimal_year = t;
  if (hz < 2000)
    flags |= RS_WMM_BLACKOUT;
  else if (hz < 6000)
    flags |= RS_WMM_NEAR_POLE;
  out->flags = flags;
  return true;
}

static bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

double rs_wmm_decimal_year(int year, int month, int day, double frac) {
  static const int mdays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12 || day < 1 || !(frac >= 0 && frac < 1))
    return NAN;
  int dim = mdays[month - 1] + (month == 2 && leap(year));
  if (day > dim)
    return NAN;
  int doy = day;
  for (int i = 0; i < month - 1; i++)
    doy += mdays[i] + (i == 1 && leap(year));
  double days = leap(year) ? 366 : 365;
  return year + (doy - 1 + frac) / days;
}

static void add(char *out, size_t cap, size_t *o, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void add(char *out, size_t cap, size_t *o, const char *fmt, ...) {
  if (*o >= cap)
    return;
  if (*o) {
    int w = snprintf(out + *o, cap - *o, "; ");
    *o += w > 0 ? (size_t)w : 0;
    if (*o >= cap)
      return;
  }
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(out + *o, cap - *o, fmt, ap);
  va_end(ap);
  *o += w > 0 ? (size_t)w : 0;
}

void rs_wmm_flags_text(const rs_wmm_model *m, const rs_wmm_field *f, char *out, size_t cap) {
  size_t o = 0;
  if (cap)
    out[0] = '\0';
  if (f->flags & RS_WMM_DATE_OUTSIDE)
    add(out, cap, &o,
        "the date (%.2f) is outside %s's validity (%.1f to %.1f): the field is "
        "extrapolated and may be off by more than the model's error; use the "
        "model for that date",
        f->decimal_year, m->name, m->valid_from, m->valid_to);
  if (f->flags & RS_WMM_HEIGHT_OUTSIDE)
    add(out, cap, &o,
        "the height is outside the model's range (1 km below to 850 km above "
        "the ellipsoid)");
  if (f->flags & RS_WMM_BLACKOUT)
    add(out, cap, &o,
        "the horizontal field here is below 2000 nT (near the magnetic pole): a "
        "compass heading is meaningless");
  else if (f->flags & RS_WMM_NEAR_POLE)
    add(out, cap, &o,
        "the horizontal field here is below 6000 nT (near the magnetic pole): "
        "the declination is unreliable");
}

/* one number between blanks: the n bytes at s */
static bool number(const char *s, size_t n, double *v) {
  while (n && (*s == ' ' || *s == '\t')) {
    s++;
    n--;
  }
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
    n--;
  return n && rs_num_parse(s, n, v) == RS_NUM_OK;
}

bool rs_geo_location_parse(const char *text, rs_geo_location *out, rs_error *err) {
  const char *usage = "give it as latitude,longitude[,height] in degrees (north and east "
                      "positive) and metres, e.g. 51.48,-0.01,45";
  if (!text || !*text)
    return fail(err, RS_ERR_MISSING, "no location: %s", usage);
  double v[3] = {NAN, NAN, 0};
  int k = 0;
  for (const char *p = text;;) {
    const char *q = strchr(p, ',');
    size_t n = q ? (size_t)(q - p) : strlen(p);
    if (k == 3)
      return fail(err, RS_ERR_SYNTAX, "\"%s\" has more than three numbers: %s", text, usage);
    if (!number(p, n, &v[k]))
      return fail(err, RS_ERR_SYNTAX, "\"%s\" is not a location: %s", text, usage);
    k++;
    if (!q)
      break;
    p = q + 1;
  }
  if (k < 2)
    return fail(err, RS_ERR_MISSING, "\"%s\" needs a latitude and a longitude: %s", text, usage);
  if (fabs(v[0]) > 90)
    return fail(err, RS_ERR_INVALID, "the latitude %g is beyond 90 degrees: %s", v[0], usage);
  if (fabs(v[1]) > 360)
    return fail(err, RS_ERR_INVALID, "the longitude %g is beyond 360 degrees: %s", v[1], usage);
  if (fabs(v[2]) > 1e8)
    return fail(err, RS_ERR_INVALID, "the height %g m is not on Earth: %s", v[2], usage);
  out->lat_deg = v[0];
  out->lon_deg = v[1] > 180 ? v[1] - 360 : v[1] < -180 ? v[1] + 360 : v[1];
  out->height_m = v[2];
  return true;
}

/* |v| with `dec` decimals, independent of the locale's decimal point */
static void fixed(char *out, size_t cap, double v, int dec) {
  double scale = pow(10, dec);
  long long q = llround(fabs(v) * scale);
  long long ip = q / (long long)scale, fp = q % (long long)scale;
  if (dec > 0)
    snprintf(out, cap, "%lld.%0*lld", ip, dec, fp);
  else
    snprintf(out, cap, "%lld", ip);
}

void rs_geo_location_format(const rs_geo_location *w, char *out, size_t cap) {
  char la[48], lo[48], hm[48];
  fixed(la, sizeof la, w->lat_deg, 4);
  fixed(lo, sizeof lo, w->lon_deg, 4);
  fixed(hm, sizeof hm, w->height_m, 0);
  snprintf(out, cap, "%s\xC2\xB0 %s, %s\xC2\xB0 %s, %s%s m", la, w->lat_deg < 0 ? "S" : "N", lo,
           w->lon_deg < 0 ? "W" : "E", w->height_m < 0 && llround(w->height_m) ? "-" : "", hm);
}
