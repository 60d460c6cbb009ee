# A user's project that finds an installed cfddem and its cfddem::liggghts (dem::Liggghts).
cmake_minimum_required(VERSION 3.25)
project(cfddem_liggghts_consumer LANGUAGES CXX)
find_package(cfddem 0.1 REQUIRED)
if(NOT TARGET cfddem::liggghts)
  message(FATAL_ERROR "find_package(cfddem) gave no cfddem::liggghts although LIGGGHTS and MPI are installed")
endif()
add_executable(liggghts_consumer liggghts_consumer.cpp)
target_link_libraries(liggghts_consumer PRIVATE cfddem::liggghts)
