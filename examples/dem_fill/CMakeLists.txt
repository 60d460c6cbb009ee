# SPDX-License-Identifier: MIT
# dem_fill: fills the duct cavity with glass beads (random insertion in rounds + settling), writes CSV and VTK.
add_executable(dem_fill dem_fill.cpp)
cfddem_target(dem_fill)
