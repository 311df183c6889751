/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-chart-series.h"

#include <math.h>
#include <string.h>

/* Pyramid: level k (1..N_LEVELS) holds min/max of blocks of 4^k samples
 * (4 to 65536): a third more memory than the values, and a block size
 * within a factor 4 of any column width. */
#define LEVEL_SHIFT 2u
#define N_LEVELS 8u
#define BLOCK(k) ((gsize) 1 << (LEVEL_SHIFT * (k)))

typedef struct {
  float *mn, *mx;
  gsize len, cap;
  float acc_mn, acc_mx; /* the block being filled */
} Level;

struct _RsChartSeries {
  double *t;
  float *v;
  gsize len, cap;
  gsize capacity;            /* retention limit */
  Level level[N_LEVELS + 1]; /* [0] unused */
};

static inline void
merge (float *mn, float *mx, float lo, float hi)
{
  if (isnan (lo))
    return;
  if (isnan (*mn) || lo < *mn)
    *mn = lo;
  if (isnan (*mx) || hi > *mx)
    *mx = hi;
}

static void
level_push (Level *l, float mn, float mx)
{
  if (l->len == l->cap)
    {
      l->cap = l->cap ? l->cap * 2 : 64;
      l->mn = g_renew (float, l->mn, l->cap);
      l->mx = g_renew (float, l->mx, l->cap);
    }
  l->mn[l->len] = mn;
  l->mx[l->len] = mx;
  l->len++;
}

RsChartSeries *
rs_chart_series_new (void)
{
  RsChartSeries *self = g_new0 (RsChartSeries, 1);
  self->capacity = (gsize) 1 << 22;
  for (guint k = 1; k <= N_LEVELS; k++)
    self->level[k].acc_mn = self->level[k].acc_mx = NAN;
  return self;
}

void
rs_chart_series_free (RsChartSeries *self)
{
  if (!self)
    return;
  for (guint k = 1; k <= N_LEVELS; k++)
    {
      g_free (self->level[k].mn);
      g_free (self->level[k].mx);
    }
  g_free (self->t);
  g_free (self->v);
  g_free (self);
}

void
rs_chart_series_set_capacity (RsChartSeries *self, gsize max_samples)
{
  g_return_if_fail (self);
  self->capacity = MAX (max_samples, 64);
}

gsize
rs_chart_series_get_capacity (const RsChartSeries *self)
{
  return self->capacity;
}

void
rs_chart_series_clear (RsChartSeries *self)
{
  g_return_if_fail (self);
  self->len = 0;
  for (guint k = 1; k <= N_LEVELS; k++)
    {
      self->level[k].len = 0;
      self->level[k].acc_mn = self->level[k].acc_mx = NAN;
    }
}

/* Feed sample index i (already stored) into the pyramid. */
static void
pyramid_add (RsChartSeries *self, gsize i, float v)
{
  float mn = v, mx = v;
  gsize n = i + 1;
  for (guint k = 1; k <= N_LEVELS; k++)
    {
      Level *l = &self->level[k];
      merge (&l->acc_mn, &l->acc_mx, mn, mx);
      if (n % BLOCK (k))
        break;
      mn = l->acc_mn;
      mx = l->acc_mx;
      level_push (l, mn, mx);
      l->acc_mn = l->acc_mx = NAN;
    }
}

/* Drop the oldest samples down to half the capacity and rebuild the
 * pyramid: O(len) every capacity/2 appends. */
static void
trim (RsChartSeries *self)
{
  gsize keep = self->capacity / 2;
  gsize drop = self->len - keep;
  memmove (self->t, self->t + drop, keep * sizeof *self->t);
  memmove (self->v, self->v + drop, keep * sizeof *self->v);
  self->len = keep;
  for (guint k = 1; k <= N_LEVELS; k++)
    {
      self->level[k].len = 0;
      self->level[k].acc_mn = self->level[k].acc_mx = NAN;
    }
  for (gsize i = 0; i < keep; i++)
    pyramid_add (self, i, self->v[i]);
}

gboolean
rs_chart_series_append (RsChartSeries *self, double t, float v)
{
  g_return_val_if_fail (self, FALSE);
  if (isnan (t) || (self->len && t < self->t[self->len - 1]))
    return FALSE;
  if (self->len >= self->capacity)
    trim (self);
  if (self->len == self->cap)
    {
      self->cap = self->cap ? self->cap * 2 : 1024;
      self->t = g_renew (double, self->t, self->cap);
      self->v = g_renew (float, self->v, self->cap);
    }
  self->t[self->len] = t;
  self->v[self->len] = v;
  pyramid_add (self, self->len, v);
  self->len++;
  return TRUE;
}

gsize
rs_chart_series_len (const RsChartSeries *self)
{
  return self ? self->len : 0;
}

gboolean
rs_chart_series_time_range (const RsChartSeries *self, double *t_first, double *t_last)
{
  if (!self || !self->len)
    return FALSE;
  if (t_first)
    *t_first = self->t[0];
  if (t_last)
    *t_last = self->t[self->len - 1];
  return TRUE;
}

void
rs_chart_series_get (const RsChartSeries *self, gsize i, double *t, float *v)
{
  g_return_if_fail (self && i < self->len);
  if (t)
    *t = self->t[i];
  if (v)
    *v = self->v[i];
}

gsize
rs_chart_series_lower_bound (const RsChartSeries *self, double t)
{
  gsize lo = 0, hi = self->len;
  while (lo < hi)
    {
      gsize mid = lo + (hi - lo) / 2;
      if (self->t[mid] < t)
        lo = mid + 1;
      else
        hi = mid;
    }
  return lo;
}

gboolean
rs_chart_series_value_at (const RsChartSeries *self, double t, double *t_found, float *v)
{
  g_return_val_if_fail (self, FALSE);
  gsize i = rs_chart_series_lower_bound (self, t);
  if (i < self->len && self->t[i] == t)
    i++;
  if (i == 0)
    return FALSE;
  if (t_found)
    *t_found = self->t[i - 1];
  if (v)
    *v = self->v[i - 1];
  return TRUE;
}

/*
 * Visit samples [i0, i1) as few entries as possible, using blocks of
 * level top at most: at each index the largest block that starts there,
 * ends before i1 and is complete is taken.
 */
typedef void (*VisitFn) (gpointer data, gsize i, float mn, float mx);

static gsize
walk (const RsChartSeries *self, gsize i0, gsize i1, guint top, VisitFn fn, gpointer data)
{
  gsize visits = 0;
  gsize i = i0;
  while (i < i1)
    {
      guint k = top;
      while (k > 0
             && ((i & (BLOCK (k) - 1)) != 0 || i + BLOCK (k) > i1
                 || (i >> (LEVEL_SHIFT * k)) >= self->level[k].len))
        k--;
      if (k == 0)
        {
          fn (data, i, self->v[i], self->v[i]);
          i++;
        }
      else
        {
          gsize b = i >> (LEVEL_SHIFT * k);
          fn (data, i, self->level[k].mn[b], self->level[k].mx[b]);
          i += BLOCK (k);
        }
      visits++;
    }
  return visits;
}

typedef struct {
  const RsChartSeries *s;
  double t0, scale;
  guint n;
  float *mn, *mx;
} DecimateCtx;

static void
decimate_visit (gpointer data, gsize i, float mn, float mx)
{
  DecimateCtx *c = data;
  double x = (c->s->t[i] - c->t0) * c->scale;
  guint col = x <= 0 ? 0 : x >= c->n ? c->n - 1 : (guint) x;
  merge (&c->mn[col], &c->mx[col], mn, mx);
}

/* The coarsest level whose blocks hold at most per_block samples. */
guint
rs_chart_series_level_for (double per_block)
{
  guint k = 0;
  while (k < N_LEVELS && (double) BLOCK (k + 1) <= per_block)
    k++;
  return k;
}

static gsize
decimate (const RsChartSeries *self, double t0, double t1, guint n, int level, float *mn, float *mx)
{
  for (guint i = 0; i < n; i++)
    mn[i] = mx[i] = NAN;
  if (!self->len || n == 0 || !(t1 > t0))
    return 0;
  gsize i0 = rs_chart_series_lower_bound (self, t0);
  gsize i1 = rs_chart_series_lower_bound (self, t1);
  if (i1 <= i0)
    return 0;
  DecimateCtx c = { self, t0, n / (t1 - t0), n, mn, mx };
  /* blocks up to a column long: one can reach into the next column by
   * less than its own length, under a pixel */
  guint top = level >= 0 ? MIN ((guint) level, N_LEVELS)
                         : rs_chart_series_level_for ((double) (i1 - i0) / n);
  return walk (self, i0, i1, top, decimate_visit, &c);
}

gsize
rs_chart_series_decimate (const RsChartSeries *self, double t0, double t1, guint n, float *mn,
                          float *mx)
{
  g_return_val_if_fail (self && mn && mx, 0);
  return decimate (self, t0, t1, n, -1, mn, mx);
}

gsize
rs_chart_series_decimate_level (const RsChartSeries *self, double t0, double t1, guint n,
                                guint level, float *mn, float *mx)
{
  g_return_val_if_fail (self && mn && mx, 0);
  return decimate (self, t0, t1, n, (int) level, mn, mx);
}

typedef struct {
  float lo, hi;
} BoundsCtx;

static void
bounds_visit (gpointer data, gsize i, float mn, float mx)
{
  BoundsCtx *c = data;
  merge (&c->lo, &c->hi, mn, mx);
}

gboolean
rs_chart_series_bounds (const RsChartSeries *self, double t0, double t1, float *lo, float *hi)
{
  g_return_val_if_fail (self, FALSE);
  if (!self->len)
    return FALSE;
  gsize i0 = rs_chart_series_lower_bound (self, t0);
  gsize i1 = rs_chart_series_lower_bound (self, t1);
  while (i1 < self->len && self->t[i1] <= t1)
    i1++;
  if (i1 <= i0)
    return FALSE;
  BoundsCtx c = { NAN, NAN };
  walk (self, i0, i1, N_LEVELS, bounds_visit, &c);
  if (isnan (c.lo))
    return FALSE;
  *lo = c.lo;
  *hi = c.hi;
  return TRUE;
}
