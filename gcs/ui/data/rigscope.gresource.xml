<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<gresources>
  <gresource prefix="/io/github/rigscope/Rigscope">
    <file>style.css</file>
    <file>software-gl.css</file>
    <file>ui/rs-window.ui</file>
    <file>ui/rs-calib-page.ui</file>
    <file>ui/rs-live-page.ui</file>
    <file>ui/rs-model-page.ui</file>
    <file>ui/rs-airframe-page.ui</file>
    <file>ui/rs-replay-page.ui</file>
    <file>gtk/help-overlay.ui</file>
    <file alias="icons/scalable/apps/io.github.rigscope.Rigscope.svg">io.github.rigscope.Rigscope.svg</file>
  </gresource>
</gresources>
