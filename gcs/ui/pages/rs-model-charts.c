/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-model-charts.h"

#include <math.h>

#include "rs_compare.h"
#include "rs_maths.h"

/* One series being reduced: runs of k samples become their least and
 * greatest value (k = 1: every sample). */
typedef struct {
  RsChartSeries *out;
  gsize k, n;
  double t_lo, t_hi;
  float lo, hi;
} Reducer;

static void
reducer_flush (Reducer *r)
{
  if (!r->n)
    return;
  if (r->t_lo == r->t_hi)
    rs_chart_series_append (r->out, r->t_lo, r->lo);
  else if (r->t_lo < r->t_hi)
    {
      rs_chart_series_append (r->out, r->t_lo, r->lo);
      rs_chart_series_append (r->out, r->t_hi, r->hi);
    }
  else
    {
      rs_chart_series_append (r->out, r->t_hi, r->hi);
      rs_chart_series_append (r->out, r->t_lo, r->lo);
    }
  r->n = 0;
}

static void
reducer_add (Reducer *r, double t, double v)
{
  float f = (float) v;
  if (isnan (f))
    {
      reducer_flush (r);
      rs_chart_series_append (r->out, t, f); /* a gap */
      return;
    }
  if (r->n == 0 || f < r->lo)
    {
      r->lo = f;
      r->t_lo = t;
    }
  if (r->n == 0 || f > r->hi)
    {
      r->hi = f;
      r->t_hi = t;
    }
  if (++r->n >= r->k)
    reducer_flush (r);
}

/* r: one series' roll, pitch and yaw */
static void
add_angles (Reducer r[3], double t, const double q[4])
{
  double e[3];
  rs_q_to_euler (&e[0], &e[1], &e[2], q);
  for (int a = 0; a < 3; a++)
    reducer_add (&r[a], t, e[a]);
}

void
rs_model_charts_clear (RsModelCharts *c)
{
  for (int a = 0; a < 3; a++)
    for (int s = 0; s < RS_MODEL_N_SER; s++)
      g_clear_pointer (&c->s[a][s], rs_chart_series_free);
  c->t_end = 0;
}

static gboolean
charted (const rs_est_sample *e)
{
  /* a field reading on its own is charted with the next block */
  return e->has_accel || e->has_dangle || e->has_gyro;
}

gboolean
rs_model_charts_build (RsModelCharts *out, const rs_model_input *in, const double (*q)[4],
                       const rs_model_truth *tr, double truth_shift, gsize max_points,
                       GCancellable *cancel, void (*progress) (double fraction, gpointer user_data),
                       gpointer user_data)
{
  gsize n_sets = 0;
  for (gsize i = 0; i < in->n; i++)
    n_sets += charted (&in->s[i]);
  /* a run of k makes two points */
  max_points = MAX (max_points, 2);
  gsize k = n_sets <= max_points ? 1 : (2 * n_sets + max_points - 1) / max_points;
  Reducer r[RS_MODEL_N_SER][3] = { 0 }; /* [series][axis] */
  for (int a = 0; a < 3; a++)
    for (int s = 0; s < RS_MODEL_N_SER; s++)
      {
        out->s[a][s] = rs_chart_series_new ();
        rs_chart_series_set_capacity (out->s[a][s], 2 * max_points);
        r[s][a].out = out->s[a][s];
        r[s][a].k = k;
      }
  size_t hint = 0;
  out->t_end = 0;
  for (gsize i = 0; i < in->n; i++)
    {
      if ((i & 0xffff) == 0)
        {
          if (cancel && g_cancellable_is_cancelled (cancel))
            {
              rs_model_charts_clear (out);
              return FALSE;
            }
          if (progress)
            progress ((double) i / (double) in->n, user_data);
        }
      const rs_est_sample *e = &in->s[i];
      if (!charted (e))
        continue;
      double qm[4], qt[4];
      bool heading_valid;
      add_angles (r[RS_MODEL_SER_MODEL], e->t, q[i]);
      if (rs_measured_attitude (e, q[i], qm, &heading_valid))
        add_angles (r[RS_MODEL_SER_MEASURED], e->t, qm);
      if (tr
          && rs_series_at (tr->t, (const double (*)[4]) tr->q, tr->n, e->t + truth_shift, 0.1,
                           &hint, qt))
        add_angles (r[RS_MODEL_SER_TRUTH], e->t, qt);
      out->t_end = e->t;
    }
  for (int s = 0; s < RS_MODEL_N_SER; s++)
    for (int a = 0; a < 3; a++)
      reducer_flush (&r[s][a]);
  return TRUE;
}
