# A user's project that finds an installed cfddem and plugs its own drag law and its own fluid into
# cfddem's ForceSet and Coupler (own_models.cpp).
cmake_minimum_required(VERSION 3.25)
project(cfddem_own_models_consumer LANGUAGES CXX)
find_package(cfddem 0.1 REQUIRED)
add_executable(own_models own_models.cpp)
target_link_libraries(own_models PRIVATE cfddem::cfddem)
