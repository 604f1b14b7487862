# The driver kit's examples, built as a project of their own against an installed kit:
#   cmake --install build --prefix /opt/rg1
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/opt/rg1 && cmake --build build-examples
# (scripts/examples.sh does exactly this in CI).
cmake_minimum_required(VERSION 3.25)
project(rg1_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(RG1 0.1 REQUIRED)

add_executable(spinning_cube spinning_cube.cpp)
target_link_libraries(spinning_cube PRIVATE RG1::driver RG1::functional)

add_executable(spinning_cube_approx spinning_cube_approx.cpp)
target_link_libraries(spinning_cube_approx PRIVATE RG1::driver RG1::approx)
