/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-session-list.h"

/* ---- one row ---------------------------------------------------------------- */

#define RS_TYPE_SESSION_ITEM (rs_session_item_get_type ())
G_DECLARE_FINAL_TYPE (RsSessionItem, rs_session_item, RS, SESSION_ITEM, GObject)

struct _RsSessionItem {
  GObject parent_instance;
  gint64 id;
  char *date, *duration, *port, *notes, *size;
};

G_DEFINE_FINAL_TYPE (RsSessionItem, rs_session_item, G_TYPE_OBJECT)

static void
rs_session_item_finalize (GObject *obj)
{
  RsSessionItem *s = RS_SESSION_ITEM (obj);
  g_free (s->date);
  g_free (s->duration);
  g_free (s->port);
  g_free (s->notes);
  g_free (s->size);
  G_OBJECT_CLASS (rs_session_item_parent_class)->finalize (obj);
}

static void
rs_session_item_class_init (RsSessionItemClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = rs_session_item_finalize;
}

static void
rs_session_item_init (RsSessionItem *s)
{
}

static char *
format_duration (double s)
{
  if (!(s > 0))
    return g_strdup ("—");
  int t = (int) s;
  if (t >= 3600)
    return g_strdup_printf ("%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  return g_strdup_printf ("%d:%02d.%d", t / 60, t % 60, (int) ((s - t) * 10));
}

static RsSessionItem *
item_new (const RsSessionInfo *info)
{
  RsSessionItem *s = g_object_new (RS_TYPE_SESSION_ITEM, NULL);
  s->id = info->id;
  g_autoptr (GDateTime) dt = g_date_time_new_from_unix_local (info->start_us / G_USEC_PER_SEC);
  s->date = dt ? g_date_time_format (dt, "%Y-%m-%d %H:%M:%S") : g_strdup ("?");
  s->duration = format_duration (info->duration_s);
  if (!info->end_us && g_strcmp0 (info->origin, "live") == 0)
    {
      char *d = g_strconcat (s->duration, " (open)", NULL);
      g_free (s->duration);
      s->duration = d;
    }
  s->port = g_strdup (info->port ? info->port : "");
  s->notes = g_strdup (info->notes ? info->notes : "");
  g_autofree char *bytes = g_format_size ((guint64) MAX (info->raw_bytes, 0));
  s->size = g_strdup_printf ("%s, %" G_GINT64_FORMAT " frames", bytes, info->frames);
  return s;
}

static const char *
item_text (RsSessionItem *s, const char *column)
{
  if (g_str_equal (column, "date"))
    return s->date;
  if (g_str_equal (column, "duration"))
    return s->duration;
  if (g_str_equal (column, "port"))
    return s->port;
  if (g_str_equal (column, "notes"))
    return s->notes;
  if (g_str_equal (column, "size"))
    return s->size;
  return "";
}

/* ---- the list ---------------------------------------------------------------- */

struct _RsSessionList {
  GtkWidget parent_instance;
  GtkWidget *box, *scroll, *view, *empty_label, *stack;
  GtkWidget *undo_bar, *undo_label, *undo_button;
  GListStore *store;
  GtkSingleSelection *selection;
  char *db_path;
  gboolean quiet;
  /* a deletion waiting out its undo delay: the row, where it was, the timer */
  RsSessionItem *pending;
  guint pending_pos, undo_timer;
};

G_DEFINE_FINAL_TYPE (RsSessionList, rs_session_list, GTK_TYPE_WIDGET)

enum { SIG_ACTIVATED, SIG_REMOVED, N_SIGNALS };
static guint signals[N_SIGNALS];

enum { PROP_0, PROP_UNDO_TEXT, N_PROPS };
static GParamSpec *props[N_PROPS];

/* The undo bar says when it shows, hides or says something else: the
 * list's "undo-text" with it. */
static void
on_undo_bar_changed (GObject *w, GParamSpec *pspec, RsSessionList *self)
{
  if (w == G_OBJECT (self->undo_label) && !gtk_widget_get_visible (self->undo_bar))
    return;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_UNDO_TEXT]);
}

static const char *
undo_text (RsSessionList *self)
{
  return self->undo_bar && gtk_widget_get_visible (self->undo_bar)
             ? gtk_label_get_text (GTK_LABEL (self->undo_label))
             : NULL;
}

/* The selected session's id, 0 when none. */
static gint64
selected_id (RsSessionList *self)
{
  RsSessionItem *s = gtk_single_selection_get_selected_item (self->selection);
  return s ? s->id : 0;
}

/* What the list tells the user for RS_SESSION_LIST_UNDO_S after a
 * deletion (with Undo), or after a deletion that failed (without). */
static void
show_undo_bar (RsSessionList *self, const char *text, gboolean can_undo)
{
  gtk_label_set_text (GTK_LABEL (self->undo_label), text);
  gtk_widget_set_visible (self->undo_button, can_undo);
  gtk_widget_set_visible (self->undo_bar, TRUE);
}

static void update_empty (RsSessionList *self);

static void
setup_label (GtkSignalListItemFactory *f, GtkListItem *li, gpointer data)
{
  GtkWidget *l = gtk_label_new (NULL);
  gtk_label_set_xalign (GTK_LABEL (l), 0);
  gtk_label_set_ellipsize (GTK_LABEL (l), PANGO_ELLIPSIZE_END);
  gtk_list_item_set_child (li, l);
}

static void
bind_label (GtkSignalListItemFactory *f, GtkListItem *li, gpointer column)
{
  RsSessionItem *s = gtk_list_item_get_item (li);
  gtk_label_set_text (GTK_LABEL (gtk_list_item_get_child (li)), item_text (s, column));
}

static void
add_column (RsSessionList *self, const char *title, const char *column, gboolean expand)
{
  GtkListItemFactory *f = gtk_signal_list_item_factory_new ();
  g_signal_connect (f, "setup", G_CALLBACK (setup_label), NULL);
  g_signal_connect (f, "bind", G_CALLBACK (bind_label), (gpointer) column);
  GtkColumnViewColumn *c = gtk_column_view_column_new (title, f);
  gtk_column_view_column_set_expand (c, expand);
  gtk_column_view_column_set_resizable (c, TRUE);
  gtk_column_view_append_column (GTK_COLUMN_VIEW (self->view), c);
  g_object_unref (c);
}

static void
on_selected (GObject *sel, GParamSpec *ps, RsSessionList *self)
{
  if (self->quiet)
    return;
  RsSessionItem *s = gtk_single_selection_get_selected_item (self->selection);
  if (s)
    g_signal_emit (self, signals[SIG_ACTIVATED], 0, s->id);
}

static void
rs_session_list_dispose (GObject *obj)
{
  RsSessionList *self = RS_SESSION_LIST (obj);
  /* the user asked for it: a pending deletion is carried out */
  if (self->pending)
    rs_session_list_finish_delete (self, NULL);
  g_clear_handle_id (&self->undo_timer, g_source_remove);
  g_clear_pointer (&self->box, gtk_widget_unparent);
  self->undo_bar = self->undo_label = self->undo_button = NULL; /* went with the box */
  g_clear_object (&self->store);
  g_clear_pointer (&self->db_path, g_free);
  G_OBJECT_CLASS (rs_session_list_parent_class)->dispose (obj);
}

static void
rs_session_list_get_property (GObject *obj, guint id, GValue *value, GParamSpec *pspec)
{
  RsSessionList *self = RS_SESSION_LIST (obj);
  switch (id)
    {
    case PROP_UNDO_TEXT: g_value_set_string (value, undo_text (self)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (obj, id, pspec);
    }
}

static void
rs_session_list_class_init (RsSessionListClass *klass)
{
  G_OBJECT_CLASS (klass)->dispose = rs_session_list_dispose;
  G_OBJECT_CLASS (klass)->get_property = rs_session_list_get_property;
  /* the undo bar's text, NULL while it is hidden */
  props[PROP_UNDO_TEXT]
      = g_param_spec_string ("undo-text", NULL, NULL, NULL,
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (G_OBJECT_CLASS (klass), N_PROPS, props);
  gtk_widget_class_set_layout_manager_type (GTK_WIDGET_CLASS (klass), GTK_TYPE_BIN_LAYOUT);
  signals[SIG_ACTIVATED] = g_signal_new ("activated", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                         0, NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_INT64);
  signals[SIG_REMOVED] = g_signal_new ("removed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0,
                                       NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_INT64);
}

static gboolean
on_delete_key (GtkWidget *w, GVariant *args, gpointer data)
{
  RsSessionList *self = RS_SESSION_LIST (w);
  gint64 id = selected_id (self);
  g_autoptr (GError) err = NULL;
  if (id > 0 && !rs_session_list_delete (self, id, &err))
    show_undo_bar (self, err->message, FALSE);
  return TRUE;
}

static void
on_undo_clicked (GtkButton *b, RsSessionList *self)
{
  rs_session_list_undo_delete (self);
}

static void
rs_session_list_init (RsSessionList *self)
{
  self->store = g_list_store_new (RS_TYPE_SESSION_ITEM);
  self->selection = gtk_single_selection_new (G_LIST_MODEL (g_object_ref (self->store)));
  gtk_single_selection_set_autoselect (self->selection, FALSE);
  gtk_single_selection_set_can_unselect (self->selection, TRUE);
  g_signal_connect (self->selection, "notify::selected", G_CALLBACK (on_selected), self);
  self->view = gtk_column_view_new (GTK_SELECTION_MODEL (self->selection));
  gtk_column_view_set_show_row_separators (GTK_COLUMN_VIEW (self->view), TRUE);
  add_column (self, "Date", "date", FALSE);
  add_column (self, "Duration", "duration", FALSE);
  add_column (self, "Port", "port", FALSE);
  add_column (self, "Notes", "notes", TRUE);
  add_column (self, "Size", "size", FALSE);
  self->scroll = gtk_scrolled_window_new ();
  gtk_scrolled_window_set_child (GTK_SCROLLED_WINDOW (self->scroll), self->view);
  self->empty_label = gtk_label_new ("");
  gtk_label_set_wrap (GTK_LABEL (self->empty_label), TRUE);
  gtk_widget_add_css_class (self->empty_label, "dim-label");
  self->stack = gtk_stack_new ();
  gtk_widget_set_vexpand (self->stack, TRUE);
  gtk_stack_add_named (GTK_STACK (self->stack), self->scroll, "list");
  gtk_stack_add_named (GTK_STACK (self->stack), self->empty_label, "empty");

  /* "Session 3 deleted. Undo", under the list */
  self->undo_bar = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 8);
  gtk_widget_set_margin_start (self->undo_bar, 6);
  gtk_widget_set_margin_end (self->undo_bar, 6);
  self->undo_label = gtk_label_new ("");
  gtk_label_set_xalign (GTK_LABEL (self->undo_label), 0);
  gtk_label_set_wrap (GTK_LABEL (self->undo_label), TRUE);
  gtk_widget_set_hexpand (self->undo_label, TRUE);
  self->undo_button = gtk_button_new_with_mnemonic ("_Undo");
  gtk_widget_set_tooltip_text (self->undo_button, "Bring the session back (it is kept until "
                                                  "this bar goes)");
  g_signal_connect (self->undo_button, "clicked", G_CALLBACK (on_undo_clicked), self);
  gtk_box_append (GTK_BOX (self->undo_bar), self->undo_label);
  gtk_box_append (GTK_BOX (self->undo_bar), self->undo_button);
  gtk_widget_set_visible (self->undo_bar, FALSE);
  g_signal_connect (self->undo_bar, "notify::visible", G_CALLBACK (on_undo_bar_changed), self);
  g_signal_connect (self->undo_label, "notify::label", G_CALLBACK (on_undo_bar_changed), self);

  self->box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 2);
  gtk_box_append (GTK_BOX (self->box), self->stack);
  gtk_box_append (GTK_BOX (self->box), self->undo_bar);
  gtk_widget_set_parent (self->box, GTK_WIDGET (self));

  /* Delete removes the selected session (with undo) */
  GtkEventController *keys = gtk_shortcut_controller_new ();
  gtk_shortcut_controller_add_shortcut (
      GTK_SHORTCUT_CONTROLLER (keys),
      gtk_shortcut_new (gtk_keyval_trigger_new (GDK_KEY_Delete, 0),
                        gtk_callback_action_new (on_delete_key, NULL, NULL)));
  gtk_widget_add_controller (GTK_WIDGET (self), keys);
}

gboolean
rs_session_list_load (RsSessionList *self, const char *db_path, GError **error)
{
  g_free (self->db_path);
  self->db_path = g_strdup (db_path);
  self->quiet = TRUE;
  g_list_store_remove_all (self->store);
  self->quiet = FALSE;
  g_autofree char *path = rs_store_resolve_path (db_path);
  gboolean ok = TRUE;
  if (g_file_test (path, G_FILE_TEST_EXISTS))
    {
      g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_READ_ONLY, error);
      g_autoptr (GPtrArray) list = store ? rs_store_list_sessions (store, error) : NULL;
      ok = list != NULL;
      for (guint i = list ? list->len : 0; i-- > 0;)
        {
          const RsSessionInfo *info = g_ptr_array_index (list, i);
          if (self->pending && info->id == self->pending->id)
            continue; /* deleted, waiting for its undo delay */
          g_autoptr (RsSessionItem) item = item_new (info);
          g_list_store_append (self->store, item);
        }
    }
  update_empty (self);
  return ok;
}

static void
update_empty (RsSessionList *self)
{
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  /* say which library is empty, or not there yet (a mistyped --db) */
  g_autofree char *empty = g_strdup_printf (
      g_file_test (path, G_FILE_TEST_EXISTS)
          ? "No recorded sessions yet in %s: connect to the rig and press Record, or run "
            "'rigscope-cli record'."
          : "There is no library at %s yet: connect to the rig and press Record to start it, "
            "or open another with --db FILE.",
      path);
  gtk_label_set_text (GTK_LABEL (self->empty_label), empty);
  gtk_stack_set_visible_child_name (
      GTK_STACK (self->stack),
      g_list_model_get_n_items (G_LIST_MODEL (self->store)) ? "list" : "empty");
}

guint
rs_session_list_get_n (RsSessionList *self)
{
  return g_list_model_get_n_items (G_LIST_MODEL (self->store));
}

const char *
rs_session_list_get_empty_text (RsSessionList *self)
{
  return gtk_label_get_text (GTK_LABEL (self->empty_label));
}

gint64
rs_session_list_get_id (RsSessionList *self, guint i)
{
  g_autoptr (RsSessionItem) s = g_list_model_get_item (G_LIST_MODEL (self->store), i);
  return s ? s->id : 0;
}

void
rs_session_list_select (RsSessionList *self, gint64 id)
{
  self->quiet = TRUE;
  for (guint i = 0; i < rs_session_list_get_n (self); i++)
    if (rs_session_list_get_id (self, i) == id)
      gtk_single_selection_set_selected (self->selection, i);
  self->quiet = FALSE;
}

gboolean
rs_session_list_set_notes (RsSessionList *self, gint64 id, const char *notes, GError **error)
{
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_NO_CREATE, error);
  if (!store || !rs_store_set_session_notes (store, id, notes, error))
    return FALSE;
  for (guint i = 0; i < rs_session_list_get_n (self); i++)
    {
      g_autoptr (RsSessionItem) s = g_list_model_get_item (G_LIST_MODEL (self->store), i);
      if (s->id == id)
        {
          g_free (s->notes);
          s->notes = g_strdup (notes);
          /* rebind the row */
          g_list_store_splice (self->store, i, 1, (gpointer *) &s, 1);
        }
    }
  return TRUE;
}

/* ---- deleting, with undo ----------------------------------------------------- */

static gboolean
on_undo_timeout (gpointer data)
{
  RsSessionList *self = data;
  self->undo_timer = 0;
  if (self->pending)
    {
      g_autoptr (GError) err = NULL;
      if (!rs_session_list_finish_delete (self, &err))
        {
          show_undo_bar (self, err->message, FALSE);
          self->undo_timer = g_timeout_add_seconds (RS_SESSION_LIST_UNDO_S, on_undo_timeout, self);
        }
    }
  else
    gtk_widget_set_visible (self->undo_bar, FALSE);
  return G_SOURCE_REMOVE;
}

gboolean
rs_session_list_delete (RsSessionList *self, gint64 id, GError **error)
{
  g_return_val_if_fail (RS_IS_SESSION_LIST (self), FALSE);
  /* one waits at a time: the one before goes now */
  if (self->pending && !rs_session_list_finish_delete (self, error))
    return FALSE;
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_NO_CREATE, error);
  if (!store)
    return FALSE;
  if (rs_store_session_is_recording (store, id))
    {
      g_set_error (error, RS_STORE_ERROR, RS_STORE_ERROR_BUSY,
                   "Session %" G_GINT64_FORMAT " is being recorded: stop the recording before "
                   "deleting it.",
                   id);
      return FALSE;
    }
  for (guint i = 0; i < rs_session_list_get_n (self); i++)
    {
      RsSessionItem *s = g_list_model_get_item (G_LIST_MODEL (self->store), i);
      if (s->id != id)
        {
          g_object_unref (s);
          continue;
        }
      self->pending = s;
      self->pending_pos = i;
      self->quiet = TRUE;
      g_list_store_remove (self->store, i);
      self->quiet = FALSE;
      update_empty (self);
      g_autofree char *text = g_strdup_printf ("Session %" G_GINT64_FORMAT " (%s, %s) deleted.", id,
                                               s->date, s->duration);
      show_undo_bar (self, text, TRUE);
      g_clear_handle_id (&self->undo_timer, g_source_remove);
      self->undo_timer = g_timeout_add_seconds (RS_SESSION_LIST_UNDO_S, on_undo_timeout, self);
      g_signal_emit (self, signals[SIG_REMOVED], 0, id);
      return TRUE;
    }
  g_set_error (error, RS_STORE_ERROR, RS_STORE_ERROR_NOT_FOUND,
               "There is no session %" G_GINT64_FORMAT " in the list.", id);
  return FALSE;
}

gboolean
rs_session_list_undo_delete (RsSessionList *self)
{
  g_return_val_if_fail (RS_IS_SESSION_LIST (self), FALSE);
  if (!self->pending)
    return FALSE;
  RsSessionItem *s = g_steal_pointer (&self->pending);
  guint pos = MIN (self->pending_pos, rs_session_list_get_n (self));
  self->quiet = TRUE;
  g_list_store_insert (self->store, pos, s);
  self->quiet = FALSE;
  g_object_unref (s);
  update_empty (self);
  g_clear_handle_id (&self->undo_timer, g_source_remove);
  gtk_widget_set_visible (self->undo_bar, FALSE);
  return TRUE;
}

gboolean
rs_session_list_finish_delete (RsSessionList *self, GError **error)
{
  g_return_val_if_fail (RS_IS_SESSION_LIST (self), FALSE);
  if (!self->pending)
    return TRUE;
  gint64 id = self->pending->id;
  g_autofree char *path = rs_store_resolve_path (self->db_path);
  g_autoptr (RsStore) store = rs_store_open (path, RS_STORE_OPEN_NO_CREATE, error);
  if (!store || !rs_store_delete_session (store, id, error))
    {
      /* not deleted: it comes back */
      rs_session_list_undo_delete (self);
      return FALSE;
    }
  g_clear_object (&self->pending);
  g_clear_handle_id (&self->undo_timer, g_source_remove);
  if (self->undo_bar)
    gtk_widget_set_visible (self->undo_bar, FALSE);
  return TRUE;
}
