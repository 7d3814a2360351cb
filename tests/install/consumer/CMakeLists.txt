# A tiny program that uses an installed crpfb through find_package(crpfb).
cmake_minimum_required(VERSION 3.16)
project(crpfb_consumer LANGUAGES C)

find_package(crpfb 0.1 REQUIRED)

add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE crpfb::crpfb m)  # libm for main.c itself

add_executable(consumer_shared main.c)
target_link_libraries(consumer_shared PRIVATE crpfb::shared m)
