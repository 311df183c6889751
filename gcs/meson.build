# SPDX-License-Identifier: GPL-3.0-or-later
subdir('model')
subdir('airframe')
subdir('core')
subdir('cli')
subdir('ui')
