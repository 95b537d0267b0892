# A consumer project: builds against an installed Articulate through find_package.
cmake_minimum_required(VERSION 3.16)
project(articulate_example LANGUAGES CXX)
find_package(Articulate REQUIRED)
add_executable(reach reach.cpp)
target_link_libraries(reach PRIVATE articulate::core)
