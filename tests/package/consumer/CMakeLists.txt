# A project outside the toolkit that uses the installed package (tests/cli/package.sh).
cmake_minimum_required(VERSION 3.20)
project(fog_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(fog 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fog::explore fog::rigorous)
