# A program that uses binnacle as an installed CMake package, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(binnacle_consumer LANGUAGES CXX)
find_package(binnacle 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE binnacle::core)
