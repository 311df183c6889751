/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rig-sim's command line. */
#ifndef RIG_OPTS_H
#define RIG_OPTS_H

#include "board.h"

typedef struct {
  rig_board_cfg board;
  double speed;    /* simulated s per wall s; 0: as fast as possible */
  double duration; /* s; <= 0: until stopped */
  const char *link, *replug_link;
  const char *capture, *truth, *stats;
  double truth_rate;
  const char *uplink_file;
  double uplink_at;
  double unplug_every, unplug_for;
  const char *radio_set; /* the ground radio's SET: low while this file exists */
  int quiet;
  int outlive_parent; /* not stopped when the parent process ends */
} rig_opts;

/* 0 ok, 1 --help printed, 2 usage error (message printed) */
int rig_opts_parse(rig_opts *o, int argc, char **argv, const char *default_fw);
void rig_opts_usage(FILE *f, const char *default_fw);

#endif
