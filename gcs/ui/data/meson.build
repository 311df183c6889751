# SPDX-License-Identifier: GPL-3.0-or-later
gnome = import('gnome')

ui_resources = gnome.compile_resources('rs-resources',
  'rigscope.gresource.xml',
  c_name: 'rs',
)

# The schema compiled here lets uninstalled runs and tests find it:
# GSETTINGS_SCHEMA_DIR=<build>/gcs/ui/data
ui_schemas = gnome.compile_schemas(build_by_default: true)
ui_schema_dir = meson.current_build_dir()
