/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_af_airframe: a measured airframe, put together from the parts file
 * (mass and inertia, frame, arm length), the motor-test fits (C_R, ϖ_b,
 * c_T, c_M, T_m) and, for what neither gives, the seed lesson's values;
 * written as the airframe JSON the model loads (docs/model.md,
 * `rigscope-cli model --airframe`).
 */
#pragma once

#include <stdbool.h>

#include "rs_af_inertia.h"
#include "rs_af_io.h"
#include "rs_airframe.h" /* the model's airframe */
#include "rs_strbuf.h"

typedef enum {
  RS_AF_FROM_FITS,   /* a motor-test fits file */
  RS_AF_FROM_PARTS,  /* the parts file's "propulsion" section */
  RS_AF_FROM_DEFAULT /* the seed lesson's airframe (not measured) */
} rs_af_origin;

typedef struct {
  char name[64];
  rs_af_frame frame;
  unsigned rotors;
  double arm;            /* m */
  double mass;           /* kg */
  double J[3];           /* kg m² */
  rs_af_propulsion prop; /* every value set */
  rs_af_origin origin[RS_AF_PARAMS];
  double hover_throttle; /* σ* = (sqrt(m g / (n c_T)) - ϖ_b) / C_R, the model's g */
  rs_af_inertia inertia; /* the parts' shares */
  rs_airframe model;     /* the same as the model's airframe (its defaults for the rest:
                            g, drag, throttle range) */
} rs_af_airframe;

/* The model's default (the seed lesson's) propulsion values, used where
 * nothing was measured (000_…: C_R 1148, ϖ_b -141.4, c_T 1.105e-5,
 * c_M 1.779e-7; T_m 0.062 s from 004_…; the model's J_RP). */
void rs_af_lesson_propulsion(rs_af_propulsion *p);

/* Combine. fitted: the fits files' values (NaN where not fitted). A value
 * in both the parts file and the fits is an error, as is an airframe that
 * cannot hover (σ* >= 1) or that the model refuses (rs_airframe_check). */
rs_af_status rs_af_airframe_build(const rs_af_parts_file *parts, const rs_af_propulsion *fitted,
                                  rs_af_airframe *out, rs_error *err);

/* The airframe JSON (pretty, one object). */
bool rs_af_airframe_write(rs_strbuf *out, const rs_af_airframe *af);

const char *rs_af_origin_name(rs_af_origin o); /* "fit", "parts file", "default, not measured" */
