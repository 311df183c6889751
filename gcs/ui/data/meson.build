# SPDX-License-Identifier: GPL-3.0-or-later
gnome = import('gnome')

ui_resources = gnome.compile_resources('rs-resources',
  'rigscope.gresource.xml',
  c_name: 'rs',
)

# The schema compiled here lets uninstalled runs and tests find it:
# GSETTINGS_SCHEMA_DIR=<build>/gcs/ui/data
# (the schema file named: otherwise a changed key is not recompiled in an
# existing build tree)
ui_schemas = gnome.compile_schemas(build_by_default: true,
  depend_files: files(ui_app_id + '.gschema.xml'))
ui_schema_dir = meson.current_build_dir()

install_data(ui_app_id + '.gschema.xml',
  install_dir: get_option('datadir') / 'glib-2.0' / 'schemas')
gnome.post_install(glib_compile_schemas: true, gtk_update_icon_cache: true)

ui_desktop = configure_file(
  input: ui_app_id + '.desktop.in',
  output: ui_app_id + '.desktop',
  copy: true,
  install: true,
  install_dir: get_option('datadir') / 'applications',
)
ui_metainfo = configure_file(
  input: ui_app_id + '.metainfo.xml.in',
  output: ui_app_id + '.metainfo.xml',
  configuration: {'VERSION': rs_version},
  install: true,
  install_dir: get_option('datadir') / 'metainfo',
)
install_data(ui_app_id + '.svg',
  install_dir: get_option('datadir') / 'icons' / 'hicolor' / 'scalable' / 'apps')

appstreamcli = find_program('appstreamcli', required: false)
if appstreamcli.found()
  test('ui-metainfo', appstreamcli, args: ['validate', '--no-net', '--explain', ui_metainfo],
    suite: ['ui'])
endif
desktop_validate = find_program('desktop-file-validate', required: false)
if desktop_validate.found()
  test('ui-desktop-file', desktop_validate, args: [ui_desktop], suite: ['ui'])
endif
