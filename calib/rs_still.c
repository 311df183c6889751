/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs_still.h"

#include <math.h>
#include <string.h>

void rs_still_init(rs_still *s, size_t window) {
  if (window < 2)
    window = 2;
  if (window > RS_STILL_MAX_WINDOW)
    window = RS_STILL_MAX_WINDOW;
  s->window = window;
  rs_still_reset(s);
}

void rs_still_reset(rs_still *s) {
  s->n = 0;
  s->head = 0;
}

void rs_still_add(rs_still *s, const double v[3]) {
  memcpy(s->buf[s->head], v, sizeof s->buf[0]);
  s->head = (s->head + 1) % s->window;
  if (s->n < s->window)
    s->n++;
}

bool rs_still_stats(const rs_still *s, double mean[3], double std[3]) {
  double mu[3] = {0, 0, 0}, var[3] = {0, 0, 0};
  size_t n = s->n;
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++)
      mu[a] += s->buf[i][a];
  for (int a = 0; a < 3; a++)
    mu[a] = n ? mu[a] / (double)n : NAN;
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++)
      var[a] += (s->buf[i][a] - mu[a]) * (s->buf[i][a] - mu[a]);
  for (int a = 0; a < 3; a++) {
    if (mean)
      mean[a] = mu[a];
    if (std)
      std[a] = n > 1 ? sqrt(var[a] / (double)(n - 1)) : NAN;
  }
  return n == s->window;
}

bool rs_still_is_still(const rs_still *s, double tol) {
  double sd[3];
  if (!rs_still_stats(s, NULL, sd))
    return false;
  return sd[0] < tol && sd[1] < tol && sd[2] < tol;
}
