# A tiny outside project: what a user who wants the envs in their own CI writes (tests/package/run.cmake).
cmake_minimum_required(VERSION 3.18)
project(usc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(usc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE usc::usc)
