/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The APC-220 configuration protocol: commands, answers, ranges. */
#include "check.h"
#include "rs_apc220.h"

static void test_codes(void) {
  CHECK(rs_apc220_air_code(2400) == 1 && rs_apc220_air_code(19200) == 4);
  CHECK(rs_apc220_air_code(1200) == -1 && rs_apc220_air_code(9601) == -1);
  CHECK(rs_apc220_uart_code(1200) == 0 && rs_apc220_uart_code(9600) == 3 &&
        rs_apc220_uart_code(57600) == 6 && rs_apc220_uart_code(115200) == -1);
  CHECK(rs_apc220_air_bps(3) == 9600 && rs_apc220_air_bps(0) == 0 && rs_apc220_air_bps(5) == 0);
  CHECK(rs_apc220_uart_baud(6) == 57600 && rs_apc220_uart_baud(7) == 0);
  CHECK_STR(rs_apc220_parity_name(2), "odd");
  uint8_t parity = 7;
  CHECK(rs_apc220_parity_parse("even", &parity) && parity == 1);
  CHECK(!rs_apc220_parity_parse("mark", &parity) && parity == 1);
}

static void test_write_and_para(void) {
  rs_apc220_settings s;
  rs_apc220_default(&s);
  char line[RS_APC220_LINE_MAX];
  /* the common setting of the field notes */
  CHECK(rs_apc220_format_write(&s, line, sizeof line) == 19);
  CHECK_STR(line, "WR 434000 3 9 3 0\r\n");
  s.air_bps = 19200;
  s.uart_baud = 57600;
  s.parity = RS_APC220_PARITY_ODD;
  s.power = 0;
  s.freq_khz = 455000;
  rs_apc220_format_write(&s, line, sizeof line);
  CHECK_STR(line, "WR 455000 4 0 6 2\r\n");
  rs_apc220_format_para(&s, line, sizeof line);
  CHECK_STR(line, "PARA 455000 4 0 6 2\r\n");
  rs_apc220_settings back;
  line[strlen(line) - 2] = 0;
  CHECK(rs_apc220_parse_para(line, &back));
  CHECK(back.freq_khz == 455000 && back.air_bps == 19200 && back.power == 0 &&
        back.uart_baud == 57600 && back.parity == 2);
  CHECK(rs_apc220_compatible(&s, &back) && rs_apc220_equal(&s, &back));
  back.power = 3;
  CHECK(rs_apc220_compatible(&s, &back) && !rs_apc220_equal(&s, &back));
  back.air_bps = 9600;
  CHECK(!rs_apc220_compatible(&s, &back));
}

static void test_refused(void) {
  rs_apc220_settings s;
  rs_error why;
  char line[RS_APC220_LINE_MAX] = "untouched";
  rs_apc220_default(&s);
  CHECK(rs_apc220_check(&s, &why));
  s.power = 12;
  CHECK(!rs_apc220_check(&s, &why) && why.code == RS_ERR_INVALID);
  CHECK_HAS(why.message, "power 12 is out of range: 0 to 9");
  CHECK(rs_apc220_format_write(&s, line, sizeof line) == 0);
  CHECK_STR(line, "untouched");
  rs_apc220_default(&s);
  s.freq_khz = 417999;
  CHECK(!rs_apc220_check(&s, &why));
  CHECK_HAS(why.message, "418000 to 455000 kHz");
  rs_apc220_default(&s);
  s.air_bps = 38400;
  CHECK(!rs_apc220_check(&s, &why));
  CHECK_HAS(why.message, "2400, 4800, 9600 or 19200");
  rs_apc220_default(&s);
  s.uart_baud = 115200;
  CHECK(!rs_apc220_check(&s, &why));
  CHECK_HAS(why.message, "57600");
  rs_apc220_default(&s);
  s.parity = 3;
  CHECK(!rs_apc220_check(&s, &why) && why.code == RS_ERR_INVALID);
}

static void test_parse(void) {
  rs_apc220_settings s;
  rs_apc220_default(&s);
  CHECK(rs_apc220_parse_para("PARA 434000 3 9 3 0", &s) && s.air_bps == 9600);
  CHECK(rs_apc220_parse_para("PARA  433500 2  5 4 1 ", &s) && s.freq_khz == 433500 &&
        s.air_bps == 4800 && s.power == 5 && s.uart_baud == 19200 && s.parity == 1);
  /* not answers the module can give */
  CHECK(!rs_apc220_parse_para("PARA 434000 3 9 3", &s));
  CHECK(!rs_apc220_parse_para("PARA 434000 5 9 3 0", &s));
  CHECK(!rs_apc220_parse_para("PARA 434000 3 9 3 0 7", &s));
  CHECK(!rs_apc220_parse_para("PARAX 434000 3 9 3 0", &s));
  CHECK(!rs_apc220_parse_para("PARA 99999999999 3 9 3 0", &s));
  CHECK(!rs_apc220_parse_para("", &s));
  CHECK(rs_apc220_parse_command("RD", &s) == RS_APC220_CMD_READ);
  CHECK(rs_apc220_parse_command("WR 434000 1 9 0 2", &s) == RS_APC220_CMD_WRITE &&
        s.air_bps == 2400 && s.uart_baud == 1200 && s.parity == 2);
  CHECK(rs_apc220_parse_command("WR 434000 1 10 0 2", &s) == RS_APC220_CMD_NONE);
  CHECK(rs_apc220_parse_command("RDX", &s) == RS_APC220_CMD_NONE);
  char d[128];
  rs_apc220_default(&s);
  CHECK(rs_apc220_describe(&s, d, sizeof d) > 0);
  CHECK_STR(d, "434000 kHz, air 9600 bps, power 9 of 9 (20 mW), UART 9600 baud, parity none");
}

int main(void) {
  test_codes();
  test_write_and_para();
  test_refused();
  test_parse();
  printf("common-apc220: ok\n");
  return 0;
}
