# SPDX-License-Identifier: GPL-3.0-or-later
subdir('proto')
subdir('firmware')
subdir('core')
subdir('common')
subdir('sim')
subdir('airframe')
subdir('model')
subdir('calib')
subdir('cli')
subdir('ui')
subdir('libs')
# last: the fuzz targets' seeds use the other folders' generators
subdir('fuzz')
