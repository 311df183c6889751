/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-attitude-view.h"

#include <epoxy/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs-attitude-scene.h"
#include "rs-render.h"
#include "rs-palette.h"

struct _RsAttitudeView {
  GtkWidget parent_instance;

  GtkWidget *gl_area; /* NULL once drawing with cairo */
  char *gl_error;
  const char *backend; /* "gl" or "cairo", as the property says */
  guint fallback_idle;

  gboolean have;
  double q[4];
  double roll, pitch, yaw;
  double drawn_q[4]; /* the attitude last drawn */
  char readout[128]; /* and its text */

  /* cairo: the sky, ground and grid (fixed: the camera does not move) */
  GskRenderNode *backdrop;
  int backdrop_w, backdrop_h, backdrop_scale;
  GdkRGBA backdrop_sky, backdrop_ground;

  /* GL objects, valid between realize and unrealize of gl_area */
  GLuint prog_sky, prog_body, vao, vbo;
  gboolean gl_ready;

  PangoLayout *layout;
};

G_DEFINE_FINAL_TYPE (RsAttitudeView, rs_attitude_view, GTK_TYPE_WIDGET)

enum { PROP_0, PROP_ROLL, PROP_PITCH, PROP_YAW, PROP_BACKEND, N_PROPS };
static GParamSpec *props[N_PROPS];

/* How it is drawn now, notified when GL gave way to cairo. */
static void
update_backend (RsAttitudeView *self)
{
  const char *backend = self->gl_area && !self->gl_error ? "gl" : "cairo";
  if (backend == self->backend)
    return;
  self->backend = backend;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_BACKEND]);
}

/* body face colours: top, bottom, side, front, x, y, z axes */
static const float face_rgb[RS_SCENE_N_COLOURS][3] = {
  { 0.20f, 0.52f, 0.89f }, { 0.35f, 0.35f, 0.38f }, { 0.55f, 0.58f, 0.62f },
  { 0.95f, 0.76f, 0.07f }, { 0.88f, 0.11f, 0.14f }, { 0.15f, 0.64f, 0.41f },
  { 0.11f, 0.44f, 0.85f },
};

static const float light_dir[3] = { -0.35f, 0.85f, 0.40f };

static float
shade (const float n[3])
{
  float l = sqrtf (light_dir[0] * light_dir[0] + light_dir[1] * light_dir[1]
                   + light_dir[2] * light_dir[2]);
  float d = (n[0] * light_dir[0] + n[1] * light_dir[1] + n[2] * light_dir[2]) / l;
  return 0.45f + 0.55f * MAX (d, 0.f);
}

/* ---- GL ---------------------------------------------------------------- */

static const char sky_vs[] = "in vec2 pos;\n"
                             "in vec3 ray;\n"
                             "out vec3 v_ray;\n"
                             "void main() { v_ray = ray; gl_Position = vec4(pos, 0.0, 1.0); }\n";

/* sky above the horizon, the ground below with a 1 m grid fading out */
static const char sky_fs[]
    = "in vec3 v_ray;\n"
      "uniform vec3 eye;\n"
      "uniform vec3 sky;\n"
      "uniform vec3 ground;\n"
      "uniform float ground_y;\n"
      "out vec4 frag;\n"
      "void main() {\n"
      "  vec3 d = normalize(v_ray);\n"
      "  if (d.y >= 0.0) {\n"
      "    frag = vec4(mix(sky, sky * 0.55, clamp(d.y * 2.5, 0.0, 1.0)), 1.0);\n"
      "    return;\n"
      "  }\n"
      "  float t = (ground_y - eye.y) / d.y;\n"
      "  vec2 p = (eye + t * d).xz;\n"
      "  vec2 g = abs(fract(p - 0.5) - 0.5) / fwidth(p);\n"
      "  float line = 1.0 - clamp(min(g.x, g.y), 0.0, 1.0);\n"
      "  float fade = clamp(1.0 - t / 40.0, 0.0, 1.0);\n"
      "  vec3 c = mix(ground, ground * 1.6 + 0.1, line * fade * 0.6);\n"
      "  float haze = clamp(1.0 + d.y * 12.0, 0.0, 1.0);\n"
      "  frag = vec4(mix(c, sky * 0.8, haze * 0.5), 1.0);\n"
      "}\n";

static const char body_vs[] = "in vec3 pos;\n"
                              "in vec3 col;\n"
                              "uniform mat4 mvp;\n"
                              "out vec3 v_col;\n"
                              "void main() { v_col = col; gl_Position = mvp * vec4(pos, 1.0); }\n";

static const char body_fs[] = "in vec3 v_col;\n"
                              "out vec4 frag;\n"
                              "void main() { frag = vec4(v_col, 1.0); }\n";

static GLuint
compile (GLenum type, const char *src, gboolean es, GError **error)
{
  const char *head = es ? "#version 300 es\nprecision highp float;\n" : "#version 150\n";
  const char *srcs[2] = { head, src };
  GLuint sh = glCreateShader (type);
  glShaderSource (sh, 2, srcs, NULL);
  glCompileShader (sh);
  GLint ok = 0;
  glGetShaderiv (sh, GL_COMPILE_STATUS, &ok);
  if (!ok)
    {
      char log[512] = "";
      glGetShaderInfoLog (sh, sizeof log, NULL, log);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "shader: %s", log);
      glDeleteShader (sh);
      return 0;
    }
  return sh;
}

static GLuint
link_program (const char *vs, const char *fs, const char *a0, const char *a1, gboolean es,
              GError **error)
{
  GLuint v = compile (GL_VERTEX_SHADER, vs, es, error);
  if (!v)
    return 0;
  GLuint f = compile (GL_FRAGMENT_SHADER, fs, es, error);
  if (!f)
    {
      glDeleteShader (v);
      return 0;
    }
  GLuint p = glCreateProgram ();
  glAttachShader (p, v);
  glAttachShader (p, f);
  glBindAttribLocation (p, 0, a0);
  glBindAttribLocation (p, 1, a1);
  glLinkProgram (p);
  glDeleteShader (v);
  glDeleteShader (f);
  GLint ok = 0;
  glGetProgramiv (p, GL_LINK_STATUS, &ok);
  if (!ok)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "GL program did not link");
      glDeleteProgram (p);
      return 0;
    }
  return p;
}

static gboolean
switch_to_cairo (gpointer data)
{
  RsAttitudeView *self = data;
  self->fallback_idle = 0;
  if (self->gl_area)
    {
      gtk_widget_unparent (self->gl_area);
      self->gl_area = NULL;
    }
  gtk_widget_set_tooltip_text (GTK_WIDGET (self), self->gl_error);
  update_backend (self);
  gtk_widget_queue_draw (GTK_WIDGET (self));
  return G_SOURCE_REMOVE;
}

static void
gl_failed (RsAttitudeView *self, const char *why)
{
  if (!self->gl_error)
    self->gl_error = g_strdup_printf ("Drawn without GL: %s", why);
  g_debug ("attitude view: %s", self->gl_error);
  update_backend (self);
  /* not from inside the GL area's own signal handler */
  if (!self->fallback_idle)
    self->fallback_idle = g_idle_add (switch_to_cairo, self);
}

static void
on_gl_realize (GtkGLArea *area, RsAttitudeView *self)
{
  gtk_gl_area_make_current (area);
  GError *err = gtk_gl_area_get_error (area);
  if (err)
    {
      gl_failed (self, err->message);
      return;
    }
  GdkGLContext *ctx = gtk_gl_area_get_context (area);
  gboolean es = ctx && gdk_gl_context_get_use_es (ctx);
  g_autoptr (GError) e = NULL;
  self->prog_sky = link_program (sky_vs, sky_fs, "pos", "ray", es, &e);
  if (self->prog_sky)
    self->prog_body = link_program (body_vs, body_fs, "pos", "col", es, &e);
  if (!self->prog_body)
    {
      gl_failed (self, e ? e->message : "no shaders");
      return;
    }
  glGenVertexArrays (1, &self->vao);
  glGenBuffers (1, &self->vbo);
  self->gl_ready = TRUE;
}

static void
on_gl_unrealize (GtkGLArea *area, RsAttitudeView *self)
{
  if (!self->gl_ready)
    return;
  gtk_gl_area_make_current (area);
  if (!gtk_gl_area_get_error (area))
    {
      glDeleteProgram (self->prog_sky);
      glDeleteProgram (self->prog_body);
      glDeleteBuffers (1, &self->vbo);
      glDeleteVertexArrays (1, &self->vao);
    }
  self->prog_sky = self->prog_body = self->vbo = self->vao = 0;
  self->gl_ready = FALSE;
}

static const double identity_q[4] = { 1, 0, 0, 0 };

static gboolean
on_gl_render (GtkGLArea *area, GdkGLContext *ctx, RsAttitudeView *self)
{
  if (!self->gl_ready)
    return FALSE;
  RsPalette pal;
  rs_palette_for_widget (GTK_WIDGET (self), &pal);
  int w = gtk_widget_get_width (GTK_WIDGET (area)), h = gtk_widget_get_height (GTK_WIDGET (area));
  float aspect = h > 0 ? (float) w / h : 1;

  glClearColor (0, 0, 0, 1);
  glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindVertexArray (self->vao);
  glBindBuffer (GL_ARRAY_BUFFER, self->vbo);

  /* sky and ground: one quad, the view ray per corner */
  float eye[3], rays[4][3];
  rs_scene_corner_rays (aspect, eye, rays);
  static const float corner[4][2] = { { -1, 1 }, { 1, 1 }, { -1, -1 }, { 1, -1 } };
  float bg[4 * 5];
  for (int k = 0; k < 4; k++)
    {
      bg[k * 5 + 0] = corner[k][0];
      bg[k * 5 + 1] = corner[k][1];
      for (int i = 0; i < 3; i++)
        bg[k * 5 + 2 + i] = rays[k][i];
    }
  glDisable (GL_DEPTH_TEST);
  glUseProgram (self->prog_sky);
  glBufferData (GL_ARRAY_BUFFER, sizeof bg, bg, GL_STREAM_DRAW);
  glEnableVertexAttribArray (0);
  glEnableVertexAttribArray (1);
  glVertexAttribPointer (0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof (float), (void *) 0);
  glVertexAttribPointer (1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof (float),
                         (void *) (2 * sizeof (float)));
  glUniform3fv (glGetUniformLocation (self->prog_sky, "eye"), 1, eye);
  glUniform3f (glGetUniformLocation (self->prog_sky, "sky"), pal.sky.red, pal.sky.green,
               pal.sky.blue);
  glUniform3f (glGetUniformLocation (self->prog_sky, "ground"), pal.ground.red, pal.ground.green,
               pal.ground.blue);
  glUniform1f (glGetUniformLocation (self->prog_sky, "ground_y"), RS_SCENE_GROUND_Y);
  glDrawArrays (GL_TRIANGLE_STRIP, 0, 4);

  /* the rig */
  RsSceneQuad quads[RS_SCENE_MAX_QUADS];
  guint n = rs_scene_rig (self->have ? self->q : identity_q, quads);
  float *v = g_new (float, n * 6 * 6);
  static const int tri[6] = { 0, 1, 2, 0, 2, 3 };
  for (guint i = 0; i < n; i++)
    {
      float s = shade (quads[i].normal);
      const float *c = face_rgb[quads[i].colour];
      for (int k = 0; k < 6; k++)
        {
          float *o = v + (i * 6 + k) * 6;
          for (int j = 0; j < 3; j++)
            {
              o[j] = quads[i].p[tri[k]][j];
              o[3 + j] = c[j] * s * (self->have ? 1.f : 0.5f);
            }
        }
    }
  RsMat4 view, proj, mvp;
  rs_scene_camera (aspect, &view, &proj);
  rs_mat4_mul (&proj, &view, &mvp);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LESS);
  glUseProgram (self->prog_body);
  glUniformMatrix4fv (glGetUniformLocation (self->prog_body, "mvp"), 1, GL_FALSE, mvp.m);
  glBufferData (GL_ARRAY_BUFFER, n * 6 * 6 * sizeof (float), v, GL_STREAM_DRAW);
  glVertexAttribPointer (0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof (float), (void *) 0);
  glVertexAttribPointer (1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof (float),
                         (void *) (3 * sizeof (float)));
  glDrawArrays (GL_TRIANGLES, 0, (GLsizei) (n * 6));
  g_free (v);
  glDisableVertexAttribArray (0);
  glDisableVertexAttribArray (1);
  glBindVertexArray (0);
  glUseProgram (0);
  return TRUE;
}

/* ---- cairo --------------------------------------------------------------- */

typedef struct {
  float depth;
  guint index;
} Order;

static int
cmp_far_first (const void *a, const void *b)
{
  float x = ((const Order *) a)->depth, y = ((const Order *) b)->depth;
  return x < y ? 1 : x > y ? -1 : 0;
}

static void
draw_backdrop (cairo_t *cr, double w, double h, const RsPalette *pal)
{
  RsMat4 view, proj;
  float aspect = h > 0 ? (float) (w / h) : 1;
  rs_scene_camera (aspect, &view, &proj);
  float hy = rs_scene_horizon_y (&view, &proj) * (float) h;

  /* sky, ground and a grid on it */
  cairo_pattern_t *sky = cairo_pattern_create_linear (0, 0, 0, hy);
  cairo_pattern_add_color_stop_rgb (sky, 0, pal->sky.red * 0.55, pal->sky.green * 0.55,
                                    pal->sky.blue * 0.55);
  cairo_pattern_add_color_stop_rgb (sky, 1, pal->sky.red, pal->sky.green, pal->sky.blue);
  cairo_rectangle (cr, 0, 0, w, hy);
  cairo_set_source (cr, sky);
  cairo_fill (cr);
  cairo_pattern_destroy (sky);
  gdk_cairo_set_source_rgba (cr, &pal->ground);
  cairo_rectangle (cr, 0, hy, w, h - hy);
  cairo_fill (cr);
  cairo_set_line_width (cr, 1);
  cairo_set_source_rgba (cr, 1, 1, 1, 0.18);
  for (int k = -12; k <= 12; k++)
    for (int dir = 0; dir < 2; dir++)
      {
        /* lines of constant x (north-south) and constant z (east-west) */
        float a[3] = { (float) k, RS_SCENE_GROUND_Y, 4 },
              b[3] = { (float) k, RS_SCENE_GROUND_Y, -30 };
        if (dir)
          a[0] = -12, b[0] = 12, a[2] = b[2] = (float) (k - 9) * 1.5f + 4.5f;
        float ax, ay, bx, by;
        if (!rs_scene_project (&view, &proj, a, &ax, &ay, NULL)
            || !rs_scene_project (&view, &proj, b, &bx, &by, NULL))
          continue;
        cairo_move_to (cr, ax * w, ay * h);
        cairo_line_to (cr, bx * w, by * h);
      }
  cairo_stroke (cr);
}

static void
draw_rig (RsAttitudeView *self, cairo_t *cr, double w, double h)
{
  RsMat4 view, proj;
  float aspect = h > 0 ? (float) (w / h) : 1;
  rs_scene_camera (aspect, &view, &proj);

  /* the rig: back faces dropped, the rest far to near */
  RsSceneQuad quads[RS_SCENE_MAX_QUADS];
  Order order[RS_SCENE_MAX_QUADS];
  guint n = rs_scene_rig (self->have ? self->q : identity_q, quads), m = 0;
  float eye[3], rays[4][3];
  rs_scene_corner_rays (aspect, eye, rays);
  for (guint i = 0; i < n; i++)
    {
      float c[3] = { 0, 0, 0 };
      for (int k = 0; k < 4; k++)
        for (int j = 0; j < 3; j++)
          c[j] += quads[i].p[k][j] / 4;
      float to_eye[3] = { eye[0] - c[0], eye[1] - c[1], eye[2] - c[2] };
      if (to_eye[0] * quads[i].normal[0] + to_eye[1] * quads[i].normal[1]
              + to_eye[2] * quads[i].normal[2]
          <= 0)
        continue;
      order[m].depth
          = sqrtf (to_eye[0] * to_eye[0] + to_eye[1] * to_eye[1] + to_eye[2] * to_eye[2]);
      order[m++].index = i;
    }
  qsort (order, m, sizeof *order, cmp_far_first);
  for (guint k = 0; k < m; k++)
    {
      const RsSceneQuad *q = &quads[order[k].index];
      gboolean ok = TRUE;
      for (int c = 0; c < 4 && ok; c++)
        {
          float sx, sy;
          ok = rs_scene_project (&view, &proj, q->p[c], &sx, &sy, NULL);
          if (c == 0)
            cairo_move_to (cr, sx * w, sy * h);
          else
            cairo_line_to (cr, sx * w, sy * h);
        }
      cairo_close_path (cr);
      if (!ok)
        {
          cairo_new_path (cr);
          continue;
        }
      float s = shade (q->normal) * (self->have ? 1.f : 0.5f);
      const float *col = face_rgb[q->colour];
      cairo_set_source_rgb (cr, col[0] * s, col[1] * s, col[2] * s);
      cairo_fill_preserve (cr);
      cairo_set_source_rgba (cr, 0, 0, 0, 0.25);
      cairo_stroke (cr);
    }
}

/* The backdrop as an image, drawn again only for a new size or palette. */
static GskRenderNode *
backdrop_node (RsAttitudeView *self, double w, double h, const RsPalette *pal)
{
  int iw = (int) ceil (w), ih = (int) ceil (h);
  int scale = MAX (1, gtk_widget_get_scale_factor (GTK_WIDGET (self)));
  if (self->backdrop && self->backdrop_w == iw && self->backdrop_h == ih
      && self->backdrop_scale == scale && gdk_rgba_equal (&self->backdrop_sky, &pal->sky)
      && gdk_rgba_equal (&self->backdrop_ground, &pal->ground))
    return self->backdrop;
  g_clear_pointer (&self->backdrop, gsk_render_node_unref);
  cairo_surface_t *img
      = cairo_image_surface_create (CAIRO_FORMAT_RGB24, MAX (1, iw * scale), MAX (1, ih * scale));
  cairo_surface_set_device_scale (img, scale, scale);
  cairo_t *cr = cairo_create (img);
  draw_backdrop (cr, w, h, pal);
  cairo_destroy (cr);
  self->backdrop = rs_image_node_new (img, &GRAPHENE_RECT_INIT (0, 0, (float) iw, (float) ih));
  cairo_surface_destroy (img);
  self->backdrop_w = iw;
  self->backdrop_h = ih;
  self->backdrop_scale = scale;
  self->backdrop_sky = pal->sky;
  self->backdrop_ground = pal->ground;
  return self->backdrop;
}

/* ---- widget -------------------------------------------------------------- */

/* GTK's cairo renderer (rigscope picks it on software GL) would read the
 * GL area's pixels back at every frame: there the scene is drawn with
 * cairo, its fixed backdrop kept as an image. */
static void
rs_attitude_view_realize (GtkWidget *widget)
{
  RsAttitudeView *self = RS_ATTITUDE_VIEW (widget);
  GTK_WIDGET_CLASS (rs_attitude_view_parent_class)->realize (widget);
  GtkNative *native = gtk_widget_get_native (widget);
  GskRenderer *renderer = native ? gtk_native_get_renderer (native) : NULL;
  if (self->gl_area && renderer && GSK_IS_CAIRO_RENDERER (renderer))
    {
      gtk_widget_unparent (self->gl_area);
      self->gl_area = NULL;
      update_backend (self);
    }
}

static void
format_readout (RsAttitudeView *self, char *buf, gsize len)
{
  if (self->have)
    g_snprintf (buf, len, "roll %+.1f°   pitch %+.1f°   yaw %.1f°", self->roll * 180 / G_PI,
                self->pitch * 180 / G_PI, fmod (self->yaw * 180 / G_PI + 360, 360));
  else
    g_snprintf (buf, len, "no attitude yet");
}

static void
readout (RsAttitudeView *self, GtkSnapshot *snapshot, double w, double h)
{
  format_readout (self, self->readout, sizeof self->readout);
  pango_layout_set_text (self->layout, self->readout, -1);
  int tw, th;
  pango_layout_get_pixel_size (self->layout, &tw, &th);
  GdkRGBA shadow = { 0, 0, 0, 0.45f }, white = { 1, 1, 1, 1 };
  gtk_snapshot_append_color (
      snapshot, &shadow, &GRAPHENE_RECT_INIT (0, (float) (h - th - 8), (float) w, (float) th + 8));
  gtk_snapshot_save (snapshot);
  gtk_snapshot_translate (snapshot,
                          &GRAPHENE_POINT_INIT ((float) ((w - tw) / 2), (float) (h - th - 4)));
  gtk_snapshot_append_layout (snapshot, self->layout, &white);
  gtk_snapshot_restore (snapshot);
}

static void
rs_attitude_view_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  RsAttitudeView *self = RS_ATTITUDE_VIEW (widget);
  double w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  if (self->gl_area && !self->gl_error)
    gtk_widget_snapshot_child (widget, self->gl_area, snapshot);
  else
    {
      RsPalette pal;
      rs_palette_for_widget (widget, &pal);
      gtk_snapshot_append_node (snapshot, backdrop_node (self, w, h, &pal));
      cairo_t *cr
          = gtk_snapshot_append_cairo (snapshot, &GRAPHENE_RECT_INIT (0, 0, (float) w, (float) h));
      draw_rig (self, cr, w, h);
      cairo_destroy (cr);
    }
  readout (self, snapshot, w, h);
  memcpy (self->drawn_q, self->q, sizeof self->drawn_q);
}

static void
rs_attitude_view_measure (GtkWidget *w, GtkOrientation o, int for_size, int *min, int *nat,
                          int *min_base, int *nat_base)
{
  *min = 160;
  *nat = o == GTK_ORIENTATION_HORIZONTAL ? 360 : 260;
}

static void
rs_attitude_view_size_allocate (GtkWidget *w, int width, int height, int baseline)
{
  RsAttitudeView *self = RS_ATTITUDE_VIEW (w);
  if (self->gl_area)
    gtk_widget_allocate (self->gl_area, width, height, baseline, NULL);
}

static void
rs_attitude_view_dispose (GObject *obj)
{
  RsAttitudeView *self = RS_ATTITUDE_VIEW (obj);
  g_clear_handle_id (&self->fallback_idle, g_source_remove);
  if (self->gl_area)
    {
      gtk_widget_unparent (self->gl_area);
      self->gl_area = NULL;
    }
  g_clear_object (&self->layout);
  g_clear_pointer (&self->backdrop, gsk_render_node_unref);
  G_OBJECT_CLASS (rs_attitude_view_parent_class)->dispose (obj);
}

static void
rs_attitude_view_finalize (GObject *obj)
{
  g_free (RS_ATTITUDE_VIEW (obj)->gl_error);
  G_OBJECT_CLASS (rs_attitude_view_parent_class)->finalize (obj);
}

static void
rs_attitude_view_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsAttitudeView *self = RS_ATTITUDE_VIEW (obj);
  switch (id)
    {
    case PROP_ROLL: g_value_set_double (value, self->roll); break;
    case PROP_PITCH: g_value_set_double (value, self->pitch); break;
    case PROP_YAW: g_value_set_double (value, self->yaw); break;
    case PROP_BACKEND: g_value_set_string (value, self->backend); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_attitude_view_class_init (RsAttitudeViewClass *klass)
{
  GObjectClass *oc = G_OBJECT_CLASS (klass);
  GtkWidgetClass *wc = GTK_WIDGET_CLASS (klass);
  oc->dispose = rs_attitude_view_dispose;
  oc->finalize = rs_attitude_view_finalize;
  oc->get_property = rs_attitude_view_get_property;
  const GParamFlags ro = G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS;
  /* the attitude shown, radians as the estimator gives them (kept when
   * cleared) */
  props[PROP_ROLL] = g_param_spec_double ("roll", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0, ro);
  props[PROP_PITCH] = g_param_spec_double ("pitch", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0, ro);
  props[PROP_YAW] = g_param_spec_double ("yaw", NULL, NULL, -G_MAXDOUBLE, G_MAXDOUBLE, 0, ro);
  /* how it is drawn now: "gl" or "cairo" */
  props[PROP_BACKEND] = g_param_spec_string ("backend", NULL, NULL, "gl", ro);
  g_object_class_install_properties (oc, N_PROPS, props);
  wc->snapshot = rs_attitude_view_snapshot;
  wc->measure = rs_attitude_view_measure;
  wc->size_allocate = rs_attitude_view_size_allocate;
  wc->realize = rs_attitude_view_realize;
  gtk_widget_class_set_css_name (wc, "rs-attitude-view");
}

static void
rs_attitude_view_init (RsAttitudeView *self)
{
  self->q[0] = 1;
  self->layout = gtk_widget_create_pango_layout (GTK_WIDGET (self), NULL);
  self->gl_area = gtk_gl_area_new ();
  gtk_gl_area_set_has_depth_buffer (GTK_GL_AREA (self->gl_area), TRUE);
  gtk_gl_area_set_auto_render (GTK_GL_AREA (self->gl_area), FALSE);
  g_signal_connect_after (self->gl_area, "realize", G_CALLBACK (on_gl_realize), self);
  g_signal_connect (self->gl_area, "unrealize", G_CALLBACK (on_gl_unrealize), self);
  g_signal_connect (self->gl_area, "render", G_CALLBACK (on_gl_render), self);
  gtk_widget_set_parent (self->gl_area, GTK_WIDGET (self));
  self->backend = "gl";
  gtk_accessible_update_property (GTK_ACCESSIBLE (self), GTK_ACCESSIBLE_PROPERTY_LABEL, "Attitude",
                                  -1);
}

GtkWidget *
rs_attitude_view_new (void)
{
  return g_object_new (RS_TYPE_ATTITUDE_VIEW, NULL);
}

static void
redraw (RsAttitudeView *self)
{
  if (self->gl_area)
    gtk_gl_area_queue_render (GTK_GL_AREA (self->gl_area));
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
rs_attitude_view_set_attitude (RsAttitudeView *self, const double q[4], double roll, double pitch,
                               double yaw)
{
  g_return_if_fail (RS_IS_ATTITUDE_VIEW (self));
  gboolean had = self->have;
  for (int i = 0; i < 4; i++)
    self->q[i] = q[i];
  GObject *obj = G_OBJECT (self);
  g_object_freeze_notify (obj);
  if (roll != self->roll)
    {
      self->roll = roll;
      g_object_notify_by_pspec (obj, props[PROP_ROLL]);
    }
  if (pitch != self->pitch)
    {
      self->pitch = pitch;
      g_object_notify_by_pspec (obj, props[PROP_PITCH]);
    }
  if (yaw != self->yaw)
    {
      self->yaw = yaw;
      g_object_notify_by_pspec (obj, props[PROP_YAW]);
    }
  g_object_thaw_notify (obj);
  self->have = TRUE;
  /* drawn again only when it moved: by a tenth of a degree (a fraction
   * of a pixel at the axes' tips) or in the readout's last digit */
  double dot = 0;
  for (int i = 0; i < 4; i++)
    dot += q[i] * self->drawn_q[i];
  double turned = 2 * acos (MIN (1.0, fabs (dot)));
  char text[sizeof self->readout];
  format_readout (self, text, sizeof text);
  if (!had || turned > 0.1 * G_PI / 180 || strcmp (text, self->readout) != 0)
    redraw (self);
}

void
rs_attitude_view_clear (RsAttitudeView *self)
{
  g_return_if_fail (RS_IS_ATTITUDE_VIEW (self));
  self->have = FALSE;
  redraw (self);
}
