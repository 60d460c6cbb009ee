# A user's project that finds an installed cfddem.
cmake_minimum_required(VERSION 3.25)
project(cfddem_find_package_consumer LANGUAGES CXX)
find_package(cfddem 0.1 REQUIRED)
add_executable(consumer ${CFDDEM_EXAMPLE})
target_link_libraries(consumer PRIVATE cfddem::cfddem)
