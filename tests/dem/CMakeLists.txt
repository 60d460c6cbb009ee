# SPDX-License-Identifier: MIT
# DEM tests. Shared by DEM-core (contact_* rolling_* walls_* engine_* particle_set_* integrate_* energy_*)
# and DEM-infra (neighbor_* insert_* bed_*): each appends only its own lines.
cfddem_add_test(dem_neighbor_list_test neighbor_list_test.cpp)
cfddem_add_test(dem_insert_random_test insert_random_test.cpp)
cfddem_add_test(dem_contact_restitution_test contact_restitution_test.cpp)
cfddem_add_test(dem_bed_settle_test bed_settle_test.cpp)
cfddem_add_test(dem_contact_friction_test contact_friction_test.cpp)
cfddem_add_test(dem_rolling_test rolling_test.cpp)
cfddem_add_test(dem_engine_test engine_test.cpp)
cfddem_add_test(dem_energy_test energy_test.cpp)
cfddem_add_test(dem_particle_set_test particle_set_test.cpp)
cfddem_add_test(dem_walls_test walls_test.cpp)
cfddem_add_test(dem_pair_lanes_test pair_lanes_test.cpp)
