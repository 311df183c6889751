/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-helpers.h"

#include <signal.h>

#ifndef RS_BUILD_ROOT
#define RS_BUILD_ROOT ""
#endif

static const struct {
  const char *name, *build_rel;
} helpers[] = {
  { "rig-sim", "firmware-arduino/sim/rig-sim" },
};

char *
rs_find_helper (const char *name, GError **error)
{
  g_autofree char *env_name = g_strdup_printf ("RIGSCOPE_%s", name);
  for (char *p = env_name; *p; p++)
    *p = *p == '-' ? '_' : g_ascii_toupper (*p);
  const char *env = g_getenv (env_name);
  if (env && g_file_test (env, G_FILE_TEST_IS_EXECUTABLE))
    return g_strdup (env);

  const char *rel = NULL;
  for (guint i = 0; i < G_N_ELEMENTS (helpers); i++)
    if (g_str_equal (helpers[i].name, name))
      rel = helpers[i].build_rel;
  /* a build tree: this program is <build>/gcs/ui/rigscope */
  g_autofree char *self_exe = g_file_read_link ("/proc/self/exe", NULL);
  if (self_exe && rel)
    {
      g_autofree char *ui_dir = g_path_get_dirname (self_exe);
      g_autofree char *build = g_build_filename (ui_dir, "..", "..", NULL);
      g_autofree char *cand = g_build_filename (build, rel, NULL);
      if (g_file_test (cand, G_FILE_TEST_IS_EXECUTABLE))
        return g_canonicalize_filename (cand, NULL);
      g_autofree char *sibling = g_build_filename (ui_dir, name, NULL);
      if (g_file_test (sibling, G_FILE_TEST_IS_EXECUTABLE))
        return g_steal_pointer (&sibling);
    }
  if (rel && *RS_BUILD_ROOT)
    {
      g_autofree char *cand = g_build_filename (RS_BUILD_ROOT, rel, NULL);
      if (g_file_test (cand, G_FILE_TEST_IS_EXECUTABLE))
        return g_steal_pointer (&cand);
    }
  char *on_path = g_find_program_in_path (name);
  if (on_path)
    return on_path;
  g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_FOUND,
               "%s was not found next to rigscope nor on PATH: build it (./dev build; the "
               "emulated board needs simavr and avr-gcc) or set %s to its path",
               name, env_name);
  return NULL;
}

/* ---- the emulated board -------------------------------------------------- */

struct _RsSim {
  GObject parent_instance;
  GSubprocess *proc;
  char *link;
  guint poll_id;
  GCancellable *cancel;
};

G_DEFINE_FINAL_TYPE (RsSim, rs_sim, G_TYPE_OBJECT)

enum { SIM_READY, SIM_EXITED, SIM_N_SIGNALS };
static guint sim_signals[SIM_N_SIGNALS];

static void
rs_sim_dispose (GObject *obj)
{
  RsSim *self = RS_SIM (obj);
  rs_sim_stop (self);
  g_clear_pointer (&self->link, g_free);
  G_OBJECT_CLASS (rs_sim_parent_class)->dispose (obj);
}

static void
rs_sim_class_init (RsSimClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_sim_dispose;
  sim_signals[SIM_READY] = g_signal_new ("ready", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0,
                                         NULL, NULL, NULL, G_TYPE_NONE, 0);
  sim_signals[SIM_EXITED] = g_signal_new ("exited", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0,
                                          NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_STRING);
}

static void
rs_sim_init (RsSim *self)
{
}

static gboolean
poll_link (gpointer data)
{
  RsSim *self = data;
  if (!g_file_test (self->link, G_FILE_TEST_EXISTS))
    return G_SOURCE_CONTINUE;
  self->poll_id = 0;
  g_signal_emit (self, sim_signals[SIM_READY], 0);
  return G_SOURCE_REMOVE;
}

static void
on_sim_exit (GObject *src, GAsyncResult *res, gpointer data)
{
  GSubprocess *proc = G_SUBPROCESS (src);
  g_autoptr (GError) err = NULL;
  g_subprocess_wait_finish (proc, res, &err);
  if (g_error_matches (err, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    return;
  RsSim *self = data;
  g_autofree char *why = NULL;
  if (g_subprocess_get_if_signaled (proc))
    why = g_strdup_printf ("The emulated rig stopped (signal %d)",
                           g_subprocess_get_term_sig (proc));
  else
    why = g_strdup_printf ("The emulated rig exited with status %d: run rig-sim in a terminal "
                           "to see why (is firmware.elf built?)",
                           g_subprocess_get_exit_status (proc));
  g_clear_object (&self->proc);
  g_clear_handle_id (&self->poll_id, g_source_remove);
  g_signal_emit (self, sim_signals[SIM_EXITED], 0, why);
}

RsSim *
rs_sim_start (const char *link, const char *scenario, const char *const *extra, GError **error)
{
  g_autofree char *exe = rs_find_helper ("rig-sim", error);
  if (!exe)
    return NULL;
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_ptr_array_add (argv, exe);
  g_ptr_array_add (argv, (gpointer) "--scenario");
  g_ptr_array_add (argv, (gpointer) scenario);
  g_ptr_array_add (argv, (gpointer) "--link");
  g_ptr_array_add (argv, (gpointer) link);
  g_ptr_array_add (argv, (gpointer) "--quiet");
  for (guint i = 0; extra && extra[i]; i++)
    g_ptr_array_add (argv, (gpointer) extra[i]);
  g_ptr_array_add (argv, NULL);
  /* a stale link from an earlier run would look ready at once */
  g_autoptr (GFile) lf = g_file_new_for_path (link);
  GFileInfo *fi = g_file_query_info (lf, G_FILE_ATTRIBUTE_STANDARD_IS_SYMLINK,
                                     G_FILE_QUERY_INFO_NOFOLLOW_SYMLINKS, NULL, NULL);
  if (fi && g_file_info_get_is_symlink (fi))
    g_file_delete (lf, NULL, NULL);
  g_clear_object (&fi);
  GSubprocess *proc
      = g_subprocess_newv ((const char *const *) argv->pdata, G_SUBPROCESS_FLAGS_NONE, error);
  if (!proc)
    return NULL;
  RsSim *self = g_object_new (RS_TYPE_SIM, NULL);
  self->proc = proc;
  self->link = g_strdup (link);
  self->cancel = g_cancellable_new ();
  g_subprocess_wait_async (proc, self->cancel, on_sim_exit, self);
  self->poll_id = g_timeout_add (100, poll_link, self);
  return self;
}

const char *
rs_sim_get_link (RsSim *self)
{
  return self->link;
}

void
rs_sim_stop (RsSim *self)
{
  g_clear_handle_id (&self->poll_id, g_source_remove);
  if (self->cancel)
    g_cancellable_cancel (self->cancel);
  g_clear_object (&self->cancel);
  if (self->proc)
    {
      g_subprocess_send_signal (self->proc, SIGTERM);
      /* reap it so no zombie is left; rig-sim exits at once on SIGTERM */
      g_subprocess_wait (self->proc, NULL, NULL);
      g_clear_object (&self->proc);
    }
}
