/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rs_error: setting, prefixing (also past the message's room) and clearing. */
#include <string.h>

#include "check.h"
#include "rs_csv.h"
#include "rs_error.h"

int main(void) {
  rs_error e;
  CHECK(!rs_error_set(&e, RS_ERR_INVALID, "the %s is %d", "gain", 7));
  CHECK(e.code == RS_ERR_INVALID && e.line == 0 && e.column == 0 && e.field[0] == '\0');
  CHECK_STR(e.message, "the gain is 7");
  CHECK(!rs_error_set(NULL, RS_ERR_INVALID, "nobody listens")); /* NULL: just false */

  /* a prefix keeps code and place */
  e.line = 3;
  rs_error_prefix(&e, "calibration %d", 2);
  CHECK_STR(e.message, "calibration 2: the gain is 7");
  CHECK(e.code == RS_ERR_INVALID && e.line == 3);
  rs_error_prefix(NULL, "ignored");

  /* a long message and a long prefix stay within the record, terminated */
  char longer[2 * RS_ERROR_MESSAGE_LEN];
  memset(longer, 'x', sizeof longer - 1);
  longer[sizeof longer - 1] = '\0';
  rs_error_set(&e, RS_ERR_SYNTAX, "%s", longer);
  CHECK(strlen(e.message) == RS_ERROR_MESSAGE_LEN - 1);
  rs_error_prefix(&e, "%s", longer);
  CHECK(strlen(e.message) == RS_ERROR_MESSAGE_LEN - 1);
  rs_error_set(&e, RS_ERR_SYNTAX, "tail");
  rs_error_prefix(&e, "%.*s", RS_ERROR_MESSAGE_LEN - 4, longer);
  CHECK(strlen(e.message) == RS_ERROR_MESSAGE_LEN - 1);

  rs_error_clear(&e);
  CHECK(e.code == RS_ERR_NONE && e.message[0] == '\0');

  /* the readers fill the same record: CSV's field and line, JSON's column */
  static const rs_csv_column COLS[] = {{"mx", RS_CSV_REQUIRED}};
  rs_csv_table t;
  CHECK(!rs_csv_load_text("mx\nabc\n", 7, COLS, 1, &t, &e));
  rs_csv_table_free(&t);
  CHECK(e.code == RS_ERR_SYNTAX && e.line == 2 && !strcmp(e.field, "mx"));
  CHECK(!rs_csv_load_text("my\n1\n", 5, COLS, 1, &t, &e));
  rs_csv_table_free(&t);
  CHECK(e.code == RS_ERR_MISSING && !strcmp(e.field, "mx"));
  printf("error: all checks passed\n");
  return 0;
}
