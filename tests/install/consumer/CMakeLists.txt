# A downstream project that uses an installed skewlab through find_package(skewlab).
cmake_minimum_required(VERSION 3.25)
project(skewlab_consumer LANGUAGES CXX)
find_package(skewlab CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skewlab::core)
