/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsReplaySource: a recorded session played back as an RsSource
 * (rs-source.h): seek by time, play and pause at 0.1× to 50×, step sample
 * by sample. It opens paused at t = 0; play() starts the clock, which runs
 * on the owner context's monotonic time (so a speed is accurate however
 * often the main loop wakes), and emits the samples whose t the clock has
 * passed, about every 20 ms. At the end the state becomes ENDED.
 */
#pragma once

#include "rs-store.h"

G_BEGIN_DECLS

#define RS_TYPE_REPLAY_SOURCE (rs_replay_source_get_type())
G_DECLARE_FINAL_TYPE(RsReplaySource, rs_replay_source, RS, REPLAY_SOURCE, GObject)

#define RS_REPLAY_SPEED_MIN 0.1
#define RS_REPLAY_SPEED_MAX 50.0

/* Replay session of store (which it keeps a reference to). NULL with
 * RS_STORE_ERROR_NOT_FOUND when there is no such session. */
RsReplaySource *rs_replay_source_new(RsStore *store, gint64 session, GError **error);

/* The session's description (owned by the source). */
const RsSessionInfo *rs_replay_source_get_info(RsReplaySource *self);

G_END_DECLS
