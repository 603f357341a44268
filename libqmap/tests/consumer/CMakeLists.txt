# A tiny project that uses an installed libqmap (ctest libqmap.consumer).
cmake_minimum_required(VERSION 3.18)
project(qmap_consumer LANGUAGES CXX)
find_package(qmap 0.1 CONFIG REQUIRED)
add_executable(qmap_consumer main.cpp)
target_link_libraries(qmap_consumer PRIVATE qmap::qmap)
