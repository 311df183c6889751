/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Putting the rig firmware on the Uno: avrdude through the Uno's Optiboot
 * bootloader (STK500v1, 115200 baud, the board reset by opening the port),
 * with progress and verification, then the firmware asked to IDENTIFY at
 * the link's baud to check the version that was written. avrdude's
 * failures are said in words (no board, wrong board, port busy, avrdude
 * missing, verification failed). Blocking, for the CLI or a GUI worker
 * thread.
 */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

#define RS_FLASH_ERROR (rs_flash_error_quark())
GQuark rs_flash_error_quark(void);

typedef enum {
  RS_FLASH_ERROR_NO_AVRDUDE,    /* avrdude is not installed */
  RS_FLASH_ERROR_NO_PORT,       /* no such port */
  RS_FLASH_ERROR_PERMISSION,    /* the dialout group */
  RS_FLASH_ERROR_BUSY,          /* rigscope (or another program) has the port */
  RS_FLASH_ERROR_NO_BOARD,      /* no bootloader answered */
  RS_FLASH_ERROR_WRONG_BOARD,   /* the signature is not an ATmega328P's */
  RS_FLASH_ERROR_BAD_HEX,       /* the file is missing, not Intel hex, too large */
  RS_FLASH_ERROR_VERIFY,        /* the flash does not hold what was written */
  RS_FLASH_ERROR_NO_ANSWER,     /* flashed, but the firmware did not IDENTIFY */
  RS_FLASH_ERROR_WRONG_VERSION, /* it answered with another version */
  RS_FLASH_ERROR_FAILED,        /* anything else avrdude said (its words kept) */
  RS_FLASH_ERROR_CANCELLED
} RsFlashError;

typedef enum {
  RS_FLASH_STAGE_CONNECT, /* avrdude reaching the bootloader */
  RS_FLASH_STAGE_WRITE,
  RS_FLASH_STAGE_VERIFY,
  RS_FLASH_STAGE_IDENTIFY, /* the new firmware asked who it is */
  RS_FLASH_STAGE_DONE
} RsFlashStage;

/* stage, the whole job's fraction done 0..1, a line for people */
typedef void (*RsFlashProgress)(RsFlashStage stage, double fraction, const char *message,
                                gpointer user_data);

typedef struct {
  const char *port;
  const char *hex;            /* NULL: rs_flash_default_hex() */
  guint link_baud;            /* IDENTIFY at this baud (0: 9600) */
  const char *expect_version; /* NULL: this rigscope's own */
  const char *avrdude;        /* NULL: "avrdude" from PATH */
  RsFlashProgress progress;   /* or NULL; called from the calling thread */
  gpointer user_data;
  GCancellable *cancellable;
} RsFlashOptions;

/* The firmware this rigscope comes with: the build tree's hex while it is
 * there, else the installed one (NULL when neither exists). */
const char *rs_flash_default_hex(void);

/* Flashes, verifies, checks IDENTIFY; *answer (may be NULL) gets the
 * firmware's identity line ("rigscope-fw 0.1.0 m328p uart 9600 ..."). */
gboolean rs_flash_run(const RsFlashOptions *o, char **answer, GError **error);

/* What avrdude's output (its stderr, exit status) means, as an error in
 * words; TRUE when it says the flash was written and verified. Exposed
 * for tests. */
gboolean rs_flash_explain(const char *output, int status, const char *port, GError **error);

G_END_DECLS
