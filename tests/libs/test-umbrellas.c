/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Each library's umbrella header compiles on its own and with the others
 * (no name defined twice, nothing missing); with RS_TEST_CORE, the core's. */
#include "rs_af.h"
#include "rs_calibration.h"
#include "rs_common.h"
#include "rs_maths.h"
#include "rs_model.h"
#include "rs_proto.h"
#ifdef RS_TEST_CORE
#include "rs-core.h"
#endif

#include <stdio.h>

int main(void) {
  /* one name from each, so a header that compiled to nothing fails */
  rs_error e;
  rs_error_clear(&e);
  rs_calib c;
  rs_calib_init(&c, RS_CALIB_MAG);
  rs_airframe af;
  rs_airframe_default(&af);
  if (e.code != RS_ERR_NONE || c.kind != RS_CALIB_MAG || !rs_airframe_check(&af, &e) ||
      (int)RS_AF_OK != RS_ERR_NONE || RS_PROTO_VERSION < 1) {
    fprintf(stderr, "umbrellas: %s\n", e.message);
    return 1;
  }
  printf("umbrellas: compiled and linked\n");
  return 0;
}
