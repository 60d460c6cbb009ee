# SPDX-License-Identifier: MIT
# DEM tests. Shared by DEM-core (contact_* rolling_* walls_* engine_* particle_set_* integrate_* energy_*)
# and DEM-infra (neighbor_* insert_* bed_*): each appends only its own lines.
cfddem_add_test(dem_neighbor_list_test neighbor_list_test.cpp)
cfddem_add_test(dem_insert_random_test insert_random_test.cpp)
cfddem_add_test(dem_contact_restitution_test contact_restitution_test.cpp)
