/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-palette.h"

static void
rgba (GdkRGBA *c, guint32 hex, float alpha)
{
  c->red = ((hex >> 16) & 0xff) / 255.f;
  c->green = ((hex >> 8) & 0xff) / 255.f;
  c->blue = (hex & 0xff) / 255.f;
  c->alpha = alpha;
}

void
rs_palette_for_widget (GtkWidget *widget, RsPalette *p)
{
  GdkRGBA fg;
  gtk_style_context_get_color (gtk_widget_get_style_context (widget), &fg);
  /* light text means a dark theme */
  float luma = 0.2126f * fg.red + 0.7152f * fg.green + 0.0722f * fg.blue;
  p->dark = luma > 0.5f;
  p->fg = fg;
  p->fg_dim = fg;
  p->fg_dim.alpha = 0.6f;
  if (p->dark)
    {
      rgba (&p->plot_bg, 0x1e1e1e, 1);
      rgba (&p->grid, 0xffffff, 0.12f);
      rgba (&p->cursor, 0xf6f5f4, 0.7f);
      rgba (&p->ok, 0x57e389, 1);
      rgba (&p->warn, 0xf8e45c, 1);
      rgba (&p->bad, 0xff7b63, 1);
      rgba (&p->sky, 0x1a4a7a, 1);
      rgba (&p->ground, 0x5c3e20, 1);
      static const guint32 s[RS_PALETTE_N_SERIES]
          = { 0xff7b63, 0x8ff0a4, 0x99c1f1, 0xffbe6f, 0xdc8add, 0xf6f5f4 };
      for (guint i = 0; i < RS_PALETTE_N_SERIES; i++)
        rgba (&p->series[i], s[i], 1);
    }
  else
    {
      rgba (&p->plot_bg, 0xffffff, 1);
      rgba (&p->grid, 0x000000, 0.10f);
      rgba (&p->cursor, 0x241f31, 0.6f);
      rgba (&p->ok, 0x26a269, 1);
      rgba (&p->warn, 0xc64600, 1);
      rgba (&p->bad, 0xc01c28, 1);
      rgba (&p->sky, 0x62a0ea, 1);
      rgba (&p->ground, 0x986a44, 1);
      static const guint32 s[RS_PALETTE_N_SERIES]
          = { 0xc01c28, 0x26a269, 0x1c71d8, 0xe66100, 0x813d9c, 0x3d3846 };
      for (guint i = 0; i < RS_PALETTE_N_SERIES; i++)
        rgba (&p->series[i], s[i], 1);
    }
}
