# SPDX-License-Identifier: GPL-3.0-or-later
subdir('proto')
subdir('fuzz')
subdir('core')
subdir('common')
subdir('sim')
subdir('airframe')
subdir('model')
