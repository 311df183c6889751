<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<schemalist gettext-domain="rigscope">
  <enum id="io.github.rigscope.Rigscope.Units">
    <value nick="si" value="0"/>
    <value nick="practical" value="1"/>
  </enum>
  <enum id="io.github.rigscope.Rigscope.ColorScheme">
    <value nick="default" value="0"/>
    <value nick="light" value="1"/>
    <value nick="dark" value="2"/>
  </enum>
  <schema id="io.github.rigscope.Rigscope" path="/io/github/rigscope/Rigscope/">
    <key name="last-port" type="s">
      <default>''</default>
      <summary>Last serial port</summary>
      <description>The port connected to last, chosen again at start when it is present.</description>
    </key>
    <key name="last-baud" type="u">
      <default>9600</default>
      <summary>Last baud rate</summary>
      <description>The APC-220 radio runs at 9600 bps by default.</description>
    </key>
    <key name="units" enum="io.github.rigscope.Rigscope.Units">
      <default>'si'</default>
      <summary>Units shown</summary>
      <description>"si": m/s², rad/s, µT, m. "practical": g, °/s, µT, cm. Stored data are always SI.</description>
    </key>
    <key name="location-set" type="b">
      <default>false</default>
      <summary>A location is set</summary>
      <description>With a location the compass shows true heading (the World Magnetic Model's declination there), the calibration is checked against the Earth's field there, and each recording stores it; without one everything stays magnetic.</description>
    </key>
    <key name="latitude-deg" type="d">
      <range min="-90" max="90"/>
      <default>0</default>
      <summary>Latitude (degrees, north positive)</summary>
    </key>
    <key name="longitude-deg" type="d">
      <range min="-180" max="180"/>
      <default>0</default>
      <summary>Longitude (degrees, east positive)</summary>
    </key>
    <key name="height-m" type="d">
      <range min="-1000" max="100000"/>
      <default>0</default>
      <summary>Height above the WGS84 ellipsoid (m)</summary>
    </key>
    <key name="chart-window-s" type="d">
      <range min="1" max="3600"/>
      <default>30</default>
      <summary>Chart window (seconds)</summary>
      <description>How much time the live charts show.</description>
    </key>
    <key name="chart-history-min" type="d">
      <range min="1" max="240"/>
      <default>30</default>
      <summary>Chart history (minutes)</summary>
      <description>How far back the live charts keep data to scroll to; the recording keeps everything.</description>
    </key>
    <key name="color-scheme" enum="io.github.rigscope.Rigscope.ColorScheme">
      <default>'default'</default>
      <summary>Light or dark</summary>
      <description>"default" follows the desktop's preference.</description>
    </key>
    <key name="library" type="s">
      <default>''</default>
      <summary>Recordings library</summary>
      <description>The SQLite file sessions are recorded to; empty for the default under the XDG data folder.</description>
    </key>
    <key name="window-size" type="(ii)">
      <default>(1280, 860)</default>
      <summary>Window size</summary>
    </key>
  </schema>
</schemalist>
