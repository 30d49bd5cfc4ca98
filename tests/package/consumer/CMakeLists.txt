# A C++ project outside poinsot that uses an installed poinsot (tests/package/CMakeLists.txt
# installs the build into a prefix and builds this against it): only find_package and the
# exported targets, nothing from poinsot's source tree.
cmake_minimum_required(VERSION 3.22)
project(poinsot_consumer LANGUAGES CXX)
find_package(poinsot 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE poinsot::closure)
