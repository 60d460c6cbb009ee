# A user's project that vendors cfddem's source tree with add_subdirectory.
cmake_minimum_required(VERSION 3.25)
project(cfddem_add_subdirectory_consumer LANGUAGES CXX)
add_subdirectory(${CFDDEM_SOURCE_DIR} cfddem)
add_executable(consumer ${CFDDEM_EXAMPLE})
target_link_libraries(consumer PRIVATE cfddem::cfddem)
