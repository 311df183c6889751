# SPDX-License-Identifier: GPL-3.0-or-later
subdir('proto')
subdir('firmware')
subdir('fuzz')
subdir('core')
subdir('common')
subdir('sim')
subdir('airframe')
subdir('model')
