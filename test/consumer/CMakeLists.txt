# A user's project: finds the installed package and builds against it.
cmake_minimum_required(VERSION 3.16)
project(Mesh_gradation_consumer LANGUAGES CXX)
find_package(CGAL_Mesh_gradation 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Mesh_gradation)
