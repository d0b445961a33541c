# A project outside hydroride that uses only its core, from the installed package: the
# check that `find_package(hydroride COMPONENTS core)` needs Eigen and OpenMP alone and
# hands the consumer no compile flag of hydroride's own (docs/install.md).
cmake_minimum_required(VERSION 3.22)
project(hydroride_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hydroride 0.1 REQUIRED COMPONENTS core)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hydroride::core)
